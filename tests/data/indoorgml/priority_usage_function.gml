<?xml version="1.0" encoding="UTF-8"?>
<core:IndoorFeatures gml:id="IFs" xmlns:core="http://www.opengis.net/indoorgml/1.0/core"
    xmlns:navi="http://www.opengis.net/indoorgml/1.0/navigation"
    xmlns:gml="http://www.opengis.net/gml/3.2" xmlns:xlink="http://www.w3.org/1999/xlink">
  <core:primalSpaceFeatures>
    <core:PrimalSpaceFeatures gml:id="PS">
      <core:cellSpaceMember>
        <navi:GeneralSpace gml:id="C_a">
          <navi:usage>Office space</navi:usage>
          <navi:function>Corridor</navi:function>
          <core:duality xlink:href="#S_a"/>
        </navi:GeneralSpace>
      </core:cellSpaceMember>
      <core:cellSpaceMember>
        <navi:GeneralSpace gml:id="C_b">
          <navi:usage>Entrance hall</navi:usage>
          <core:duality xlink:href="#S_b"/>
        </navi:GeneralSpace>
      </core:cellSpaceMember>
    </core:PrimalSpaceFeatures>
  </core:primalSpaceFeatures>
  <core:multiLayeredGraph><core:MultiLayeredGraph gml:id="MLG"><core:spaceLayers><core:SpaceLayers gml:id="SLs"><core:spaceLayerMember><core:SpaceLayer gml:id="L0">
    <core:nodes><core:Nodes gml:id="N0">
      <core:stateMember><core:State gml:id="S_a"><core:duality xlink:href="#C_a"/></core:State></core:stateMember>
      <core:stateMember><core:State gml:id="S_b"><core:duality xlink:href="#C_b"/></core:State></core:stateMember>
    </core:Nodes></core:nodes>
    <core:edges><core:Edges gml:id="E0">
      <core:transitionMember><core:Transition gml:id="T1"><core:connects xlink:href="#S_a"/><core:connects xlink:href="#S_b"/></core:Transition></core:transitionMember>
    </core:Edges></core:edges>
  </core:SpaceLayer></core:spaceLayerMember></core:SpaceLayers></core:spaceLayers></core:MultiLayeredGraph></core:multiLayeredGraph>
</core:IndoorFeatures>
