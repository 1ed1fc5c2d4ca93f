<?xml version="1.0"?>
<!-- Table 1 of Ciszkiewicz (2024): four runs of 500 random prestrained variants of the
     reference planar ankle, each compared with the strain-free, 2 % shortening and three
     random prestrain approaches. The format is described in xml/README.md. -->
<ankle_study name="Table 1: prestrain approaches on the reference planar ankle" version="1">
  <base_model file="planar_ankle.xml"/>
  <perturb geometry="true" materials="true" radii="false"/>
  <approaches>
    <approach name="strain-free" slack_factor="1"/>
    <approach name="2% shortening" slack_factor="0.98"/>
    <approach name="random" random="eq2" count="3"/>
  </approaches>
  <runs>
    <run id="1" geo_mod="0.5" mat_mod="0.5" m="5" candidates="500" seed="20240105"/>
    <run id="2" geo_mod="0.5" mat_mod="0.5" m="7" candidates="500" seed="20240105"/>
    <run id="3" geo_mod="1.5" mat_mod="0.5" m="5" candidates="500" seed="20240105"/>
    <run id="4" geo_mod="1.5" mat_mod="0.5" m="7" candidates="500" seed="20240105"/>
  </runs>
</ankle_study>
