<?xml version="1.0"?>
<!-- A small study for the Python tests of run_study(precision=...): two runs and two
     approaches, so that a precision study of two batches a run takes a few seconds. -->
<ankle_study name="small precision study" version="1">
  <base_model file="../../xml/planar_ankle.xml"/>
  <approaches>
    <approach name="strain-free" slack_factor="1"/>
    <approach name="2% shortening" slack_factor="0.98"/>
  </approaches>
  <runs>
    <run id="a" geo_mod="0.5" mat_mod="0.5" m="5" candidates="10" seed="11"/>
    <run id="b" geo_mod="1.5" mat_mod="0.5" m="5" candidates="10" seed="12"/>
  </runs>
</ankle_study>
