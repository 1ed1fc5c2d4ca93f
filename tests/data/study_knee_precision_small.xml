<?xml version="1.0"?>
<!-- A small study on the knee's Lachman model (a force sweep, whose response is in mm) for the
     tests of `ankle study --precision`: one run and two approaches, one batch in about a second. -->
<ankle_study name="small knee precision study" version="1">
  <base_model file="../../xml/knee_lachman.xml"/>
  <approaches>
    <approach name="strain-free" slack_factor="1"/>
    <approach name="2% shortening" slack_factor="0.98"/>
  </approaches>
  <runs>
    <run id="a" geo_mod="0.5" mat_mod="0.5" m="5" candidates="10" seed="11"/>
  </runs>
</ankle_study>
