<?xml version="1.0"?>
<!--
  A prestrained variant of xml/ankle_subtalar.xml, for the tree statics' test of load
  steps that start where ligaments sit exactly at their slack length. At its rest CF and
  ITCL are at zero strain, where the exponential law's stiffness jumps from zero, the
  calcaneus's other ligaments are slack, and the stiffness's least eigenvalue is zero; the
  first load steps (-0.2 and +0.2 N*m) carry the calcaneus 5 to 9 degrees, across that
  kink, where Newton's iteration cycles.

  Every number is drawn, none is measured: this is the reference model of candidate 15 of
  run 1 of xml/study_subtalar.xml (geo_mod 0.5 mm, mat_mod 0.5 %, seed 20240105), its
  perturbed attachments, contact centres, laws' A and B, contacts' E and its slack lengths
  (from the study's drawn prestrain) copied from the study's record with every digit.
  Frames, units and the base model's sources are those of xml/ankle_subtalar.xml.
-->
<ankle_model name="subtalar ankle, ligaments at their slack length at the rest" version="1">
  <units length="mm" force="N" moment="N*m" modulus="MPa"/>
  <bodies>
    <body name="tibia_fibula" fixed="true"/>
    <body name="talus"/>
    <body name="calcaneus"/>
  </bodies>
  <joint name="talocrural" type="planar" parent="tibia_fibula" child="talus" x="0" y="0" z="0"/>
  <joint name="subtalar" type="planar" parent="talus" child="calcaneus" x="-5" y="-30" z="0"/>
  <ligaments>
    <ligament name="ATT" A="9.960215983816315" B="40.048479466708685" slack_length="17.429367454007643">
      <origin body="tibia_fibula" x="6.1349854889764295" y="6.05779589486444" z="-14.956085307641915"/>
      <insertion body="talus" x="19.8424918119692" y="-4.254488083491045" z="-14.544840779768458"/>
    </ligament>
    <ligament name="TC" A="12.996993821092486" B="39.93892202075831" slack_length="30.059629820257886">
      <origin body="tibia_fibula" x="2.1471818375077363" y="3.400714605363749" z="-15.406053667660442"/>
      <insertion body="calcaneus" x="7.621583154431701" y="-25.65732237163554" z="-14.690360568070417"/>
    </ligament>
    <ligament name="PTT" A="9.976885323730384" B="39.94804204979439" slack_length="17.21315527186373">
      <origin body="tibia_fibula" x="-2.765505255249468" y="4.816563018416777" z="-15.454593652288663"/>
      <insertion body="talus" x="-16.83642380044009" y="-5.6895858970335995" z="-15.11515457959318"/>
    </ligament>
    <ligament name="ATF" A="10.027467757403128" B="40.10093548887495" slack_length="17.316001876132276">
      <origin body="tibia_fibula" x="4.044281303805177" y="-3.7476781003938613" z="14.587945605677527"/>
      <insertion body="talus" x="19.671669024427295" y="-10.493355582784723" z="15.390659307176893"/>
    </ligament>
    <ligament name="CF" A="13.037409112679189" B="40.18672774001503" slack_length="27.708123526862884">
      <origin body="tibia_fibula" x="-4.263219723783143" y="-9.66272839324966" z="14.663193954264479"/>
      <insertion body="calcaneus" x="-14.472622753565567" y="-35.52949108562965" z="15.361820598123547"/>
    </ligament>
    <ligament name="PTF" A="10.027885337842015" B="40.1687202061853" slack_length="20.965813084691888">
      <origin body="tibia_fibula" x="-5.863606213284147" y="-6.079005887986638" z="14.546626243811383"/>
      <insertion body="talus" x="-25.72174628202045" y="-13.63564250491276" z="15.4819995965776"/>
    </ligament>
    <ligament name="ITCL" A="13.040194086782046" B="40.19168145204468" slack_length="9.22679225054662">
      <origin body="talus" x="4.008944593827034" y="-12.04730786423811" z="-2.6990080744138636"/>
      <insertion body="calcaneus" x="5.9790880843084215" y="-21.2177902252408" z="-2.921206136267981"/>
    </ligament>
    <ligament name="CL" A="12.968114944629788" B="39.96505321397166" slack_length="11.138614971593437">
      <origin body="talus" x="14.137851679175759" y="-11.369091567695074" z="7.708703970407381"/>
      <insertion body="calcaneus" x="17.490624991877954" y="-22.083747158059715" z="12.464507729398086"/>
    </ligament>
    <ligament name="PTCL" A="12.98867556509627" B="40.06809620240631" slack_length="8.751212880600983">
      <origin body="talus" x="-19.622669832443346" y="-12.95365941856294" z="-0.41264296395782274"/>
      <insertion body="calcaneus" x="-22.46223149109311" y="-21.09185441039654" z="0.26117704514799156"/>
    </ligament>
  </ligaments>
  <contacts>
    <contact name="medial">
      <concave body="tibia_fibula" x="0.3266273499437409" y="-0.6633636958866114" z="-10.292538812955515" radius="22" E="30.05947162015228" nu="0.4"/>
      <convex body="talus" x="0.2576588479427855" y="0.20349132392257263" z="-10.357194112467642" radius="21" E="30.146549265380862" nu="0.4"/>
    </contact>
    <contact name="lateral">
      <concave body="tibia_fibula" x="-0.019488895413864227" y="-1.250171903529023" z="9.54326940976192" radius="22" E="30.098504525768504" nu="0.4"/>
      <convex body="talus" x="-0.03405772174851052" y="-0.30704336048568404" z="10.317991388801119" radius="21" E="30.118022701889235" nu="0.4"/>
    </contact>
    <contact name="posterior_facet">
      <concave body="talus" x="-4.851840461691005" y="-30.896516924826273" z="0.4473056252136587" radius="21" E="29.87265189918208" nu="0.4"/>
      <convex body="calcaneus" x="-5.313703548980253" y="-30.253214233978998" z="0.0961492311147697" radius="20" E="30.05926994250335" nu="0.4"/>
    </contact>
  </contacts>
  <load body="calcaneus" moment_min="-5" moment_max="5" steps="51"/>
  <solver tolerance="1e-8" newton_iterations="50" assembler_iterations="3000" ipopt_iterations="500" subdivisions="8"/>
</ankle_model>
