<?xml version="1.0"?>
<!-- The lower bound on the error of any prestrain approach, and how much of the prestrain
     a curve identifies: the calibrated approach fits the candidate's slack lengths to its
     own reference curve (model/calibration.h), from the nominal model's slack lengths, and
     the report draws how far the fitted slack lengths land from the candidate's true ones.
     A fit costs far more than a sweep, hence 100 candidates per run. The runs are the
     paper's runs 1 and 3 (Table 1: ±0.5 and ±1.5 mm, ±0.5 %, m = 5). The format is
     described in xml/README.md. -->
<ankle_study name="Calibrated slack lengths beside the paper's approaches on the reference planar ankle" version="1">
  <base_model file="planar_ankle.xml"/>
  <perturb geometry="true" materials="true" radii="false"/>
  <approaches>
    <approach name="strain-free" slack_factor="1"/>
    <approach name="2% shortening" slack_factor="0.98"/>
    <approach name="2% at the rest" rest_strain="0.02"/>
    <approach name="calibrated" calibrated="slack"/>
  </approaches>
  <runs>
    <run id="1" geo_mod="0.5" mat_mod="0.5" m="5" candidates="100" seed="20240105"/>
    <run id="3" geo_mod="1.5" mat_mod="0.5" m="5" candidates="100" seed="20240105"/>
  </runs>
</ankle_study>
