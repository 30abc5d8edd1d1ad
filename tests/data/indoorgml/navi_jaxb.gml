<?xml version="1.0" encoding="UTF-8" standalone="yes"?>
<!-- relnav conformance file: IndoorGML 1.0 core + navigation, as a JAXB-based converter writes it -->
<ns4:IndoorFeatures xmlns:ns2="http://www.opengis.net/gml/3.2" xmlns:ns3="http://www.w3.org/1999/xlink" xmlns:ns4="http://www.opengis.net/indoorgml/1.0/core" xmlns:ns5="http://www.opengis.net/indoorgml/1.0/navigation" ns2:id="IFs">
  <ns2:name>Werkstattgebaeude</ns2:name>
  <ns4:primalSpaceFeatures>
    <ns4:PrimalSpaceFeatures ns2:id="PSF">
      <ns4:cellSpaceMember>
        <ns5:AnchorSpace ns2:id="C_A0">
          <ns4:cellSpaceGeometry><ns4:Geometry2D><ns2:Polygon><ns2:exterior><ns2:LinearRing><ns2:posList srsDimension="3">-2 4 0 0 4 0 0 7 0 -2 7 0 -2 4 0</ns2:posList></ns2:LinearRing></ns2:exterior></ns2:Polygon></ns4:Geometry2D></ns4:cellSpaceGeometry>
          <ns4:duality ns3:href="#S_A0"/>
        </ns5:AnchorSpace>
      </ns4:cellSpaceMember>
      <ns4:cellSpaceMember>
        <ns5:TransitionSpace ns2:id="C_C0">
          <ns4:cellSpaceGeometry><ns4:Geometry2D><ns2:Polygon><ns2:exterior><ns2:LinearRing><ns2:posList srsDimension="3">0 4 0 14 4 0 14 7 0 0 7 0 0 4 0</ns2:posList></ns2:LinearRing></ns2:exterior></ns2:Polygon></ns4:Geometry2D></ns4:cellSpaceGeometry>
          <ns4:duality ns3:href="#S_C0"/>
        </ns5:TransitionSpace>
      </ns4:cellSpaceMember>
      <ns4:cellSpaceMember>
        <ns5:GeneralSpace ns2:id="C_R1">
          <ns4:cellSpaceGeometry><ns4:Geometry2D><ns2:Polygon><ns2:exterior><ns2:LinearRing><ns2:posList srsDimension="3">0 7 0 5 7 0 5 11 0 0 11 0 0 7 0</ns2:posList></ns2:LinearRing></ns2:exterior></ns2:Polygon></ns4:Geometry2D></ns4:cellSpaceGeometry>
          <ns4:duality ns3:href="#S_R1"/>
          <ns5:class>1010</ns5:class>
        </ns5:GeneralSpace>
      </ns4:cellSpaceMember>
      <ns4:cellSpaceMember>
        <ns5:GeneralSpace ns2:id="C_R2">
          <ns4:cellSpaceGeometry><ns4:Geometry2D><ns2:Polygon><ns2:exterior><ns2:LinearRing><ns2:posList srsDimension="3">5 7 0 9 7 0 9 11 0 5 11 0 5 7 0</ns2:posList></ns2:LinearRing></ns2:exterior></ns2:Polygon></ns4:Geometry2D></ns4:cellSpaceGeometry>
          <ns4:duality ns3:href="#S_R2"/>
          <ns4:partialboundedBy ns3:href="#B_R2"/>
          <ns5:class>1160</ns5:class>
        </ns5:GeneralSpace>
      </ns4:cellSpaceMember>
      <ns4:cellSpaceMember>
        <ns5:ConnectionSpace ns2:id="C_D1">
          <ns4:duality ns3:href="#S_D1"/>
        </ns5:ConnectionSpace>
      </ns4:cellSpaceMember>
      <ns4:cellSpaceMember>
        <ns5:TransitionSpace ns2:id="C_ST0">
          <ns4:cellSpaceGeometry><ns4:Geometry2D><ns2:Polygon><ns2:exterior><ns2:LinearRing><ns2:posList srsDimension="3">14 4 0 17 4 0 17 7 0 14 7 0 14 4 0</ns2:posList></ns2:LinearRing></ns2:exterior></ns2:Polygon></ns4:Geometry2D></ns4:cellSpaceGeometry>
          <ns4:duality ns3:href="#S_ST0"/>
          <ns5:function>Stairs</ns5:function>
        </ns5:TransitionSpace>
      </ns4:cellSpaceMember>
      <ns4:cellSpaceMember>
        <ns5:NonNavigableSpace ns2:id="C_SH0">
          <ns4:cellSpaceGeometry><ns4:Geometry2D><ns2:Polygon><ns2:exterior><ns2:LinearRing><ns2:posList srsDimension="3">9 7 0 11 7 0 11 9 0 9 9 0 9 7 0</ns2:posList></ns2:LinearRing></ns2:exterior></ns2:Polygon></ns4:Geometry2D></ns4:cellSpaceGeometry>
          <ns2:name>Schacht</ns2:name>
        </ns5:NonNavigableSpace>
      </ns4:cellSpaceMember>
      <ns4:cellSpaceMember>
        <ns5:TransitionSpace ns2:id="C_C1">
          <ns4:cellSpaceGeometry><ns4:Geometry2D><ns2:Polygon><ns2:exterior><ns2:LinearRing><ns2:posList srsDimension="3">0 4 3.5 14 4 3.5 14 7 3.5 0 7 3.5 0 4 3.5</ns2:posList></ns2:LinearRing></ns2:exterior></ns2:Polygon></ns4:Geometry2D></ns4:cellSpaceGeometry>
          <ns4:duality ns3:href="#S_C1"/>
        </ns5:TransitionSpace>
      </ns4:cellSpaceMember>
      <ns4:cellSpaceMember>
        <ns5:GeneralSpace ns2:id="C_R3">
          <ns4:cellSpaceGeometry><ns4:Geometry2D><ns2:Polygon><ns2:exterior><ns2:LinearRing><ns2:posList srsDimension="3">0 7 3.5 5 7 3.5 5 11 3.5 0 11 3.5 0 7 3.5</ns2:posList></ns2:LinearRing></ns2:exterior></ns2:Polygon></ns4:Geometry2D></ns4:cellSpaceGeometry>
          <ns4:duality ns3:href="#S_R3"/>
          <ns4:partialboundedBy ns3:href="#B_R3"/>
          <ns5:class>1000</ns5:class>
        </ns5:GeneralSpace>
      </ns4:cellSpaceMember>
      <ns4:cellSpaceMember>
        <ns5:TransitionSpace ns2:id="C_ST1">
          <ns4:cellSpaceGeometry><ns4:Geometry2D><ns2:Polygon><ns2:exterior><ns2:LinearRing><ns2:posList srsDimension="3">14 4 3.5 17 4 3.5 17 7 3.5 14 7 3.5 14 4 3.5</ns2:posList></ns2:LinearRing></ns2:exterior></ns2:Polygon></ns4:Geometry2D></ns4:cellSpaceGeometry>
          <ns4:duality ns3:href="#S_ST1"/>
          <ns5:function>Stairs</ns5:function>
        </ns5:TransitionSpace>
      </ns4:cellSpaceMember>
      <ns4:cellSpaceBoundaryMember>
        <ns5:ConnectionBoundary ns2:id="B_R2">
          <ns4:duality ns3:href="#T4"/>
          <ns4:cellSpaceBoundaryGeometry><ns4:geometry2D><ns2:LineString><ns2:posList srsDimension="3">6 7 0 8 7 0</ns2:posList></ns2:LineString></ns4:geometry2D></ns4:cellSpaceBoundaryGeometry>
        </ns5:ConnectionBoundary>
      </ns4:cellSpaceBoundaryMember>
      <ns4:cellSpaceBoundaryMember>
        <ns5:ConnectionBoundary ns2:id="B_R3">
          <ns4:duality ns3:href="#T7"/>
          <ns4:cellSpaceBoundaryGeometry><ns4:geometry2D><ns2:LineString><ns2:posList srsDimension="3">1 7 3.5 3 7 3.5</ns2:posList></ns2:LineString></ns4:geometry2D></ns4:cellSpaceBoundaryGeometry>
        </ns5:ConnectionBoundary>
      </ns4:cellSpaceBoundaryMember>
      <ns4:cellSpaceBoundaryMember>
        <ns4:CellSpaceBoundary ns2:id="B_wall1">
          <ns4:cellSpaceBoundaryGeometry><ns4:geometry2D><ns2:LineString><ns2:posList srsDimension="3">0 4 0 14 4 0</ns2:posList></ns2:LineString></ns4:geometry2D></ns4:cellSpaceBoundaryGeometry>
        </ns4:CellSpaceBoundary>
      </ns4:cellSpaceBoundaryMember>
    </ns4:PrimalSpaceFeatures>
  </ns4:primalSpaceFeatures>
  <ns4:multiLayeredGraph>
    <ns4:MultiLayeredGraph ns2:id="MLG">
      <ns4:spaceLayers ns2:id="SLs">
        <ns4:spaceLayerMember>
          <ns4:SpaceLayer ns2:id="SL_EG">
            <ns4:nodes ns2:id="N_SL_EG">
              <ns4:stateMember>
                <ns4:State ns2:id="S_A0">
                  <ns4:duality ns3:href="#C_A0"/>
                  <ns4:connects ns3:href="#T1"/>
                  <ns4:geometry><ns2:Point ns2:id="P_S_A0"><ns2:pos srsDimension="3">-1 5.5 0</ns2:pos></ns2:Point></ns4:geometry>
                </ns4:State>
              </ns4:stateMember>
              <ns4:stateMember>
                <ns4:State ns2:id="S_C0">
                  <ns4:duality ns3:href="#C_C0"/>
                  <ns4:connects ns3:href="#T1"/>
                  <ns4:connects ns3:href="#T2"/>
                  <ns4:connects ns3:href="#T4"/>
                  <ns4:connects ns3:href="#T5"/>
                  <ns4:geometry><ns2:Point ns2:id="P_S_C0"><ns2:pos srsDimension="3">7 5.5 0</ns2:pos></ns2:Point></ns4:geometry>
                </ns4:State>
              </ns4:stateMember>
              <ns4:stateMember>
                <ns4:State ns2:id="S_R1">
                  <ns4:duality ns3:href="#C_R1"/>
                  <ns4:connects ns3:href="#T3"/>
                  <ns4:geometry><ns2:Point ns2:id="P_S_R1"><ns2:pos srsDimension="3">2.5 9 0</ns2:pos></ns2:Point></ns4:geometry>
                </ns4:State>
              </ns4:stateMember>
              <ns4:stateMember>
                <ns4:State ns2:id="S_R2">
                  <ns4:connects ns3:href="#T4"/>
                  <ns4:geometry><ns2:Point ns2:id="P_S_R2"><ns2:pos srsDimension="3">7 9 0</ns2:pos></ns2:Point></ns4:geometry>
                </ns4:State>
              </ns4:stateMember>
              <ns4:stateMember>
                <ns4:State ns2:id="S_D1">
                  <ns4:duality ns3:href="#C_D1"/>
                  <ns4:connects ns3:href="#T2"/>
                  <ns4:connects ns3:href="#T3"/>
                  <ns4:geometry><ns2:Point ns2:id="P_S_D1"><ns2:pos srsDimension="3">2.5 7 0</ns2:pos></ns2:Point></ns4:geometry>
                </ns4:State>
              </ns4:stateMember>
              <ns4:stateMember>
                <ns4:State ns2:id="S_ST0">
                  <ns4:duality ns3:href="#C_ST0"/>
                  <ns4:connects ns3:href="#T5"/>
                  <ns4:geometry><ns2:Point ns2:id="P_S_ST0"><ns2:pos srsDimension="3">15.5 5.5 0</ns2:pos></ns2:Point></ns4:geometry>
                </ns4:State>
              </ns4:stateMember>
            </ns4:nodes>
            <ns4:edges ns2:id="E_SL_EG">
              <ns4:transitionMember>
                <ns4:Transition ns2:id="T1">
                  <ns4:weight>1.0</ns4:weight>
                  <ns4:connects ns3:href="#S_A0"/>
                  <ns4:connects ns3:href="#S_C0"/>
                  <ns4:geometry><ns2:LineString ns2:id="L_T1"><ns2:posList srsDimension="3">-1 5.5 0 7 5.5 0</ns2:posList></ns2:LineString></ns4:geometry>
                </ns4:Transition>
              </ns4:transitionMember>
              <ns4:transitionMember>
                <ns4:Transition ns2:id="T2">
                  <ns4:weight>1.0</ns4:weight>
                  <ns4:connects ns3:href="#S_C0"/>
                  <ns4:connects ns3:href="#S_D1"/>
                  <ns4:geometry><ns2:LineString ns2:id="L_T2"><ns2:posList srsDimension="3">7 5.5 0 2.5 7 0</ns2:posList></ns2:LineString></ns4:geometry>
                </ns4:Transition>
              </ns4:transitionMember>
              <ns4:transitionMember>
                <ns4:Transition ns2:id="T3">
                  <ns4:weight>1.0</ns4:weight>
                  <ns4:connects ns3:href="#S_D1"/>
                  <ns4:connects ns3:href="#S_R1"/>
                  <ns4:geometry><ns2:LineString ns2:id="L_T3"><ns2:posList srsDimension="3">2.5 7 0 2.5 9 0</ns2:posList></ns2:LineString></ns4:geometry>
                </ns4:Transition>
              </ns4:transitionMember>
              <ns4:transitionMember>
                <ns4:Transition ns2:id="T4">
                  <ns4:weight>1.0</ns4:weight>
                  <ns4:connects ns3:href="#S_C0"/>
                  <ns4:connects ns3:href="#S_R2"/>
                  <ns4:duality ns3:href="#B_R2"/>
                  <ns4:geometry><ns2:LineString ns2:id="L_T4"><ns2:posList srsDimension="3">7 5.5 0 7 9 0</ns2:posList></ns2:LineString></ns4:geometry>
                </ns4:Transition>
              </ns4:transitionMember>
              <ns4:transitionMember>
                <ns4:Transition ns2:id="T5">
                  <ns4:weight>1.0</ns4:weight>
                  <ns4:connects ns3:href="#S_C0"/>
                  <ns4:connects ns3:href="S_ST0"/>
                  <ns4:geometry><ns2:LineString ns2:id="L_T5"><ns2:posList srsDimension="3">7 5.5 0 15.5 5.5 0</ns2:posList></ns2:LineString></ns4:geometry>
                </ns4:Transition>
              </ns4:transitionMember>
            </ns4:edges>
          </ns4:SpaceLayer>
        </ns4:spaceLayerMember>
        <ns4:spaceLayerMember>
          <ns4:SpaceLayer ns2:id="SL_OG">
            <ns4:nodes ns2:id="N_SL_OG">
              <ns4:stateMember>
                <ns4:State ns2:id="S_C1">
                  <ns4:duality ns3:href="#C_C1"/>
                  <ns4:connects ns3:href="#T6"/>
                  <ns4:connects ns3:href="#T7"/>
                  <ns4:geometry><ns2:Point ns2:id="P_S_C1"><ns2:pos srsDimension="3">7 5.5 3.5</ns2:pos></ns2:Point></ns4:geometry>
                </ns4:State>
              </ns4:stateMember>
              <ns4:stateMember>
                <ns4:State ns2:id="S_R3">
                  <ns4:duality ns3:href="#C_R3"/>
                  <ns4:connects ns3:href="#T7"/>
                  <ns4:geometry><ns2:Point ns2:id="P_S_R3"><ns2:pos srsDimension="3">2.5 9 3.5</ns2:pos></ns2:Point></ns4:geometry>
                </ns4:State>
              </ns4:stateMember>
              <ns4:stateMember>
                <ns4:State ns2:id="S_ST1">
                  <ns4:duality ns3:href="#C_ST1"/>
                  <ns4:connects ns3:href="#T6"/>
                  <ns4:geometry><ns2:Point ns2:id="P_S_ST1"><ns2:pos srsDimension="3">15.5 5.5 3.5</ns2:pos></ns2:Point></ns4:geometry>
                </ns4:State>
              </ns4:stateMember>
            </ns4:nodes>
            <ns4:edges ns2:id="E_SL_OG">
              <ns4:transitionMember>
                <ns4:Transition ns2:id="T6">
                  <ns4:weight>1.0</ns4:weight>
                  <ns4:connects ns3:href="#S_ST1"/>
                  <ns4:connects ns3:href="#S_C1"/>
                  <ns4:geometry><ns2:LineString ns2:id="L_T6"><ns2:posList srsDimension="3">15.5 5.5 3.5 7 5.5 3.5</ns2:posList></ns2:LineString></ns4:geometry>
                </ns4:Transition>
              </ns4:transitionMember>
              <ns4:transitionMember>
                <ns4:Transition ns2:id="T7">
                  <ns4:weight>1.0</ns4:weight>
                  <ns4:connects ns3:href="#S_C1"/>
                  <ns4:connects ns3:href="#S_R3"/>
                  <ns4:duality ns3:href="#B_R3"/>
                  <ns4:geometry><ns2:LineString ns2:id="L_T7"><ns2:posList srsDimension="3">7 5.5 3.5 2.5 9 3.5</ns2:posList></ns2:LineString></ns4:geometry>
                </ns4:Transition>
              </ns4:transitionMember>
            </ns4:edges>
          </ns4:SpaceLayer>
        </ns4:spaceLayerMember>
      </ns4:spaceLayers>
      <ns4:interEdges ns2:id="IE">
        <ns4:interLayerConnectionMember>
          <ns4:InterLayerConnection ns2:id="ILC_stairs">
            <ns4:typeOfTopoExpression>EQUALS</ns4:typeOfTopoExpression>
            <ns4:comment>stair core</ns4:comment>
            <ns4:interConnects ns3:href="#S_ST0"/>
            <ns4:interConnects ns3:href="#S_ST1"/>
            <ns4:ConnectedLayers ns3:href="#SL_EG"/>
            <ns4:ConnectedLayers ns3:href="#SL_OG"/>
          </ns4:InterLayerConnection>
        </ns4:interLayerConnectionMember>
      </ns4:interEdges>
    </ns4:MultiLayeredGraph>
  </ns4:multiLayeredGraph>
</ns4:IndoorFeatures>
