<?xml version="1.0"?>
<!-- A reference dataset whose prestrain is controlled exactly: each candidate's target
     strain of each ligament at its own rest is drawn uniformly from 0–4 % (in place of
     Eq. (2)'s slack factors) and its slack lengths are solved jointly with that rest, so
     the reference prestrains are the drawn ones (candidates.jsonl records them as
     rest_strain_target). The approaches are the paper's with 2 % held at the rest; the
     random ones still draw Eq. (2) with the run's m. The runs are the paper's runs 1 and
     3 (Table 1). The format is described in xml/README.md. -->
<ankle_study name="Controlled reference prestrain (0-4 % at the rest) on the reference planar ankle" version="1">
  <base_model file="planar_ankle.xml"/>
  <perturb geometry="true" materials="true" radii="false"/>
  <reference_prestrain rest_strain_min="0" rest_strain_max="0.04"/>
  <approaches>
    <approach name="strain-free" slack_factor="1"/>
    <approach name="2% shortening" slack_factor="0.98"/>
    <approach name="2% at the rest" rest_strain="0.02"/>
    <approach name="random" random="eq2" count="3"/>
  </approaches>
  <runs>
    <run id="1" geo_mod="0.5" mat_mod="0.5" m="5" candidates="500" seed="20240105"/>
    <run id="3" geo_mod="1.5" mat_mod="0.5" m="5" candidates="500" seed="20240105"/>
  </runs>
</ankle_study>
