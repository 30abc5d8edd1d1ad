<?xml version="1.0" encoding="UTF-8"?>
<!-- relnav conformance file: IndoorGML 1.0, an L-shaped corridor (a 3-D solid) with rooms in its notch; the spaces are separated by 0.2 m walls, as IFC spaces are -->
<core:IndoorFeatures xmlns:gml="http://www.opengis.net/gml/3.2" xmlns:xlink="http://www.w3.org/1999/xlink" xmlns:core="http://www.opengis.net/indoorgml/1.0/core" xmlns:navi="http://www.opengis.net/indoorgml/1.0/navigation" gml:id="IF">
  <core:primalSpaceFeatures>
    <core:PrimalSpaceFeatures gml:id="PSF">
      <core:cellSpaceMember>
        <navi:TransitionSpace gml:id="C_corr">
          <core:cellSpaceGeometry><core:Geometry3D><gml:Solid><gml:exterior><gml:Shell><gml:surfaceMember><gml:Polygon><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">0 12 0 3 12 0 3 3 0 20 3 0 20 0 0 0 0 0 0 12 0</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></gml:surfaceMember><gml:surfaceMember><gml:Polygon><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">0 0 3 20 0 3 20 3 3 3 3 3 3 12 3 0 12 3 0 0 3</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></gml:surfaceMember><gml:surfaceMember><gml:Polygon><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">0 0 0 20 0 0 20 0 3 0 0 3 0 0 0</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></gml:surfaceMember><gml:surfaceMember><gml:Polygon><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">20 0 0 20 3 0 20 3 3 20 0 3 20 0 0</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></gml:surfaceMember><gml:surfaceMember><gml:Polygon><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">20 3 0 3 3 0 3 3 3 20 3 3 20 3 0</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></gml:surfaceMember><gml:surfaceMember><gml:Polygon><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">3 3 0 3 12 0 3 12 3 3 3 3 3 3 0</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></gml:surfaceMember><gml:surfaceMember><gml:Polygon><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">3 12 0 0 12 0 0 12 3 3 12 3 3 12 0</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></gml:surfaceMember><gml:surfaceMember><gml:Polygon><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">0 12 0 0 0 0 0 0 3 0 12 3 0 12 0</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></gml:surfaceMember></gml:Shell></gml:exterior></gml:Solid></core:Geometry3D></core:cellSpaceGeometry>
          <core:duality xlink:href="#S_corr"/>
          <navi:function>Corridor</navi:function>
        </navi:TransitionSpace>
      </core:cellSpaceMember>
      <core:cellSpaceMember>
        <navi:GeneralSpace gml:id="C_r1">
          <core:cellSpaceGeometry><core:Geometry2D><gml:Polygon><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">3.2 3.2 0 10 3.2 0 10 8 0 3.2 8 0 3.2 3.2 0</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></core:Geometry2D></core:cellSpaceGeometry>
          <core:duality xlink:href="#S_r1"/>
          <navi:usage>Office</navi:usage>
        </navi:GeneralSpace>
      </core:cellSpaceMember>
      <core:cellSpaceMember>
        <navi:GeneralSpace gml:id="C_r2">
          <core:cellSpaceGeometry><core:Geometry2D><gml:Polygon><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">10.2 3.2 0 20 3.2 0 20 8 0 10.2 8 0 10.2 3.2 0</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></core:Geometry2D></core:cellSpaceGeometry>
          <core:duality xlink:href="#S_r2"/>
          <navi:usage>Office</navi:usage>
        </navi:GeneralSpace>
      </core:cellSpaceMember>
      <core:cellSpaceMember>
        <navi:GeneralSpace gml:id="C_r3">
          <core:cellSpaceGeometry><core:Geometry2D><gml:Polygon><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">-5 8 0 -0.2 8 0 -0.2 12 0 -5 12 0 -5 8 0</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></core:Geometry2D></core:cellSpaceGeometry>
          <core:duality xlink:href="#S_r3"/>
          <navi:usage>Storage</navi:usage>
        </navi:GeneralSpace>
      </core:cellSpaceMember>
      <core:cellSpaceMember>
        <navi:AnchorSpace gml:id="C_entr">
          <core:cellSpaceGeometry><core:Geometry2D><gml:Polygon><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">20.2 0 0 22 0 0 22 3 0 20.2 3 0 20.2 0 0</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></core:Geometry2D></core:cellSpaceGeometry>
          <core:duality xlink:href="#S_entr"/>
        </navi:AnchorSpace>
      </core:cellSpaceMember>
      <core:cellSpaceMember>
        <navi:ConnectionSpace gml:id="C_d1">
          <core:duality xlink:href="#S_d1"/>
        </navi:ConnectionSpace>
      </core:cellSpaceMember>
    </core:PrimalSpaceFeatures>
  </core:primalSpaceFeatures>
  <core:multiLayeredGraph>
    <core:MultiLayeredGraph gml:id="MLG">
      <core:spaceLayers gml:id="SLs">
        <core:spaceLayerMember>
          <core:SpaceLayer gml:id="SL">
            <core:nodes gml:id="N">
              <core:stateMember>
                <core:State gml:id="S_corr">
                  <core:duality xlink:href="#C_corr"/>
                  <core:geometry><gml:Point gml:id="P_S_corr"><gml:pos srsDimension="3">1.5 6 0</gml:pos></gml:Point></core:geometry>
                </core:State>
              </core:stateMember>
              <core:stateMember>
                <core:State gml:id="S_r1">
                  <core:duality xlink:href="#C_r1"/>
                  <core:geometry><gml:Point gml:id="P_S_r1"><gml:pos srsDimension="3">6.6 5.6 0</gml:pos></gml:Point></core:geometry>
                </core:State>
              </core:stateMember>
              <core:stateMember>
                <core:State gml:id="S_r2">
                  <core:duality xlink:href="#C_r2"/>
                  <core:geometry><gml:Point gml:id="P_S_r2"><gml:pos srsDimension="3">15 5.6 0</gml:pos></gml:Point></core:geometry>
                </core:State>
              </core:stateMember>
              <core:stateMember>
                <core:State gml:id="S_r3">
                  <core:duality xlink:href="#C_r3"/>
                  <core:geometry><gml:Point gml:id="P_S_r3"><gml:pos srsDimension="3">-2.6 10 0</gml:pos></gml:Point></core:geometry>
                </core:State>
              </core:stateMember>
              <core:stateMember>
                <core:State gml:id="S_entr">
                  <core:duality xlink:href="#C_entr"/>
                  <core:geometry><gml:Point gml:id="P_S_entr"><gml:pos srsDimension="3">21.1 1.5 0</gml:pos></gml:Point></core:geometry>
                </core:State>
              </core:stateMember>
              <core:stateMember>
                <core:State gml:id="S_d1">
                  <core:duality xlink:href="#C_d1"/>
                  <core:geometry><gml:Point gml:id="P_S_d1"><gml:pos srsDimension="3">6 3.1 0</gml:pos></gml:Point></core:geometry>
                </core:State>
              </core:stateMember>
            </core:nodes>
            <core:edges gml:id="E">
              <core:transitionMember>
                <core:Transition gml:id="T1">
                  <core:connects xlink:href="#S_corr"/>
                  <core:connects xlink:href="#S_d1"/>
                </core:Transition>
              </core:transitionMember>
              <core:transitionMember>
                <core:Transition gml:id="T2">
                  <core:connects xlink:href="#S_d1"/>
                  <core:connects xlink:href="#S_r1"/>
                </core:Transition>
              </core:transitionMember>
              <core:transitionMember>
                <core:Transition gml:id="T3">
                  <core:connects xlink:href="#S_corr"/>
                  <core:connects xlink:href="#S_r2"/>
                </core:Transition>
              </core:transitionMember>
              <core:transitionMember>
                <core:Transition gml:id="T4">
                  <core:connects xlink:href="#S_corr"/>
                  <core:connects xlink:href="#S_r3"/>
                </core:Transition>
              </core:transitionMember>
              <core:transitionMember>
                <core:Transition gml:id="T5">
                  <core:connects xlink:href="#S_corr"/>
                  <core:connects xlink:href="#S_entr"/>
                </core:Transition>
              </core:transitionMember>
            </core:edges>
          </core:SpaceLayer>
        </core:spaceLayerMember>
      </core:spaceLayers>
    </core:MultiLayeredGraph>
  </core:multiLayeredGraph>
</core:IndoorFeatures>
