<?xml version="1.0"?>
<!-- invalid study: a reference strain for a ligament the base model does not have -->
<ankle_study name="corpus" version="1">
  <base_model file="../../xml/planar_ankle.xml"/>
  <perturb geometry="true" materials="true" radii="false"/>
  <approaches>
    <approach name="literature" reference_strain="0.02">
      <strain ligament="ATF" value="0.03"/>
      <strain ligament="ACL" value="0.01"/>
    </approach>
  </approaches>
  <runs>
    <run id="1" geo_mod="0.5" mat_mod="0.5" m="5" candidates="2" seed="7"/>
  </runs>
</ankle_study>
