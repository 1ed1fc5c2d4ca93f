"""run_study(): a small study's summary and records, bad input, and Ctrl-C."""
import json
import os
import shutil
import signal
import subprocess
import sys
import textwrap
import time

import pytest

import ankle_prestrain as ap


@pytest.fixture(scope="module")
def small_study(tmp_path_factory):
    out = tmp_path_factory.mktemp("study")
    return ap.run_study(out=out, models=3, threads=2, progress=False)


def test_small_study(small_study, tmp_path_factory):
    s = small_study
    assert s.run["planned"] == 12 and s.run["computed"] == 12 and s.run["summarized"]
    summary = s.summary
    with open(os.path.join(s.directory, "summary.json")) as f:
        assert summary == json.load(f)
    assert [r["id"] for r in summary["runs"]] == ["1", "2", "3", "4"]
    assert summary["candidates"] == 12
    records = s.candidates()
    assert len(records) == 12 and all(isinstance(r, dict) for r in records)
    assert sum(r["accepted"] for r in records) == summary["accepted"] == s.run["accepted"]
    assert os.path.exists(s.report)
    frame = s.candidates(as_frame=True)
    assert len(frame) == 12 and "accepted" in frame.columns


def test_same_records_as_the_command(small_study, ankle_executable, tmp_path):
    run = subprocess.run([str(ankle_executable), "study", "--out", str(tmp_path), "--models", "3", "--threads", "1",
                          "--quiet"], capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    with open(tmp_path / "candidates.jsonl") as a, open(os.path.join(small_study.directory, "candidates.jsonl")) as b:
        assert a.read() == b.read()


def test_study_file_and_bad_input(source_dir, tmp_path):
    study = ap.run_study(source_dir / "xml" / "study_table1.xml", out=tmp_path / "s", models=1, threads=1,
                         progress=False)
    assert study.summary["candidates"] == 4
    bad = source_dir / "tests" / "invalid" / "study_m_negative.xml"
    with pytest.raises(ap.InputError, match=r"study_m_negative\.xml:\d+: "):
        ap.run_study(bad, out=tmp_path / "bad", progress=False)
    assert not (tmp_path / "bad").exists()


def test_default_output_directory():
    study = ap.run_study(models=1, threads=1, progress=False)
    try:
        assert os.path.basename(study.directory).startswith("ankle_study_")
        assert study.summary["candidates"] == 4
    finally:
        shutil.rmtree(study.directory)


def child_environment():
    # the child imports the package this test imported
    package_parent = os.path.dirname(os.path.dirname(ap.__file__))
    return dict(os.environ, PYTHONPATH=package_parent + os.pathsep + os.environ.get("PYTHONPATH", ""))


SCRIPT = textwrap.dedent("""
    import sys
    import ankle_prestrain as ap
    try:
        ap.run_study(out=sys.argv[1], models=int(sys.argv[2]), threads=2, progress=False, resume=sys.argv[3] == "1")
    except KeyboardInterrupt as e:
        print("KeyboardInterrupt:", e)
        sys.exit(130)
    print("finished")
""")


def test_ctrl_c_stops_cleanly_and_resumes(tmp_path):
    out = tmp_path / "study"
    records = out / "candidates.jsonl"
    models = 400
    proc = subprocess.Popen([sys.executable, "-c", SCRIPT, str(out), str(models), "0"], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, env=child_environment())
    deadline = time.monotonic() + 120
    while not (records.exists() and records.stat().st_size > 0):
        assert proc.poll() is None, proc.communicate()
        assert time.monotonic() < deadline
        time.sleep(0.01)
    proc.send_signal(signal.SIGINT)
    stdout, stderr = proc.communicate(timeout=120)
    assert proc.returncode == 130, (stdout, stderr)
    assert stdout.startswith("KeyboardInterrupt: study interrupted:"), stdout
    assert not (out / "summary.json").exists()
    lines = records.read_text().splitlines()
    assert 0 < len(lines) < 4 * models
    for line in lines:
        json.loads(line)  # every record complete
    resumed = subprocess.run([sys.executable, "-c", SCRIPT, str(out), str(models), "1"], capture_output=True,
                             text=True, timeout=600, env=child_environment())
    assert resumed.returncode == 0 and resumed.stdout.strip() == "finished", resumed.stderr
    assert json.loads((out / "summary.json").read_text())["candidates"] == 4 * models


def test_sensitivity_is_the_commands(source_dir, ankle_executable, tmp_path):
    study = source_dir / "xml" / "study_table1.xml"
    run = subprocess.run([str(ankle_executable), "sensitivity", str(study), "--run", "1", "--samples", "4",
                          "--threads", "2", "--out", str(tmp_path), "--quiet"], capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    with open(tmp_path / "sensitivity.json") as f:
        expected = json.load(f)
    got = ap.sensitivity(study, run="1", samples=4, threads=1)
    assert got == expected  # the same numbers for any thread count
    assert got["samples"] == 4 and got["evaluations"] == 4 * (got["groups_count"] + 2)
    with pytest.raises(ValueError):
        ap.sensitivity(study, run="1", samples=3)
    with pytest.raises(ValueError):
        ap.sensitivity(study, run="no such run", samples=4)


def test_run_study_to_precision(source_dir, tmp_path):
    study = tmp_path / "one_run.xml"
    study.write_text(f"""<?xml version="1.0"?>
<ankle_study name="one run" version="1">
  <base_model file="{source_dir / 'xml' / 'planar_ankle.xml'}"/>
  <runs><run id="a" geo_mod="0.5" mat_mod="0.5" m="5" candidates="7" seed="3"/></runs>
</ankle_study>
""")
    s = ap.run_study(study, out=tmp_path / "out", precision=100.0, max_models=100, threads=2, progress=False)
    (run,) = s.run["precision"]
    assert run["candidates"] == 100  # one batch, whatever the description's count
    assert len(s.candidates()) == 100
    assert s.summary["runs"][0]["candidates"] == 100
    with pytest.raises(ValueError):
        ap.run_study(study, out=tmp_path / "bad", precision=0)
    with pytest.raises(ValueError):
        ap.run_study(study, out=tmp_path / "bad", precision=0.05, max_models=50)
