<?xml version="1.0" encoding="UTF-8"?>
<!-- relnav test file: a clean two-storey IndoorGML 1.0 navigation graph -->
<core:IndoorFeatures gml:id="IFs" xmlns:core="http://www.opengis.net/indoorgml/1.0/core"
    xmlns:navi="http://www.opengis.net/indoorgml/1.0/navigation"
    xmlns:gml="http://www.opengis.net/gml/3.2" xmlns:xlink="http://www.w3.org/1999/xlink">
  <gml:name>clean_office</gml:name>
  <core:primalSpaceFeatures>
    <core:PrimalSpaceFeatures gml:id="PS">
      <core:cellSpaceMember>
        <navi:GeneralSpace gml:id="C_lobby">
          <gml:name>Main lobby</gml:name>
          <navi:usage>Entrance Hall</navi:usage>
          <core:cellSpaceGeometry><core:Geometry2D><gml:Polygon gml:id="G_C_lobby"><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">0 0 0 10 0 0 10 4 0 0 4 0 0 0 0</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></core:Geometry2D></core:cellSpaceGeometry>
          <core:duality xlink:href="#S_lobby"/>
        </navi:GeneralSpace>
      </core:cellSpaceMember>
      <core:cellSpaceMember>
        <navi:TransitionSpace gml:id="C_corridor0">
          <navi:function>Corridor</navi:function>
          <core:cellSpaceGeometry><core:Geometry2D><gml:Polygon gml:id="G_C_corridor0"><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">0 4 0 12 4 0 12 7 0 0 7 0 0 4 0</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></core:Geometry2D></core:cellSpaceGeometry>
          <core:duality xlink:href="#S_corridor0"/>
        </navi:TransitionSpace>
      </core:cellSpaceMember>
      <core:cellSpaceMember>
        <navi:GeneralSpace gml:id="C_r1">
          <navi:class>Room</navi:class>
          <navi:usage>Office</navi:usage>
          <core:cellSpaceGeometry><core:Geometry2D><gml:Polygon gml:id="G_C_r1"><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">0 7 0 4 7 0 4 11 0 0 11 0 0 7 0</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></core:Geometry2D></core:cellSpaceGeometry>
          <core:duality xlink:href="#S_r1"/>
        </navi:GeneralSpace>
      </core:cellSpaceMember>
      <core:cellSpaceMember>
        <navi:GeneralSpace gml:id="C_r2">
          <navi:usage>Meeting_Room</navi:usage>
          <core:cellSpaceGeometry><core:Geometry2D><gml:Polygon gml:id="G_C_r2"><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">4 7 0 12 7 0 12 11 0 4 11 0 4 7 0</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></core:Geometry2D></core:cellSpaceGeometry>
          <core:duality xlink:href="#S_r2"/>
        </navi:GeneralSpace>
      </core:cellSpaceMember>
      <core:cellSpaceMember>
        <navi:ConnectionSpace gml:id="C_d1">
          <gml:name>door 1</gml:name>
          <core:duality xlink:href="#S_d1"/>
        </navi:ConnectionSpace>
      </core:cellSpaceMember>
      <core:cellSpaceMember>
        <navi:ConnectionSpace gml:id="C_d2">
          <gml:name>door 2</gml:name>
          <core:duality xlink:href="#S_d2"/>
        </navi:ConnectionSpace>
      </core:cellSpaceMember>
      <core:cellSpaceMember>
        <navi:TransitionSpace gml:id="C_stairs">
          <navi:function>Stairs</navi:function>
          <core:cellSpaceGeometry><core:Geometry2D><gml:Polygon gml:id="G_C_stairs"><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">12 4 0 14 4 0 14 7 0 12 7 0 12 4 0</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></core:Geometry2D></core:cellSpaceGeometry>
          <core:duality xlink:href="#S_stairs"/>
        </navi:TransitionSpace>
      </core:cellSpaceMember>
      <core:cellSpaceMember>
        <navi:TransitionSpace gml:id="C_corridor1">
          <navi:function>Hallway</navi:function>
          <core:cellSpaceGeometry><core:Geometry2D><gml:Polygon gml:id="G_C_corridor1"><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">0 4 3 12 4 3 12 7 3 0 7 3 0 4 3</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></core:Geometry2D></core:cellSpaceGeometry>
          <core:duality xlink:href="#S_corridor1"/>
        </navi:TransitionSpace>
      </core:cellSpaceMember>
      <core:cellSpaceMember>
        <navi:GeneralSpace gml:id="C_r3">
          <navi:usage>Office</navi:usage>
          <core:cellSpaceGeometry><core:Geometry2D><gml:Polygon gml:id="G_C_r3"><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">0 7 3 6 7 3 6 11 3 0 11 3 0 7 3</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></core:Geometry2D></core:cellSpaceGeometry>
          <core:duality xlink:href="#S_r3"/>
        </navi:GeneralSpace>
      </core:cellSpaceMember>
      <core:cellSpaceMember>
        <core:CellSpace gml:id="C_r4">
          <gml:name>Storage room 1.4</gml:name>
          <core:cellSpaceGeometry><core:Geometry2D><gml:Polygon gml:id="G_C_r4"><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">6 7 3 12 7 3 12 11 3 6 11 3 6 7 3</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></core:Geometry2D></core:cellSpaceGeometry>
          <core:duality xlink:href="#S_r4"/>
        </core:CellSpace>
      </core:cellSpaceMember>
      <core:cellSpaceMember>
        <navi:AnchorSpace gml:id="C_exit">
          <navi:usage>Emergency Exit</navi:usage>
          <core:cellSpaceGeometry><core:Geometry2D><gml:Polygon gml:id="G_C_exit"><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">-2 4 3 0 4 3 0 7 3 -2 7 3 -2 4 3</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></core:Geometry2D></core:cellSpaceGeometry>
          <core:duality xlink:href="#S_exit"/>
        </navi:AnchorSpace>
      </core:cellSpaceMember>
    </core:PrimalSpaceFeatures>
  </core:primalSpaceFeatures>
  <core:multiLayeredGraph>
    <core:MultiLayeredGraph gml:id="MLG">
      <core:spaceLayers gml:id="SLs">
        <core:spaceLayerMember>
          <core:SpaceLayer gml:id="SL1">
            <core:nodes gml:id="N1">
              <core:stateMember>
                <core:State gml:id="S_lobby">
                  <core:duality xlink:href="#C_lobby"/>
                  <core:geometry><gml:Point gml:id="P_S_lobby"><gml:pos>5 2 0</gml:pos></gml:Point></core:geometry>
                </core:State>
              </core:stateMember>
              <core:stateMember>
                <core:State gml:id="S_corridor0">
                  <core:duality xlink:href="#C_corridor0"/>
                  <core:geometry><gml:Point gml:id="P_S_corridor0"><gml:pos>5 5.5 0</gml:pos></gml:Point></core:geometry>
                </core:State>
              </core:stateMember>
              <core:stateMember>
                <core:State gml:id="S_r1">
                  <core:duality xlink:href="#C_r1"/>
                  <core:geometry><gml:Point gml:id="P_S_r1"><gml:pos>2 9 0</gml:pos></gml:Point></core:geometry>
                </core:State>
              </core:stateMember>
              <core:stateMember>
                <core:State gml:id="S_r2">
                  <core:duality xlink:href="#C_r2"/>
                  <core:geometry><gml:Point gml:id="P_S_r2"><gml:pos>8 9 0</gml:pos></gml:Point></core:geometry>
                </core:State>
              </core:stateMember>
              <core:stateMember>
                <core:State gml:id="S_d1">
                  <core:duality xlink:href="#C_d1"/>
                  <core:geometry><gml:Point gml:id="P_S_d1"><gml:pos>2 7 0</gml:pos></gml:Point></core:geometry>
                </core:State>
              </core:stateMember>
              <core:stateMember>
                <core:State gml:id="S_d2">
                  <core:duality xlink:href="#C_d2"/>
                  <core:geometry><gml:Point gml:id="P_S_d2"><gml:pos>8 7 0</gml:pos></gml:Point></core:geometry>
                </core:State>
              </core:stateMember>
              <core:stateMember>
                <core:State gml:id="S_stairs">
                  <core:duality xlink:href="#C_stairs"/>
                  <core:geometry><gml:Point gml:id="P_S_stairs"><gml:pos>13 5.5 0</gml:pos></gml:Point></core:geometry>
                </core:State>
              </core:stateMember>
              <core:stateMember>
                <core:State gml:id="S_corridor1">
                  <core:duality xlink:href="#C_corridor1"/>
                  <core:geometry><gml:Point gml:id="P_S_corridor1"><gml:pos>5 5.5 3</gml:pos></gml:Point></core:geometry>
                </core:State>
              </core:stateMember>
              <core:stateMember>
                <core:State gml:id="S_r3">
                  <core:duality xlink:href="#C_r3"/>
                  <core:geometry><gml:Point gml:id="P_S_r3"><gml:pos>3 9 3</gml:pos></gml:Point></core:geometry>
                </core:State>
              </core:stateMember>
              <core:stateMember>
                <core:State gml:id="S_r4">
                  <core:duality xlink:href="#C_r4"/>
                  <core:geometry><gml:Point gml:id="P_S_r4"><gml:pos>9 9 3</gml:pos></gml:Point></core:geometry>
                </core:State>
              </core:stateMember>
              <core:stateMember>
                <core:State gml:id="S_exit">
                  <core:duality xlink:href="#C_exit"/>
                  <core:geometry><gml:Point gml:id="P_S_exit"><gml:pos>-1 5.5 3</gml:pos></gml:Point></core:geometry>
                </core:State>
              </core:stateMember>
            </core:nodes>
            <core:edges gml:id="E1">
              <core:transitionMember>
                <core:Transition gml:id="T_lobby_corridor0">
                  <core:weight>1</core:weight>
                  <core:connects xlink:href="#S_lobby"/>
                  <core:connects xlink:href="#S_corridor0"/>
                  <core:geometry><gml:LineString gml:id="L_T_lobby_corridor0"><gml:posList srsDimension="3">5 2 0 5 5.5 0</gml:posList></gml:LineString></core:geometry>
                </core:Transition>
              </core:transitionMember>
              <core:transitionMember>
                <core:Transition gml:id="T_corridor0_d1">
                  <core:weight>1</core:weight>
                  <core:connects xlink:href="#S_corridor0"/>
                  <core:connects xlink:href="#S_d1"/>
                  <core:geometry><gml:LineString gml:id="L_T_corridor0_d1"><gml:posList srsDimension="3">5 5.5 0 2 7 0</gml:posList></gml:LineString></core:geometry>
                </core:Transition>
              </core:transitionMember>
              <core:transitionMember>
                <core:Transition gml:id="T_d1_r1">
                  <core:weight>1</core:weight>
                  <core:connects xlink:href="#S_d1"/>
                  <core:connects xlink:href="#S_r1"/>
                  <core:geometry><gml:LineString gml:id="L_T_d1_r1"><gml:posList srsDimension="3">2 7 0 2 9 0</gml:posList></gml:LineString></core:geometry>
                </core:Transition>
              </core:transitionMember>
              <core:transitionMember>
                <core:Transition gml:id="T_corridor0_d2">
                  <core:weight>1</core:weight>
                  <core:connects xlink:href="#S_corridor0"/>
                  <core:connects xlink:href="#S_d2"/>
                  <core:geometry><gml:LineString gml:id="L_T_corridor0_d2"><gml:posList srsDimension="3">5 5.5 0 8 7 0</gml:posList></gml:LineString></core:geometry>
                </core:Transition>
              </core:transitionMember>
              <core:transitionMember>
                <core:Transition gml:id="T_d2_r2">
                  <core:weight>1</core:weight>
                  <core:connects xlink:href="#S_d2"/>
                  <core:connects xlink:href="#S_r2"/>
                  <core:geometry><gml:LineString gml:id="L_T_d2_r2"><gml:posList srsDimension="3">8 7 0 8 9 0</gml:posList></gml:LineString></core:geometry>
                </core:Transition>
              </core:transitionMember>
              <core:transitionMember>
                <core:Transition gml:id="T_corridor0_stairs">
                  <core:weight>1</core:weight>
                  <core:connects xlink:href="#S_corridor0"/>
                  <core:connects xlink:href="#S_stairs"/>
                  <core:geometry><gml:LineString gml:id="L_T_corridor0_stairs"><gml:posList srsDimension="3">5 5.5 0 13 5.5 0</gml:posList></gml:LineString></core:geometry>
                </core:Transition>
              </core:transitionMember>
              <core:transitionMember>
                <core:Transition gml:id="T_stairs_corridor1">
                  <core:weight>1</core:weight>
                  <core:connects xlink:href="#S_stairs"/>
                  <core:connects xlink:href="#S_corridor1"/>
                  <core:geometry><gml:LineString gml:id="L_T_stairs_corridor1"><gml:posList srsDimension="3">13 5.5 0 5 5.5 3</gml:posList></gml:LineString></core:geometry>
                </core:Transition>
              </core:transitionMember>
              <core:transitionMember>
                <core:Transition gml:id="T_corridor1_r3">
                  <core:weight>1</core:weight>
                  <core:connects xlink:href="#S_corridor1"/>
                  <core:connects xlink:href="#S_r3"/>
                  <core:geometry><gml:LineString gml:id="L_T_corridor1_r3"><gml:posList srsDimension="3">5 5.5 3 3 9 3</gml:posList></gml:LineString></core:geometry>
                </core:Transition>
              </core:transitionMember>
              <core:transitionMember>
                <core:Transition gml:id="T_corridor1_r4">
                  <core:weight>1</core:weight>
                  <core:connects xlink:href="#S_corridor1"/>
                  <core:connects xlink:href="#S_r4"/>
                  <core:geometry><gml:LineString gml:id="L_T_corridor1_r4"><gml:posList srsDimension="3">5 5.5 3 9 9 3</gml:posList></gml:LineString></core:geometry>
                </core:Transition>
              </core:transitionMember>
              <core:transitionMember>
                <core:Transition gml:id="T_corridor1_exit">
                  <core:weight>1</core:weight>
                  <core:connects xlink:href="#S_corridor1"/>
                  <core:connects xlink:href="#S_exit"/>
                  <core:geometry><gml:LineString gml:id="L_T_corridor1_exit"><gml:posList srsDimension="3">5 5.5 3 -1 5.5 3</gml:posList></gml:LineString></core:geometry>
                </core:Transition>
              </core:transitionMember>
            </core:edges>
          </core:SpaceLayer>
        </core:spaceLayerMember>
      </core:spaceLayers>
    </core:MultiLayeredGraph>
  </core:multiLayeredGraph>
</core:IndoorFeatures>
