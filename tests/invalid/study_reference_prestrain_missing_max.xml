<?xml version="1.0"?>
<!-- invalid study: target rest strains without an upper end -->
<ankle_study name="corpus" version="1">
  <base_model file="../../xml/planar_ankle.xml"/>
  <perturb geometry="true" materials="true" radii="false"/>
  <reference_prestrain rest_strain_min="0"/>
  <runs>
    <run id="1" geo_mod="0.5" mat_mod="0.5" m="5" candidates="2" seed="7"/>
  </runs>
</ankle_study>
