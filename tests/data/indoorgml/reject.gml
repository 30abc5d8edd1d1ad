<?xml version="1.0" encoding="UTF-8"?>
<!-- relnav test file: a transition whose geometry matches no state -->
<core:IndoorFeatures gml:id="IFs" xmlns:core="http://www.opengis.net/indoorgml/1.0/core"
    xmlns:navi="http://www.opengis.net/indoorgml/1.0/navigation"
    xmlns:gml="http://www.opengis.net/gml/3.2" xmlns:xlink="http://www.w3.org/1999/xlink">
  <gml:name>reject</gml:name>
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
            </core:nodes>
            <core:edges gml:id="E1">
              <core:transitionMember>
                <core:Transition gml:id="T_ok">
                  <core:weight>1</core:weight>
                  <core:connects xlink:href="#S_lobby"/>
                  <core:connects xlink:href="#S_corridor0"/>
                  <core:geometry><gml:LineString gml:id="L_T_ok"><gml:posList srsDimension="3">5 2 0 5 5.5 0</gml:posList></gml:LineString></core:geometry>
                </core:Transition>
              </core:transitionMember>
              <core:transitionMember>
                <core:Transition gml:id="T_far">
                  <core:weight>1</core:weight>
                  <core:connects xlink:href="#S_corridor0"/>
                  <core:connects xlink:href="#S_r1"/>
                  <core:geometry><gml:LineString gml:id="L_T_far"><gml:posList srsDimension="3">50 50 0 60 60 0</gml:posList></gml:LineString></core:geometry>
                </core:Transition>
              </core:transitionMember>
            </core:edges>
          </core:SpaceLayer>
        </core:spaceLayerMember>
      </core:spaceLayers>
    </core:MultiLayeredGraph>
  </core:multiLayeredGraph>
</core:IndoorFeatures>
