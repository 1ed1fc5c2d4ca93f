<?xml version="1.0"?>
<!-- invalid study: a calibration of something other than the slack lengths -->
<ankle_study name="corpus" version="1">
  <base_model file="../../xml/planar_ankle.xml"/>
  <perturb geometry="true" materials="true" radii="false"/>
  <approaches>
    <approach name="fit" calibrated="A"/>
  </approaches>
  <runs>
    <run id="1" geo_mod="0.5" mat_mod="0.5" m="5" candidates="2" seed="7"/>
  </runs>
</ankle_study>
