<?xml version="1.0"?>
<!-- Prestrain held at the rest beside the paper's strain-free and 2 % shortening: the
     rest_strain approaches choose the slack lengths that give each ligament its strain at
     the approach model's own equilibrium rest (solved jointly with that rest), where
     2 % shortening sets them from the candidate's rest and lets the rest move. The
     per-ligament one holds the paper's Table 2 run-1 mean prestrains (Ciszkiewicz 2024,
     Acta Bioeng. Biomech.) at the rest. The runs are the paper's runs 1 and 3 (Table 1:
     ±0.5 and ±1.5 mm, ±0.5 %, m = 5). The format is described in xml/README.md. -->
<ankle_study name="Prestrain held at the rest on the reference planar ankle" version="1">
  <base_model file="planar_ankle.xml"/>
  <perturb geometry="true" materials="true" radii="false"/>
  <approaches>
    <approach name="strain-free" slack_factor="1"/>
    <approach name="2% shortening" slack_factor="0.98"/>
    <approach name="2% at the rest" rest_strain="0.02"/>
    <approach name="Table 2 strains at the rest" rest_strain="0.02">
      <strain ligament="ATF" value="0.015"/>
      <strain ligament="ATT" value="0.008"/>
      <strain ligament="TC" value="0.012"/>
      <strain ligament="CF" value="0.013"/>
      <strain ligament="PTT" value="0.010"/>
      <strain ligament="PTF" value="0.016"/>
    </approach>
  </approaches>
  <runs>
    <run id="1" geo_mod="0.5" mat_mod="0.5" m="5" candidates="500" seed="20240105"/>
    <run id="3" geo_mod="1.5" mat_mod="0.5" m="5" candidates="500" seed="20240105"/>
  </runs>
</ankle_study>
