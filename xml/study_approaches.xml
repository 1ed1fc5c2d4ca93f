<?xml version="1.0"?>
<!-- More prestrain approaches on the reference planar ankle than the paper's: besides
     strain-free and 2 % shortening, 3 % shortening and per-ligament strains from the
     literature, with the paper's three random approaches for context. The runs are the
     paper's runs 1 and 3 (Table 1: ±0.5 and ±1.5 mm, ±0.5 %, m = 5). The format is
     described in xml/README.md. -->
<ankle_study name="Extra prestrain approaches on the reference planar ankle" version="1">
  <base_model file="planar_ankle.xml"/>
  <perturb geometry="true" materials="true" radii="false"/>
  <approaches>
    <approach name="strain-free" slack_factor="1"/>
    <approach name="2% shortening" slack_factor="0.98"/>
    <approach name="3% shortening" slack_factor="0.97"/>
    <!-- Per-ligament strains at the rest location: the mean prestrains of the paper's run 1
         models (Ciszkiewicz 2024, Acta Bioeng. Biomech., Table 2: ATF 1.5 %, ATT 0.8 %,
         TC 1.2 %, CF 1.3 %, PTT 1.0 %, PTF 1.6 %). Every ligament is listed; the approach's
         own 0.02 (the "typical prestrain values ... close to 2 %" of the paper's
         introduction) would hold for any other. -->
    <approach name="Table 2 strains" reference_strain="0.02">
      <strain ligament="ATF" value="0.015"/>
      <strain ligament="ATT" value="0.008"/>
      <strain ligament="TC" value="0.012"/>
      <strain ligament="CF" value="0.013"/>
      <strain ligament="PTT" value="0.010"/>
      <strain ligament="PTF" value="0.016"/>
    </approach>
    <approach name="random" random="eq2" count="3"/>
  </approaches>
  <runs>
    <run id="1" geo_mod="0.5" mat_mod="0.5" m="5" candidates="500" seed="20240105"/>
    <run id="3" geo_mod="1.5" mat_mod="0.5" m="5" candidates="500" seed="20240105"/>
  </runs>
</ankle_study>
