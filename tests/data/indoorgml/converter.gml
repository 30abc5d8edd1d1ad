<?xml version="1.0" encoding="UTF-8" standalone="yes"?>
<!-- relnav test file in the form IFC-to-IndoorGML converters write: one SpaceLayer per storey, attributes on the State, code numbers, mixed spellings, a sensor layer -->
<core:IndoorFeatures xmlns:gml="http://www.opengis.net/gml/3.2" xmlns:xlink="http://www.w3.org/1999/xlink" xmlns:core="http://www.opengis.net/indoorgml/1.0/core" xmlns:navi="http://www.opengis.net/indoorgml/1.0/navigation" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:schemaLocation="http://www.opengis.net/indoorgml/1.0/core http://schemas.opengis.net/indoorgml/1.0/indoorgmlcore.xsd http://www.opengis.net/indoorgml/1.0/navigation http://schemas.opengis.net/indoorgml/1.0/indoorgmlnavi.xsd" gml:id="IFs_1">
  <gml:name>Institutsgebaeude</gml:name>
  <gml:boundedBy xsi:nil="true"/>
  <core:primalSpaceFeatures>
    <core:PrimalSpaceFeatures gml:id="PS_1">
      <gml:boundedBy xsi:nil="true"/>
      <core:cellSpaceMember>
        <navi:GeneralSpace gml:id="CS_F0_hall">
          <gml:name>EG.01</gml:name><core:cellSpaceGeometry><core:Geometry2D><gml:Polygon><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">0 0 0 10 0 0 10 4 0 0 4 0 0 0 0</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></core:Geometry2D></core:cellSpaceGeometry>
          <core:duality xlink:href="#ST_F0_hall"/>
        </navi:GeneralSpace>
      </core:cellSpaceMember>
      <core:cellSpaceMember>
        <navi:TransitionSpace gml:id="CS_F0_corr">
          <gml:name>EG.02</gml:name><navi:class>CORRIDOR</navi:class><core:cellSpaceGeometry><core:Geometry2D><gml:Polygon><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">0 4 0 14 4 0 14 7 0 0 7 0 0 4 0</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></core:Geometry2D></core:cellSpaceGeometry>
          <core:duality xlink:href="#ST_F0_corr"/>
        </navi:TransitionSpace>
      </core:cellSpaceMember>
      <core:cellSpaceMember>
        <navi:GeneralSpace gml:id="CS_F0_101">
          <gml:name>EG.03</gml:name><navi:class>1000</navi:class><core:cellSpaceGeometry><core:Geometry2D><gml:Polygon><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">0 7 0 5 7 0 5 11 0 0 11 0 0 7 0</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></core:Geometry2D></core:cellSpaceGeometry>
          <core:duality xlink:href="#ST_F0_101"/>
        </navi:GeneralSpace>
      </core:cellSpaceMember>
      <core:cellSpaceMember>
        <navi:GeneralSpace gml:id="CS_F0_wc">
          <gml:name>EG.04</gml:name><core:cellSpaceGeometry><core:Geometry2D><gml:Polygon><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">5 7 0 9 7 0 9 11 0 5 11 0 5 7 0</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></core:Geometry2D></core:cellSpaceGeometry>
          <core:duality xlink:href="#ST_F0_wc"/>
        </navi:GeneralSpace>
      </core:cellSpaceMember>
      <core:cellSpaceMember>
        <navi:TransitionSpace gml:id="CS_F0_stair">
          <gml:name>EG.05</gml:name><core:cellSpaceGeometry><core:Geometry2D><gml:Polygon><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">14 4 0 17 4 0 17 7 0 14 7 0 14 4 0</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></core:Geometry2D></core:cellSpaceGeometry>
          <core:duality xlink:href="#ST_F0_stair"/>
        </navi:TransitionSpace>
      </core:cellSpaceMember>
      <core:cellSpaceMember>
        <navi:TransitionSpace gml:id="CS_F0_lift">
          <gml:name>EG.06</gml:name><core:cellSpaceGeometry><core:Geometry2D><gml:Polygon><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">9 7 0 11 7 0 11 9 0 9 9 0 9 7 0</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></core:Geometry2D></core:cellSpaceGeometry>
          <core:duality xlink:href="#ST_F0_lift"/>
        </navi:TransitionSpace>
      </core:cellSpaceMember>
      <core:cellSpaceMember>
        <navi:ConnectionSpace gml:id="CS_F0_d101">
          <gml:name>EG.03-T1</gml:name>
          <core:duality xlink:href="#ST_F0_d101"/>
        </navi:ConnectionSpace>
      </core:cellSpaceMember>
      <core:cellSpaceMember>
        <navi:TransitionSpace gml:id="CS_F1_corr">
          <gml:name>OG1.01</gml:name><core:cellSpaceGeometry><core:Geometry3D><gml:Solid><gml:exterior><gml:Shell><gml:surfaceMember><gml:Polygon><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">0 4 3.5 0 7 3.5 14 7 3.5 14 4 3.5 0 4 3.5</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></gml:surfaceMember><gml:surfaceMember><gml:Polygon><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">0 4 6.5 14 4 6.5 14 7 6.5 0 7 6.5 0 4 6.5</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></gml:surfaceMember><gml:surfaceMember><gml:Polygon><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">0 4 3.5 14 4 3.5 14 4 6.5 0 4 6.5 0 4 3.5</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></gml:surfaceMember><gml:surfaceMember><gml:Polygon><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">14 4 3.5 14 7 3.5 14 7 6.5 14 4 6.5 14 4 3.5</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></gml:surfaceMember><gml:surfaceMember><gml:Polygon><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">14 7 3.5 0 7 3.5 0 7 6.5 14 7 6.5 14 7 3.5</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></gml:surfaceMember><gml:surfaceMember><gml:Polygon><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">0 7 3.5 0 4 3.5 0 4 6.5 0 7 6.5 0 7 3.5</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></gml:surfaceMember></gml:Shell></gml:exterior></gml:Solid></core:Geometry3D></core:cellSpaceGeometry>
          <core:duality xlink:href="#ST_F1_corr"/>
        </navi:TransitionSpace>
      </core:cellSpaceMember>
      <core:cellSpaceMember>
        <navi:GeneralSpace gml:id="CS_F1_201">
          <gml:name>OG1.02</gml:name><core:cellSpaceGeometry><core:Geometry3D><gml:Solid><gml:exterior><gml:Shell><gml:surfaceMember><gml:Polygon><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">0 7 3.5 0 11 3.5 5 11 3.5 5 7 3.5 0 7 3.5</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></gml:surfaceMember><gml:surfaceMember><gml:Polygon><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">0 7 6.5 5 7 6.5 5 11 6.5 0 11 6.5 0 7 6.5</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></gml:surfaceMember><gml:surfaceMember><gml:Polygon><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">0 7 3.5 5 7 3.5 5 7 6.5 0 7 6.5 0 7 3.5</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></gml:surfaceMember><gml:surfaceMember><gml:Polygon><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">5 7 3.5 5 11 3.5 5 11 6.5 5 7 6.5 5 7 3.5</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></gml:surfaceMember><gml:surfaceMember><gml:Polygon><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">5 11 3.5 0 11 3.5 0 11 6.5 5 11 6.5 5 11 3.5</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></gml:surfaceMember><gml:surfaceMember><gml:Polygon><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">0 11 3.5 0 7 3.5 0 7 6.5 0 11 6.5 0 11 3.5</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></gml:surfaceMember></gml:Shell></gml:exterior></gml:Solid></core:Geometry3D></core:cellSpaceGeometry>
          <core:duality xlink:href="#ST_F1_201"/>
        </navi:GeneralSpace>
      </core:cellSpaceMember>
      <core:cellSpaceMember>
        <navi:GeneralSpace gml:id="CS_F1_202">
          <gml:name>Room 202</gml:name><core:cellSpaceGeometry><core:Geometry3D><gml:Solid><gml:exterior><gml:Shell><gml:surfaceMember><gml:Polygon><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">5 7 3.5 5 11 3.5 9 11 3.5 9 7 3.5 5 7 3.5</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></gml:surfaceMember><gml:surfaceMember><gml:Polygon><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">5 7 6.5 9 7 6.5 9 11 6.5 5 11 6.5 5 7 6.5</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></gml:surfaceMember><gml:surfaceMember><gml:Polygon><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">5 7 3.5 9 7 3.5 9 7 6.5 5 7 6.5 5 7 3.5</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></gml:surfaceMember><gml:surfaceMember><gml:Polygon><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">9 7 3.5 9 11 3.5 9 11 6.5 9 7 6.5 9 7 3.5</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></gml:surfaceMember><gml:surfaceMember><gml:Polygon><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">9 11 3.5 5 11 3.5 5 11 6.5 9 11 6.5 9 11 3.5</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></gml:surfaceMember><gml:surfaceMember><gml:Polygon><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">5 11 3.5 5 7 3.5 5 7 6.5 5 11 6.5 5 11 3.5</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></gml:surfaceMember></gml:Shell></gml:exterior></gml:Solid></core:Geometry3D></core:cellSpaceGeometry>
          <core:duality xlink:href="#ST_F1_202"/>
        </navi:GeneralSpace>
      </core:cellSpaceMember>
      <core:cellSpaceMember>
        <navi:TransitionSpace gml:id="CS_F1_stair">
          <gml:name>OG1.05</gml:name><navi:function>vertical_passage</navi:function><core:cellSpaceGeometry><core:Geometry3D><gml:Solid><gml:exterior><gml:Shell><gml:surfaceMember><gml:Polygon><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">14 4 3.5 14 7 3.5 17 7 3.5 17 4 3.5 14 4 3.5</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></gml:surfaceMember><gml:surfaceMember><gml:Polygon><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">14 4 6.5 17 4 6.5 17 7 6.5 14 7 6.5 14 4 6.5</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></gml:surfaceMember><gml:surfaceMember><gml:Polygon><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">14 4 3.5 17 4 3.5 17 4 6.5 14 4 6.5 14 4 3.5</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></gml:surfaceMember><gml:surfaceMember><gml:Polygon><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">17 4 3.5 17 7 3.5 17 7 6.5 17 4 6.5 17 4 3.5</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></gml:surfaceMember><gml:surfaceMember><gml:Polygon><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">17 7 3.5 14 7 3.5 14 7 6.5 17 7 6.5 17 7 3.5</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></gml:surfaceMember><gml:surfaceMember><gml:Polygon><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">14 7 3.5 14 4 3.5 14 4 6.5 14 7 6.5 14 7 3.5</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></gml:surfaceMember></gml:Shell></gml:exterior></gml:Solid></core:Geometry3D></core:cellSpaceGeometry>
          <core:duality xlink:href="#ST_F1_stair"/>
        </navi:TransitionSpace>
      </core:cellSpaceMember>
      <core:cellSpaceMember>
        <navi:TransitionSpace gml:id="CS_F1_lift">
          <gml:name>OG1.06</gml:name><core:cellSpaceGeometry><core:Geometry3D><gml:Solid><gml:exterior><gml:Shell><gml:surfaceMember><gml:Polygon><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">9 7 3.5 9 9 3.5 11 9 3.5 11 7 3.5 9 7 3.5</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></gml:surfaceMember><gml:surfaceMember><gml:Polygon><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">9 7 6.5 11 7 6.5 11 9 6.5 9 9 6.5 9 7 6.5</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></gml:surfaceMember><gml:surfaceMember><gml:Polygon><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">9 7 3.5 11 7 3.5 11 7 6.5 9 7 6.5 9 7 3.5</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></gml:surfaceMember><gml:surfaceMember><gml:Polygon><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">11 7 3.5 11 9 3.5 11 9 6.5 11 7 6.5 11 7 3.5</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></gml:surfaceMember><gml:surfaceMember><gml:Polygon><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">11 9 3.5 9 9 3.5 9 9 6.5 11 9 6.5 11 9 3.5</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></gml:surfaceMember><gml:surfaceMember><gml:Polygon><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">9 9 3.5 9 7 3.5 9 7 6.5 9 9 6.5 9 9 3.5</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></gml:surfaceMember></gml:Shell></gml:exterior></gml:Solid></core:Geometry3D></core:cellSpaceGeometry>
          <core:duality xlink:href="#ST_F1_lift"/>
        </navi:TransitionSpace>
      </core:cellSpaceMember>
      <core:cellSpaceMember>
        <navi:TransitionSpace gml:id="CS_F1_link">
          <gml:name>OG1.07</gml:name><core:cellSpaceGeometry><core:Geometry3D><gml:Solid><gml:exterior><gml:Shell><gml:surfaceMember><gml:Polygon><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">0 0 3.5 0 4 3.5 14 4 3.5 14 0 3.5 0 0 3.5</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></gml:surfaceMember><gml:surfaceMember><gml:Polygon><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">0 0 6.5 14 0 6.5 14 4 6.5 0 4 6.5 0 0 6.5</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></gml:surfaceMember><gml:surfaceMember><gml:Polygon><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">0 0 3.5 14 0 3.5 14 0 6.5 0 0 6.5 0 0 3.5</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></gml:surfaceMember><gml:surfaceMember><gml:Polygon><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">14 0 3.5 14 4 3.5 14 4 6.5 14 0 6.5 14 0 3.5</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></gml:surfaceMember><gml:surfaceMember><gml:Polygon><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">14 4 3.5 0 4 3.5 0 4 6.5 14 4 6.5 14 4 3.5</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></gml:surfaceMember><gml:surfaceMember><gml:Polygon><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">0 4 3.5 0 0 3.5 0 0 6.5 0 4 6.5 0 4 3.5</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></gml:surfaceMember></gml:Shell></gml:exterior></gml:Solid></core:Geometry3D></core:cellSpaceGeometry>
          <core:duality xlink:href="#ST_F1_link"/>
        </navi:TransitionSpace>
      </core:cellSpaceMember>
      <core:cellSpaceMember>
        <navi:AnchorSpace gml:id="CS_F1_exit">
          <gml:name>OG1.08</gml:name><core:cellSpaceGeometry><core:Geometry3D><gml:Solid><gml:exterior><gml:Shell><gml:surfaceMember><gml:Polygon><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">-2 4 3.5 -2 7 3.5 0 7 3.5 0 4 3.5 -2 4 3.5</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></gml:surfaceMember><gml:surfaceMember><gml:Polygon><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">-2 4 6.5 0 4 6.5 0 7 6.5 -2 7 6.5 -2 4 6.5</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></gml:surfaceMember><gml:surfaceMember><gml:Polygon><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">-2 4 3.5 0 4 3.5 0 4 6.5 -2 4 6.5 -2 4 3.5</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></gml:surfaceMember><gml:surfaceMember><gml:Polygon><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">0 4 3.5 0 7 3.5 0 7 6.5 0 4 6.5 0 4 3.5</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></gml:surfaceMember><gml:surfaceMember><gml:Polygon><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">0 7 3.5 -2 7 3.5 -2 7 6.5 0 7 6.5 0 7 3.5</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></gml:surfaceMember><gml:surfaceMember><gml:Polygon><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">-2 7 3.5 -2 4 3.5 -2 4 6.5 -2 7 6.5 -2 7 3.5</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></gml:surfaceMember></gml:Shell></gml:exterior></gml:Solid></core:Geometry3D></core:cellSpaceGeometry>
          <core:duality xlink:href="#ST_F1_exit"/>
        </navi:AnchorSpace>
      </core:cellSpaceMember>
    </core:PrimalSpaceFeatures>
  </core:primalSpaceFeatures>
  <core:multiLayeredGraph>
    <core:MultiLayeredGraph gml:id="MLG_1">
      <core:spaceLayers gml:id="SLs_1">
        <core:spaceLayerMember>
          <core:SpaceLayer gml:id="SL_F0">
            <gml:name>EG</gml:name>
            <core:nodes gml:id="N_SL_F0">
              <core:stateMember>
                <core:State gml:id="ST_F0_hall">
                  <navi:usage>Entrance Hall</navi:usage>
                  <core:duality xlink:href="#CS_F0_hall"/>
                  <core:geometry><gml:Point gml:id="PT_ST_F0_hall"><gml:pos srsDimension="3">5 2 0</gml:pos></gml:Point></core:geometry>
                </core:State>
              </core:stateMember>
              <core:stateMember>
                <core:State gml:id="ST_F0_corr">
                  <core:duality xlink:href="#CS_F0_corr"/>
                  <core:geometry><gml:Point gml:id="PT_ST_F0_corr"><gml:pos srsDimension="3">7 5.5 0</gml:pos></gml:Point></core:geometry>
                </core:State>
              </core:stateMember>
              <core:stateMember>
                <core:State gml:id="ST_F0_101">
                  <core:duality xlink:href="#CS_F0_101"/>
                  <core:geometry><gml:Point gml:id="PT_ST_F0_101"><gml:pos srsDimension="3">2.5 9 0</gml:pos></gml:Point></core:geometry>
                </core:State>
              </core:stateMember>
              <core:stateMember>
                <core:State gml:id="ST_F0_wc">
                  <navi:usage>Toilets</navi:usage>
                  <core:duality xlink:href="#CS_F0_wc"/>
                  <core:geometry><gml:Point gml:id="PT_ST_F0_wc"><gml:pos srsDimension="3">7 9 0</gml:pos></gml:Point></core:geometry>
                </core:State>
              </core:stateMember>
              <core:stateMember>
                <core:State gml:id="ST_F0_stair">
                  <navi:function>VerticalPassage</navi:function>
                  <core:duality xlink:href="#CS_F0_stair"/>
                  <core:geometry><gml:Point gml:id="PT_ST_F0_stair"><gml:pos srsDimension="3">15.5 5.5 0</gml:pos></gml:Point></core:geometry>
                </core:State>
              </core:stateMember>
              <core:stateMember>
                <core:State gml:id="ST_F0_lift">
                  <navi:class>verticalpassage</navi:class><gml:name>Lift A</gml:name>
                  <core:duality xlink:href="#CS_F0_lift"/>
                  <core:geometry><gml:Point gml:id="PT_ST_F0_lift"><gml:pos srsDimension="3">10 8 0</gml:pos></gml:Point></core:geometry>
                </core:State>
              </core:stateMember>
              <core:stateMember>
                <core:State gml:id="ST_F0_d101">
                  <core:duality xlink:href="#CS_F0_d101"/>
                  <core:geometry><gml:Point gml:id="PT_ST_F0_d101"><gml:pos srsDimension="3">2.5 7 0</gml:pos></gml:Point></core:geometry>
                </core:State>
              </core:stateMember>
            </core:nodes>
            <core:edges gml:id="E_SL_F0">
              <core:transitionMember>
                <core:Transition gml:id="TR_F0_hall_F0_corr">
                  <core:weight>1.0</core:weight>
                  <core:connects xlink:href="#ST_F0_hall"/>
                  <core:connects xlink:href="#ST_F0_corr"/>
                  <core:geometry><gml:LineString gml:id="LS_TR_F0_hall_F0_corr"><gml:posList srsDimension="3">5 2 0 7 5.5 0</gml:posList></gml:LineString></core:geometry>
                </core:Transition>
              </core:transitionMember>
              <core:transitionMember>
                <core:Transition gml:id="TR_F0_corr_F0_d101">
                  <core:weight>1.0</core:weight>
                  <core:connects xlink:href="#ST_F0_corr"/>
                  <core:connects xlink:href="#ST_F0_d101"/>
                  <core:geometry><gml:LineString gml:id="LS_TR_F0_corr_F0_d101"><gml:posList srsDimension="3">7 5.5 0 2.5 7 0</gml:posList></gml:LineString></core:geometry>
                </core:Transition>
              </core:transitionMember>
              <core:transitionMember>
                <core:Transition gml:id="TR_F0_d101_F0_101">
                  <core:weight>1.0</core:weight>
                  <core:connects xlink:href="#ST_F0_d101"/>
                  <core:connects xlink:href="#ST_F0_101"/>
                  <core:geometry><gml:LineString gml:id="LS_TR_F0_d101_F0_101"><gml:posList srsDimension="3">2.5 7 0 2.5 9 0</gml:posList></gml:LineString></core:geometry>
                </core:Transition>
              </core:transitionMember>
              <core:transitionMember>
                <core:Transition gml:id="TR_F0_corr_F0_wc">
                  <core:weight>1.0</core:weight>
                  <core:connects xlink:href="#ST_F0_corr"/>
                  <core:connects xlink:href="#ST_F0_wc"/>
                  <core:geometry><gml:LineString gml:id="LS_TR_F0_corr_F0_wc"><gml:posList srsDimension="3">7 5.5 0 7 9 0</gml:posList></gml:LineString></core:geometry>
                </core:Transition>
              </core:transitionMember>
              <core:transitionMember>
                <core:Transition gml:id="TR_F0_corr_F0_stair">
                  <core:weight>1.0</core:weight>
                  <core:connects xlink:href="#ST_F0_corr"/>
                  <core:connects xlink:href="#ST_F0_stair"/>
                  <core:geometry><gml:LineString gml:id="LS_TR_F0_corr_F0_stair"><gml:posList srsDimension="3">7 5.5 0 15.5 5.5 0</gml:posList></gml:LineString></core:geometry>
                </core:Transition>
              </core:transitionMember>
              <core:transitionMember>
                <core:Transition gml:id="TR_F0_wc_F0_lift">
                  <core:weight>1.0</core:weight>
                  <core:connects xlink:href="#ST_F0_wc"/>
                  <core:connects xlink:href="#ST_F0_lift"/>
                  <core:geometry><gml:LineString gml:id="LS_TR_F0_wc_F0_lift"><gml:posList srsDimension="3">7 9 0 10 8 0</gml:posList></gml:LineString></core:geometry>
                </core:Transition>
              </core:transitionMember>
            </core:edges>
          </core:SpaceLayer>
        </core:spaceLayerMember>
        <core:spaceLayerMember>
          <core:SpaceLayer gml:id="SL_F1">
            <gml:name>OG1</gml:name>
            <core:nodes gml:id="N_SL_F1">
              <core:stateMember>
                <core:State gml:id="ST_F1_corr">
                  <navi:function>horizontal_passage</navi:function>
                  <core:duality xlink:href="#CS_F1_corr"/>
                  <core:geometry><gml:Point gml:id="PT_ST_F1_corr"><gml:pos srsDimension="3">7 5.5 3.5</gml:pos></gml:Point></core:geometry>
                </core:State>
              </core:stateMember>
              <core:stateMember>
                <core:State gml:id="ST_F1_201">
                  <navi:usage>Guest-Room</navi:usage>
                  <core:duality xlink:href="#CS_F1_201"/>
                  <core:geometry><gml:Point gml:id="PT_ST_F1_201"><gml:pos srsDimension="3">2.5 9 3.5</gml:pos></gml:Point></core:geometry>
                </core:State>
              </core:stateMember>
              <core:stateMember>
                <core:State gml:id="ST_F1_202">
                  <navi:usage>1010</navi:usage>
                  <core:duality xlink:href="#CS_F1_202"/>
                  <core:geometry><gml:Point gml:id="PT_ST_F1_202"><gml:pos srsDimension="3">7 9 3.5</gml:pos></gml:Point></core:geometry>
                </core:State>
              </core:stateMember>
              <core:stateMember>
                <core:State gml:id="ST_F1_stair">
                  <core:duality xlink:href="#CS_F1_stair"/>
                  <core:geometry><gml:Point gml:id="PT_ST_F1_stair"><gml:pos srsDimension="3">15.5 5.5 3.5</gml:pos></gml:Point></core:geometry>
                </core:State>
              </core:stateMember>
              <core:stateMember>
                <core:State gml:id="ST_F1_lift">
                  <navi:class>VERTICAL-PASSAGE</navi:class>
                  <core:duality xlink:href="#CS_F1_lift"/>
                  <core:geometry><gml:Point gml:id="PT_ST_F1_lift"><gml:pos srsDimension="3">10 8 3.5</gml:pos></gml:Point></core:geometry>
                </core:State>
              </core:stateMember>
              <core:stateMember>
                <core:State gml:id="ST_F1_link">
                  <navi:function>1120</navi:function>
                  <core:duality xlink:href="#CS_F1_link"/>
                  <core:geometry><gml:Point gml:id="PT_ST_F1_link"><gml:pos srsDimension="3">7 2 3.5</gml:pos></gml:Point></core:geometry>
                </core:State>
              </core:stateMember>
              <core:stateMember>
                <core:State gml:id="ST_F1_exit">
                  <navi:usage>EmergencyExit</navi:usage>
                  <core:duality xlink:href="#CS_F1_exit"/>
                  <core:geometry><gml:Point gml:id="PT_ST_F1_exit"><gml:pos srsDimension="3">-1 5.5 3.5</gml:pos></gml:Point></core:geometry>
                </core:State>
              </core:stateMember>
            </core:nodes>
            <core:edges gml:id="E_SL_F1">
              <core:transitionMember>
                <core:Transition gml:id="TR_F1_corr_F1_201">
                  <core:weight>1.0</core:weight>
                  <core:connects xlink:href="#ST_F1_corr"/>
                  <core:connects xlink:href="#ST_F1_201"/>
                  <core:geometry><gml:LineString gml:id="LS_TR_F1_corr_F1_201"><gml:posList srsDimension="3">7 5.5 3.5 2.5 9 3.5</gml:posList></gml:LineString></core:geometry>
                </core:Transition>
              </core:transitionMember>
              <core:transitionMember>
                <core:Transition gml:id="TR_F1_corr_F1_202">
                  <core:weight>1.0</core:weight>
                  <core:connects xlink:href="#ST_F1_corr"/>
                  <core:connects xlink:href="#ST_F1_202"/>
                  <core:geometry><gml:LineString gml:id="LS_TR_F1_corr_F1_202"><gml:posList srsDimension="3">7 5.5 3.5 7 9 3.5</gml:posList></gml:LineString></core:geometry>
                </core:Transition>
              </core:transitionMember>
              <core:transitionMember>
                <core:Transition gml:id="TR_F1_corr_F1_stair">
                  <core:weight>1.0</core:weight>
                  <core:connects xlink:href="#ST_F1_corr"/>
                  <core:connects xlink:href="#ST_F1_stair"/>
                  <core:geometry><gml:LineString gml:id="LS_TR_F1_corr_F1_stair"><gml:posList srsDimension="3">7 5.5 3.5 15.5 5.5 3.5</gml:posList></gml:LineString></core:geometry>
                </core:Transition>
              </core:transitionMember>
              <core:transitionMember>
                <core:Transition gml:id="TR_F1_202_F1_lift">
                  <core:weight>1.0</core:weight>
                  <core:connects xlink:href="#ST_F1_202"/>
                  <core:connects xlink:href="#ST_F1_lift"/>
                  <core:geometry><gml:LineString gml:id="LS_TR_F1_202_F1_lift"><gml:posList srsDimension="3">7 9 3.5 10 8 3.5</gml:posList></gml:LineString></core:geometry>
                </core:Transition>
              </core:transitionMember>
              <core:transitionMember>
                <core:Transition gml:id="TR_F1_corr_F1_link">
                  <core:weight>1.0</core:weight>
                  <core:connects xlink:href="#ST_F1_corr"/>
                  <core:connects xlink:href="#ST_F1_link"/>
                  <core:geometry><gml:LineString gml:id="LS_TR_F1_corr_F1_link"><gml:posList srsDimension="3">7 5.5 3.5 7 2 3.5</gml:posList></gml:LineString></core:geometry>
                </core:Transition>
              </core:transitionMember>
              <core:transitionMember>
                <core:Transition gml:id="TR_F1_corr_F1_exit">
                  <core:weight>1.0</core:weight>
                  <core:connects xlink:href="#ST_F1_corr"/>
                  <core:connects xlink:href="#ST_F1_exit"/>
                  <core:geometry><gml:LineString gml:id="LS_TR_F1_corr_F1_exit"><gml:posList srsDimension="3">7 5.5 3.5 -1 5.5 3.5</gml:posList></gml:LineString></core:geometry>
                </core:Transition>
              </core:transitionMember>
            </core:edges>
          </core:SpaceLayer>
        </core:spaceLayerMember>
        <core:spaceLayerMember>
          <core:SpaceLayer gml:id="SL_WIFI">
            <gml:name>WiFi access points</gml:name>
            <core:nodes gml:id="N_WIFI">
              <core:stateMember><core:State gml:id="ST_AP1"><gml:name>AP corridor EG</gml:name><core:geometry><gml:Point gml:id="PT_AP1"><gml:pos srsDimension="3">7 5.5 2.8</gml:pos></gml:Point></core:geometry></core:State></core:stateMember>
            </core:nodes>
            <core:edges gml:id="E_WIFI"/>
          </core:SpaceLayer>
        </core:spaceLayerMember>
      </core:spaceLayers>
      <core:interEdges gml:id="IE_1">
        <core:interLayerConnectionMember>
          <core:InterLayerConnection gml:id="ILC_1">
            <core:typeOfTopoExpression>OVERLAPS</core:typeOfTopoExpression>
            <core:interConnects xlink:href="#ST_F0_stair"/>
            <core:interConnects xlink:href="#ST_F1_stair"/>
            <core:connectedLayers xlink:href="#SL_F0"/>
            <core:connectedLayers xlink:href="#SL_F1"/>
          </core:InterLayerConnection>
        </core:interLayerConnectionMember>
        <core:interLayerConnectionMember>
          <core:InterLayerConnection gml:id="ILC_2">
            <core:typeOfTopoExpression>OVERLAPS</core:typeOfTopoExpression>
            <core:interConnects xlink:href="#ST_F0_lift"/>
            <core:interConnects xlink:href="#ST_F1_lift"/>
            <core:connectedLayers xlink:href="#SL_F0"/>
            <core:connectedLayers xlink:href="#SL_F1"/>
          </core:InterLayerConnection>
        </core:interLayerConnectionMember>
        <core:interLayerConnectionMember>
          <core:InterLayerConnection gml:id="ILC_3">
            <core:typeOfTopoExpression>WITHIN</core:typeOfTopoExpression>
            <core:interConnects xlink:href="#ST_AP1"/>
            <core:interConnects xlink:href="#ST_F0_corr"/>
            <core:connectedLayers xlink:href="#SL_WIFI"/>
            <core:connectedLayers xlink:href="#SL_F0"/>
          </core:InterLayerConnection>
        </core:interLayerConnectionMember>
      </core:interEdges>
    </core:MultiLayeredGraph>
  </core:multiLayeredGraph>
</core:IndoorFeatures>
