<?xml version="1.0"?>
<!--
  The reference ankle of xml/planar_ankle.xml as tabulated, with a free (6-DOF) joint:
  every point keeps its z, so the medial ligaments (z = -15) and the lateral ones
  (z = +15) no longer act in one plane, the two contact pairs (z = -10, +10) sit side by
  side, and flexion couples to inversion-eversion, internal-external rotation and z.

  Frames: x anterior, y superior, z lateral; both segment frames coincide at the
  reference pose. The format is documented in xml/README.md.
-->
<ankle_model name="reference ankle, free joint" version="1">
  <units length="mm" force="N" moment="N*m" modulus="MPa"/>
  <bodies>
    <body name="tibia_fibula" fixed="true"/>
    <body name="talus_calcaneus"/>
  </bodies>
  <joint type="free" parent="tibia_fibula" child="talus_calcaneus"/>
  <ligaments>
    <!-- medial (z < 0): anterior tibiotalar, tibiocalcaneal, posterior tibiotalar -->
    <ligament name="ATT" A="10" B="40" slack_factor="1">
      <origin body="tibia_fibula" x="6" y="6" z="-15"/>
      <insertion body="talus_calcaneus" x="20" y="-4" z="-15"/>
    </ligament>
    <ligament name="TC" A="13" B="40" slack_factor="1">
      <origin body="tibia_fibula" x="2" y="3" z="-15"/>
      <insertion body="talus_calcaneus" x="8" y="-26" z="-15"/>
    </ligament>
    <ligament name="PTT" A="10" B="40" slack_factor="1">
      <origin body="tibia_fibula" x="-3" y="5" z="-15"/>
      <insertion body="talus_calcaneus" x="-17" y="-6" z="-15"/>
    </ligament>
    <!-- lateral (z > 0): anterior talofibular, calcaneofibular, posterior talofibular -->
    <ligament name="ATF" A="10" B="40" slack_factor="1">
      <origin body="tibia_fibula" x="4" y="-4" z="15"/>
      <insertion body="talus_calcaneus" x="20" y="-10" z="15"/>
    </ligament>
    <ligament name="CF" A="13" B="40" slack_factor="1">
      <origin body="tibia_fibula" x="-4" y="-10" z="15"/>
      <insertion body="talus_calcaneus" x="-14" y="-36" z="15"/>
    </ligament>
    <ligament name="PTF" A="10" B="40" slack_factor="1">
      <origin body="tibia_fibula" x="-6" y="-6" z="15"/>
      <insertion body="talus_calcaneus" x="-26" y="-14" z="15"/>
    </ligament>
  </ligaments>
  <contacts>
    <!-- the talus (convex) in the sockets of the tibia and fibula (concave), medial and lateral -->
    <contact name="medial">
      <concave body="tibia_fibula" x="0" y="-1" z="-10" radius="22" E="30" nu="0.4"/>
      <convex body="talus_calcaneus" x="0" y="0" z="-10" radius="21" E="30" nu="0.4"/>
    </contact>
    <contact name="lateral">
      <concave body="tibia_fibula" x="0" y="-1" z="10" radius="22" E="30" nu="0.4"/>
      <convex body="talus_calcaneus" x="0" y="0" z="10" radius="21" E="30" nu="0.4"/>
    </contact>
  </contacts>
  <!-- flexion moment about z of the tibia-fibula frame, swept from -5 to 5 N*m -->
  <load moment_min="-5" moment_max="5" steps="51"/>
  <solver tolerance="1e-8" newton_iterations="50" assembler_iterations="3000" ipopt_iterations="500" subdivisions="8"/>
</ankle_model>
