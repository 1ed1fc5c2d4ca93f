<?xml version="1.0"?>
<!-- The prestrain approaches on the reference ankle with Blankevoort (1991) ligaments
     (xml/planar_ankle_blankevoort.xml): strain-free, 2 % and 3 % shortening, per-ligament
     strains from the literature, and the paper's three random approaches. Under mat_mod
     every parameter a law declares perturbable is perturbed: for blankevoort the stiffness.
     The runs are the paper's runs 1 and 3 (Table 1: ±0.5 and ±1.5 mm, ±0.5 %, m = 5).
     The format is described in xml/README.md. -->
<ankle_study name="Prestrain approaches on the Blankevoort ankle" version="1">
  <base_model file="planar_ankle_blankevoort.xml"/>
  <perturb geometry="true" materials="true" radii="false"/>
  <approaches>
    <approach name="strain-free" slack_factor="1"/>
    <approach name="2% shortening" slack_factor="0.98"/>
    <approach name="3% shortening" slack_factor="0.97"/>
    <!-- Per-ligament strains at the rest location: the mean prestrains of the paper's run 1
         models (Ciszkiewicz 2024, Acta Bioeng. Biomech., Table 2: ATF 1.5 %, ATT 0.8 %,
         TC 1.2 %, CF 1.3 %, PTT 1.0 %, PTF 1.6 %). -->
    <approach name="literature" reference_strain="0.02">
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
