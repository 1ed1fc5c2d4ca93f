<?xml version="1.0"?>
<!-- invalid study: m = 0 (Eq. (2) would perturb nothing) -->
<ankle_study name="corpus" version="1">
  <base_model file="../../xml/planar_ankle.xml"/>
  <perturb geometry="true" materials="true" radii="false"/>
  <approaches random="3"/>
  <runs>
    <run id="1" geo_mod="0.5" mat_mod="0.5" m="0" candidates="2" seed="7"/>
    <run id="2" geo_mod="1.5" mat_mod="0.5" m="7" candidates="2" seed="7"/>
  </runs>
</ankle_study>
