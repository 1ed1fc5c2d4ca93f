<?xml version="1.0"?>
<ankle_study name="one approach" version="1">
  <base_model file="../../xml/planar_ankle.xml"/>
  <approaches>
    <approach name="strain-free" slack_factor="1"/>
  </approaches>
  <runs>
    <run id="1" geo_mod="0.5" mat_mod="0.5" m="5" candidates="12" seed="7"/>
  </runs>
</ankle_study>
<!-- A study with a single approach (nothing to compare), for tests/cli_statistics.py and
     python/tests/test_study.py: its approach is on line 5, where their messages point. -->
