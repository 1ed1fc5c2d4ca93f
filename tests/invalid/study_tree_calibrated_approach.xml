<?xml version="1.0"?>
<!-- invalid study: a calibrated approach (it solves for its slack lengths) on a tree model -->
<ankle_study name="corpus" version="1">
  <base_model file="../../xml/ankle_subtalar.xml"/>
  <approaches>
    <approach name="strain-free" slack_factor="1"/>
    <approach name="fit" calibrated="slack"/>
  </approaches>
  <runs>
    <run id="1" geo_mod="0.5" mat_mod="0.5" m="5" candidates="2" seed="7"/>
  </runs>
</ankle_study>
