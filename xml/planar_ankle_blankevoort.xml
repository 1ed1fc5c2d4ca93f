<?xml version="1.0"?>
<!--
  The reference planar ankle (xml/planar_ankle.xml: the same geometry, contacts, load
  and solver settings) with ligaments in the OpenSim way: the law of Blankevoort et al.
  (1991), as OpenSim's Blankevoort1991Ligament without damping, and slack lengths from a
  strain at the reference pose (OpenSim's setSlackLengthFromReferenceStrain).

  Where the numbers come from:
  - stiffness k = A·B·exp(B·ε_t) of the reference model's exponential law, rounded to
    1 N: 4409 N where A = 10 N, 5732 N where A = 13 N (B = 40, ε_t = 0.06). That is
    Eq. (1)'s stiffness per unit strain, dF/dε, at ε = ε_t, where Blankevoort's law turns
    linear, so the two laws are equally stiff where the toe region ends and the model's
    flexion response stays of the reference's size (within a few degrees at ±5 N·m).
    Matching at slack instead (k = A·B = 400 N) gives a joint so soft that it turns past
    70° and does not solve at ±5 N·m. It is not a measured ankle value.
  - transition_strain ε_t = 0.06, the law's default here (as in OpenSim's
    Blankevoort1991Ligament, to our knowledge); not fitted to the ankle.
  - reference_strain 0.02 on every ligament: the size of the prestrains of the paper's
    generated models (their mean never exceeded 2.2 %). No measured ankle strains are
    used; a study's literature approach can set its own per ligament.
  The format is documented in xml/README.md.
-->
<ankle_model name="reference planar ankle, Blankevoort ligaments" version="1">
  <units length="mm" force="N" moment="N*m" modulus="MPa"/>
  <bodies>
    <body name="tibia_fibula" fixed="true"/>
    <body name="talus_calcaneus"/>
  </bodies>
  <joint type="planar" parent="tibia_fibula" child="talus_calcaneus"/>
  <ligaments>
    <!-- medial (z < 0): anterior tibiotalar, tibiocalcaneal, posterior tibiotalar -->
    <ligament name="ATT" law="blankevoort" stiffness="4409" transition_strain="0.06" reference_strain="0.02">
      <origin body="tibia_fibula" x="6" y="6" z="-15"/>
      <insertion body="talus_calcaneus" x="20" y="-4" z="-15"/>
    </ligament>
    <ligament name="TC" law="blankevoort" stiffness="5732" transition_strain="0.06" reference_strain="0.02">
      <origin body="tibia_fibula" x="2" y="3" z="-15"/>
      <insertion body="talus_calcaneus" x="8" y="-26" z="-15"/>
    </ligament>
    <ligament name="PTT" law="blankevoort" stiffness="4409" transition_strain="0.06" reference_strain="0.02">
      <origin body="tibia_fibula" x="-3" y="5" z="-15"/>
      <insertion body="talus_calcaneus" x="-17" y="-6" z="-15"/>
    </ligament>
    <!-- lateral (z > 0): anterior talofibular, calcaneofibular, posterior talofibular -->
    <ligament name="ATF" law="blankevoort" stiffness="4409" transition_strain="0.06" reference_strain="0.02">
      <origin body="tibia_fibula" x="4" y="-4" z="15"/>
      <insertion body="talus_calcaneus" x="20" y="-10" z="15"/>
    </ligament>
    <ligament name="CF" law="blankevoort" stiffness="5732" transition_strain="0.06" reference_strain="0.02">
      <origin body="tibia_fibula" x="-4" y="-10" z="15"/>
      <insertion body="talus_calcaneus" x="-14" y="-36" z="15"/>
    </ligament>
    <ligament name="PTF" law="blankevoort" stiffness="4409" transition_strain="0.06" reference_strain="0.02">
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
  <!-- flexion moment about z, swept from -5 to 5 N*m -->
  <load moment_min="-5" moment_max="5" steps="51"/>
  <solver tolerance="1e-8" newton_iterations="50" assembler_iterations="3000" ipopt_iterations="500" subdivisions="8"/>
</ankle_model>
