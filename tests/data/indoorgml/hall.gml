<?xml version="1.0" encoding="UTF-8"?>
<!-- relnav test file: the core namespace as the default namespace, the entrance is a "Hall"
     (a horizontal passage by default, so no label names the goal), attributes on States,
     a State without a cell that carries only a class code -->
<IndoorFeatures xmlns="http://www.opengis.net/indoorgml/1.0/core"
    xmlns:navi="http://www.opengis.net/indoorgml/1.0/navigation"
    xmlns:gml="http://www.opengis.net/gml/3.2" xmlns:xlink="http://www.w3.org/1999/xlink" gml:id="IF">
  <gml:name>hall_building</gml:name>
  <primalSpaceFeatures>
    <PrimalSpaceFeatures gml:id="PSF">
      <cellSpaceMember>
        <navi:GeneralSpace gml:id="R-HALL">
          <gml:name>Hall</gml:name>
          <navi:usage>Hall</navi:usage>
          <duality xlink:href="#N-HALL"/>
        </navi:GeneralSpace>
      </cellSpaceMember>
      <cellSpaceMember>
        <navi:TransitionSpace gml:id="R-CORR">
          <gml:name>Gang</gml:name>
          <duality xlink:href="#N-CORR"/>
        </navi:TransitionSpace>
      </cellSpaceMember>
      <cellSpaceMember>
        <navi:GeneralSpace gml:id="R-1">
          <gml:name>1</gml:name>
          <duality xlink:href="#N-1"/>
        </navi:GeneralSpace>
      </cellSpaceMember>
      <cellSpaceMember>
        <navi:TransitionSpace gml:id="R-ST">
          <gml:name>T1</gml:name>
          <duality xlink:href="#N-ST"/>
        </navi:TransitionSpace>
      </cellSpaceMember>
    </PrimalSpaceFeatures>
  </primalSpaceFeatures>
  <multiLayeredGraph>
    <MultiLayeredGraph gml:id="MLG">
      <spaceLayers gml:id="SLS">
        <spaceLayerMember>
          <SpaceLayer gml:id="TOPO">
            <nodes gml:id="NODES">
              <stateMember><State gml:id="N-HALL"><duality xlink:href="#R-HALL"/>
                <geometry><gml:Point gml:id="P-HALL"><gml:pos>5 2</gml:pos></gml:Point></geometry></State></stateMember>
              <stateMember><State gml:id="N-CORR"><navi:usage>hallway</navi:usage><duality xlink:href="#R-CORR"/>
                <geometry><gml:Point gml:id="P-CORR"><gml:pos>5 5</gml:pos></gml:Point></geometry></State></stateMember>
              <stateMember><State gml:id="N-1"><navi:class>ROOM</navi:class><duality xlink:href="#R-1"/>
                <geometry><gml:Point gml:id="P-1"><gml:pos>2 8</gml:pos></gml:Point></geometry></State></stateMember>
              <stateMember><State gml:id="N-2"><navi:class>1000</navi:class>
                <geometry><gml:Point gml:id="P-2"><gml:pos>8 8</gml:pos></gml:Point></geometry></State></stateMember>
              <stateMember><State gml:id="N-ST"><navi:function>Stairway</navi:function><duality xlink:href="#R-ST"/>
                <geometry><gml:Point gml:id="P-ST"><gml:pos>12 5</gml:pos></gml:Point></geometry></State></stateMember>
            </nodes>
            <edges gml:id="EDGES">
              <transitionMember><Transition gml:id="T-1"><weight>1</weight><connects xlink:href="#N-HALL"/><connects xlink:href="#N-CORR"/></Transition></transitionMember>
              <transitionMember><Transition gml:id="T-2"><weight>1</weight><connects xlink:href="#N-CORR"/><connects xlink:href="#N-1"/></Transition></transitionMember>
              <transitionMember><Transition gml:id="T-3"><weight>1</weight><connects xlink:href="#N-CORR"/><connects xlink:href="#N-2"/></Transition></transitionMember>
              <transitionMember><Transition gml:id="T-4"><weight>1</weight><connects xlink:href="#N-CORR"/><connects xlink:href="#N-ST"/></Transition></transitionMember>
            </edges>
          </SpaceLayer>
        </spaceLayerMember>
      </spaceLayers>
    </MultiLayeredGraph>
  </multiLayeredGraph>
</IndoorFeatures>
