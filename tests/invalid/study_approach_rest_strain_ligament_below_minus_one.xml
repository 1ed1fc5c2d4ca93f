<?xml version="1.0"?>
<!-- invalid study: one ligament's strain at the rest below -1 -->
<ankle_study name="corpus" version="1">
  <base_model file="../../xml/planar_ankle.xml"/>
  <perturb geometry="true" materials="true" radii="false"/>
  <approaches>
    <approach name="at rest" rest_strain="0.02">
      <strain ligament="ATF" value="-1.5"/>
    </approach>
  </approaches>
  <runs>
    <run id="1" geo_mod="0.5" mat_mod="0.5" m="5" candidates="2" seed="7"/>
  </runs>
</ankle_study>
