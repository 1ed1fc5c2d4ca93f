<?xml version="1.0"?>
<!-- The first four candidates of xml/study_subtalar.xml's runs 1 and 2 (the same draws), for
     the test of the error's range over the neutral zones on a tree model
     (tests/test_tree_study.cpp): run 2's fourth candidate has a strain-free variant whose
     rest lies inside a neutral zone. The strain-free approach alone. -->
<ankle_study name="subtalar zones" version="1">
  <base_model file="../../xml/ankle_subtalar.xml"/>
  <perturb geometry="true" materials="true" radii="false"/>
  <approaches>
    <approach name="strain-free" slack_factor="1"/>
  </approaches>
  <runs>
    <run id="1" geo_mod="0.5" mat_mod="0.5" m="5" candidates="4" seed="20240105"/>
    <run id="2" geo_mod="0.5" mat_mod="0.5" m="7" candidates="4" seed="20240105"/>
  </runs>
</ankle_study>
