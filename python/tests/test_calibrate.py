"""calibrate(): a curve the model made, fitted back; bad arguments refused like Python."""
import pytest

import ankle_prestrain as ap


def write_curve(path, model, every=5, offset=0.0):
    r = model.solve()
    with open(path, "w", encoding="utf-8") as f:
        f.write("moment_Nm,dtheta_deg\n")
        for m, d in list(zip(r.moment_Nm, r.dtheta_deg))[::every]:
            f.write(f"{m!r},{d + (offset if m != 0 else 0)!r}\n")


def test_calibrate_recovers_one_slack_length(planar_xml, tmp_path):
    known = ap.load_model(planar_xml)
    known.ligaments["ATF"].slack_length *= 1.01
    curve = tmp_path / "curve.csv"
    write_curve(curve, known)
    fitted, record = ap.calibrate(ap.load_model(planar_xml), curve, fit="ATF.slack")
    assert record["converged"] is True, record["explanation"]
    assert record["explanation"].startswith("converged: ")
    assert fitted.ligaments["ATF"].slack_length == pytest.approx(known.ligaments["ATF"].slack_length, rel=1e-6)
    assert "calibrated to" in fitted.name
    assert record["curves"][0]["file"] == str(curve)
    assert record["parameters"][0]["identifiability"]


def test_calibrate_refuses_bad_arguments(planar_xml, tmp_path):
    model = ap.load_model(planar_xml)
    curve = tmp_path / "curve.csv"
    write_curve(curve, model)
    with pytest.raises(TypeError, match="model must be"):
        ap.calibrate("model.xml", curve)
    with pytest.raises(ValueError, match="at least one curve"):
        ap.calibrate(model, [])
    with pytest.raises(ValueError, match="given twice"):
        ap.calibrate(model, [curve, curve])
    with pytest.raises(TypeError, match="max_iterations must be an int"):
        ap.calibrate(model, curve, max_iterations=2.5)
    with pytest.raises(ValueError, match=r"max_iterations must be in \[1, 10000\]"):
        ap.calibrate(model, curve, max_iterations=0)
    with pytest.raises(ValueError, match="fit: unknown ligament 'ACL'"):
        ap.calibrate(model, curve, fit="ACL.slack")


def test_calibrate_bad_curve_is_an_input_error(planar_xml, tmp_path):
    bad = tmp_path / "bad.csv"
    bad.write_text("moment_Nm,dtheta_deg\n1,9\n-3,-13,5938\n", encoding="utf-8")
    with pytest.raises(ap.InputError) as e:
        ap.calibrate(ap.load_model(planar_xml), bad)
    assert (e.value.file, e.value.line) == (str(bad), 3)
    assert "decimal commas?" in e.value.message


def test_calibrate_fits_a_tree_model(source_dir, tmp_path):
    """The knee's Lachman curve (force_N, displacement_mm) made with a stiffer ACL bundle,
    fitted back from the shipped stiffness; the record's keys in the response's unit."""
    xml = source_dir / "xml" / "knee_lachman.xml"
    known = ap.load_model(xml)
    known.ligaments["ACLpl"].stiffness *= 1.1
    r = known.solve()
    curve = tmp_path / "lachman.csv"
    with open(curve, "w", encoding="utf-8") as f:
        f.write("force_N,displacement_mm\n")
        for F, d in list(zip(r.force_N, r.displacement_mm))[::2]:
            f.write(f"{F!r},{d!r}\n")
    fitted, record = ap.calibrate(ap.load_model(xml), curve, fit="ACLpl.stiffness")
    assert record["converged"] is True, record["explanation"]
    assert fitted.ligaments["ACLpl"].stiffness == pytest.approx(known.ligaments["ACLpl"].stiffness, rel=1e-7)
    assert record["rms_mm"] < 1e-8 and "rms_deg" not in record
    assert record["curves"][0]["columns"] == ["displacement_mm"]
    assert {"force_N", "target_mm", "fitted_mm", "residual_mm"} <= set(record["steps"][0])


def test_calibrate_a_tree_models_curve_needs_its_columns(source_dir, tmp_path):
    knee = ap.load_model(source_dir / "xml" / "knee_lachman.xml")
    curve = tmp_path / "curve.csv"
    curve.write_text("moment_Nm,dtheta_deg\n1,0.5\n", encoding="utf-8")
    with pytest.raises(ap.InputError) as e:
        ap.calibrate(knee, curve)
    assert (e.value.file, e.value.line) == (str(curve), 1)
    assert "missing column 'force_N'" in e.value.message
