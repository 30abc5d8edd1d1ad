<?xml version="1.0" encoding="UTF-8"?>
<!-- relnav conformance file: the IndoorGML 2.0 structure (ThematicLayer, PrimalSpaceLayer, DualSpaceLayer, CellSpace, CellBoundary, Node, Edge) -->
<IndoorFeatures xmlns="http://www.opengis.net/indoorgml/2.0/core" xmlns:gml="http://www.opengis.net/gml/3.2" xmlns:xlink="http://www.w3.org/1999/xlink" gml:id="IF2">
  <gml:name>Labor 2.0</gml:name>
  <layers>
    <ThematicLayer gml:id="TL_topo">
      <semanticExtension>false</semanticExtension>
      <theme>Physical</theme>
      <primalSpace>
        <PrimalSpaceLayer gml:id="PL_topo">
          <cellSpaceMember>
            <CellSpace gml:id="CS_entr">
              <gml:name>Entrance</gml:name>
              <cellSpaceGeometry><geometry2D><gml:Polygon><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">-2 4 0 0 4 0 0 7 0 -2 7 0 -2 4 0</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></geometry2D></cellSpaceGeometry>
              <duality xlink:href="#N_entr"/>
            </CellSpace>
          </cellSpaceMember>
          <cellSpaceMember>
            <CellSpace gml:id="CS_corr">
              <gml:name>Corridor</gml:name>
              <cellSpaceGeometry><geometry2D><gml:Polygon><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">0 4 0 14 4 0 14 7 0 0 7 0 0 4 0</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></geometry2D></cellSpaceGeometry>
              <duality xlink:href="#N_corr"/>
            </CellSpace>
          </cellSpaceMember>
          <cellSpaceMember>
            <CellSpace gml:id="CS_off">
              <gml:name>Office</gml:name>
              <cellSpaceGeometry><geometry2D><gml:Polygon><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">0 7 0 5 7 0 5 11 0 0 11 0 0 7 0</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></geometry2D></cellSpaceGeometry>
              <duality xlink:href="#N_off"/>
            </CellSpace>
          </cellSpaceMember>
          <cellSpaceMember>
            <CellSpace gml:id="CS_st0">
              <gml:name>Stairs</gml:name>
              <cellSpaceGeometry><geometry2D><gml:Polygon><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">14 4 0 17 4 0 17 7 0 14 7 0 14 4 0</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></geometry2D></cellSpaceGeometry>
              <duality xlink:href="#N_st0"/>
            </CellSpace>
          </cellSpaceMember>
          <cellSpaceMember>
            <CellSpace gml:id="CS_st1">
              <gml:name>Stairs</gml:name>
              <cellSpaceGeometry><geometry2D><gml:Polygon><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">14 4 3.5 17 4 3.5 17 7 3.5 14 7 3.5 14 4 3.5</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></geometry2D></cellSpaceGeometry>
              <duality xlink:href="#N_st1"/>
            </CellSpace>
          </cellSpaceMember>
          <cellSpaceMember>
            <CellSpace gml:id="CS_corr1">
              <gml:name>Corridor</gml:name>
              <cellSpaceGeometry><geometry2D><gml:Polygon><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">0 4 3.5 14 4 3.5 14 7 3.5 0 7 3.5 0 4 3.5</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></geometry2D></cellSpaceGeometry>
              <duality xlink:href="#N_corr1"/>
            </CellSpace>
          </cellSpaceMember>
          <cellSpaceMember>
            <CellSpace gml:id="CS_lab">
              <gml:name>Laboratory</gml:name>
              <cellSpaceGeometry><geometry2D><gml:Polygon><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">0 7 3.5 5 7 3.5 5 11 3.5 0 11 3.5 0 7 3.5</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></geometry2D></cellSpaceGeometry>
              <duality xlink:href="#N_lab"/>
            </CellSpace>
          </cellSpaceMember>
          <cellBoundaryMember>
            <CellBoundary gml:id="CB_door1">
              <duality xlink:href="#E2"/>
              <isVirtual>false</isVirtual>
            </CellBoundary>
          </cellBoundaryMember>
        </PrimalSpaceLayer>
      </primalSpace>
      <dualSpace>
        <DualSpaceLayer gml:id="DL_topo">
          <isDirected>false</isDirected>
          <nodeMember>
            <Node gml:id="N_entr">
              <duality xlink:href="#CS_entr"/>
              <geometry><gml:Point gml:id="P_N_entr"><gml:pos srsDimension="3">-1 5.5 0</gml:pos></gml:Point></geometry>
            </Node>
          </nodeMember>
          <nodeMember>
            <Node gml:id="N_corr">
              <duality xlink:href="#CS_corr"/>
              <geometry><gml:Point gml:id="P_N_corr"><gml:pos srsDimension="3">7 5.5 0</gml:pos></gml:Point></geometry>
            </Node>
          </nodeMember>
          <nodeMember>
            <Node gml:id="N_off">
              <duality xlink:href="#CS_off"/>
              <geometry><gml:Point gml:id="P_N_off"><gml:pos srsDimension="3">2.5 9 0</gml:pos></gml:Point></geometry>
            </Node>
          </nodeMember>
          <nodeMember>
            <Node gml:id="N_st0">
              <duality xlink:href="#CS_st0"/>
              <geometry><gml:Point gml:id="P_N_st0"><gml:pos srsDimension="3">15.5 5.5 0</gml:pos></gml:Point></geometry>
            </Node>
          </nodeMember>
          <nodeMember>
            <Node gml:id="N_st1">
              <duality xlink:href="#CS_st1"/>
              <geometry><gml:Point gml:id="P_N_st1"><gml:pos srsDimension="3">15.5 5.5 3.5</gml:pos></gml:Point></geometry>
            </Node>
          </nodeMember>
          <nodeMember>
            <Node gml:id="N_corr1">
              <duality xlink:href="#CS_corr1"/>
              <geometry><gml:Point gml:id="P_N_corr1"><gml:pos srsDimension="3">7 5.5 3.5</gml:pos></gml:Point></geometry>
            </Node>
          </nodeMember>
          <nodeMember>
            <Node gml:id="N_lab">
              <duality xlink:href="#CS_lab"/>
              <geometry><gml:Point gml:id="P_N_lab"><gml:pos srsDimension="3">2.5 9 3.5</gml:pos></gml:Point></geometry>
            </Node>
          </nodeMember>
          <edgeMember>
            <Edge gml:id="E1">
              <weight>1</weight>
              <connects xlink:href="#N_entr"/>
              <connects xlink:href="#N_corr"/>
            </Edge>
          </edgeMember>
          <edgeMember>
            <Edge gml:id="E2">
              <weight>1</weight>
              <connects xlink:href="#N_corr"/>
              <connects xlink:href="#N_off"/>
              <duality xlink:href="#CB_door1"/>
            </Edge>
          </edgeMember>
          <edgeMember>
            <Edge gml:id="E3">
              <weight>1</weight>
              <connects xlink:href="#N_corr"/>
              <connects xlink:href="#N_st0"/>
            </Edge>
          </edgeMember>
          <edgeMember>
            <Edge gml:id="E4">
              <weight>1</weight>
              <connects xlink:href="#N_st0"/>
              <connects xlink:href="#N_st1"/>
            </Edge>
          </edgeMember>
          <edgeMember>
            <Edge gml:id="E5">
              <weight>1</weight>
              <connects xlink:href="#N_st1"/>
              <connects xlink:href="#N_corr1"/>
            </Edge>
          </edgeMember>
          <edgeMember>
            <Edge gml:id="E6">
              <weight>1</weight>
              <connects xlink:href="#N_corr1"/>
              <connects xlink:href="#N_lab"/>
            </Edge>
          </edgeMember>
        </DualSpaceLayer>
      </dualSpace>
    </ThematicLayer>
    <ThematicLayer gml:id="TL_wifi">
      <semanticExtension>true</semanticExtension>
      <theme>Virtual</theme>
      <dualSpace>
        <DualSpaceLayer gml:id="DL_wifi">
          <nodeMember><Node gml:id="AP1"><geometry><gml:Point><gml:pos srsDimension="3">3 5 2</gml:pos></gml:Point></geometry></Node></nodeMember>
          <nodeMember><Node gml:id="AP2"><geometry><gml:Point><gml:pos srsDimension="3">12 5 2</gml:pos></gml:Point></geometry></Node></nodeMember>
          <edgeMember><Edge gml:id="EW1"><connects xlink:href="#AP1"/><connects xlink:href="#AP2"/></Edge></edgeMember>
        </DualSpaceLayer>
      </dualSpace>
    </ThematicLayer>
  </layers>
  <interLayerConnectionMember>
    <InterLayerConnection gml:id="ILC_ap">
      <typeOfTopoExpression>WITHIN</typeOfTopoExpression>
      <connectedNodes xlink:href="#AP1"/>
      <connectedNodes xlink:href="#N_corr"/>
      <connectedLayers xlink:href="#DL_wifi"/>
      <connectedLayers xlink:href="#DL_topo"/>
    </InterLayerConnection>
  </interLayerConnectionMember>
</IndoorFeatures>
