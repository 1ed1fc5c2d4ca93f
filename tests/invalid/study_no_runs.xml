<?xml version="1.0"?>
<!-- invalid study: a study with no runs -->
<ankle_study name="corpus" version="1">
  <base_model file="../../xml/planar_ankle.xml"/>
  <perturb geometry="true" materials="true" radii="false"/>
  <approaches random="3"/>
  <runs>
  </runs>
</ankle_study>
