<?xml version="1.0"?>
<!-- invalid study: perturb geometry="1" -->
<ankle_study name="corpus" version="1">
  <base_model file="../../xml/planar_ankle.xml"/>
  <perturb geometry="1" materials="true" radii="false"/>
  <approaches random="3"/>
  <runs>
    <run id="1" geo_mod="0.5" mat_mod="0.5" m="5" candidates="2" seed="7"/>
    <run id="2" geo_mod="1.5" mat_mod="0.5" m="7" candidates="2" seed="7"/>
  </runs>
</ankle_study>
