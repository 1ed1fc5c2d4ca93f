<?xml version="1.0"?>
<!-- invalid study: a strain of -1 held at the rest (no positive slack length) -->
<ankle_study name="corpus" version="1">
  <base_model file="../../xml/planar_ankle.xml"/>
  <perturb geometry="true" materials="true" radii="false"/>
  <approaches>
    <approach name="at rest" rest_strain="-1"/>
  </approaches>
  <runs>
    <run id="1" geo_mod="0.5" mat_mod="0.5" m="5" candidates="2" seed="7"/>
  </runs>
</ankle_study>
