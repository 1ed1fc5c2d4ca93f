#!/usr/bin/env python3
"""`ankle calibrate` on a tree model through the command line: the knee under the Lachman
test (xml/knee_lachman.xml: a force sweep, its response the displacement in mm).

- A curve `ankle solve` made with known stiffnesses (ACLpl x 1.12, LCL x 0.9) is fitted back
  from the shipped ones, once as solve's response.csv as it is and once as a lab's file of
  force_N,displacement_mm at every second step: exit 0, the stiffnesses recovered to 1e-7
  (relative), calibration.json's keys in mm and N (no *_deg key), and `ankle solve
  calibrated.xml` gives back the calibration's response.csv byte for byte.
- A curve in the two-body model's columns (moment_Nm,dtheta_deg) is refused at its header
  line, `FILE:1: missing column 'force_N' ...`, exit 2, nothing written; a displacement
  other than 0 at F = 0 is refused at its line.

usage: cli_calibrate_tree.py --ankle PATH/TO/ankle --model xml/knee_lachman.xml
"""
import argparse
import csv
import json
import os
import re
import shutil
import sys
import tempfile

from command_checks import check, finish, run

KNOWN = {"ACLpl": 1.12, "LCL": 0.9}

def stiffness(text, name):
    return float(re.search(r'<ligament name="%s"[^>]*stiffness="([^"]+)"' % name, text).group(1))


def with_stiffness(text, name, value):
    text, n = re.subn(r'(<ligament name="%s"[^>]*stiffness=")[^"]+(")' % name, r"\g<1>%r\2" % value, text)
    assert n == 1, name
    return text


def keys(value):
    """Every key of a JSON value, at any depth."""
    if isinstance(value, dict):
        return set(value) | set().union(*(keys(v) for v in value.values()))
    if isinstance(value, list):
        return set().union(*(keys(v) for v in value)) if value else set()
    return set()


def fitted_case(ankle, model, text, curve, tmp, name):
    out = os.path.join(tmp, name)
    r = run(ankle, ["calibrate", model, "--curve", curve, "--fit", "ACLpl.stiffness,LCL.stiffness", "--out", out])
    check(r.returncode == 0, f"{name}: calibrate: exit {r.returncode}, expected 0: {r.stderr}")
    if r.returncode != 0:
        return
    check(" mm over " in r.stdout, f"{name}: the RMS is not reported in mm: {r.stdout!r}")
    with open(os.path.join(out, "calibration.json"), encoding="utf-8") as f:
        cal = json.load(f)
    check(cal["converged"] is True, f"{name}: the fit did not converge")
    check(cal["rms_mm"] < 1e-8, f"{name}: rms {cal['rms_mm']} mm")
    check(cal["curves"][0]["columns"] == ["displacement_mm"], f"{name}: columns {cal['curves'][0]['columns']}")
    check(not any(k.endswith("_deg") or "_deg_" in k for k in keys(cal)),
          f"{name}: a key in deg: {sorted(k for k in keys(cal) if 'deg' in k)}")
    for key in ("force_N", "target_mm", "fitted_mm", "residual_mm"):
        check(key in cal["steps"][0] and key in cal["points"][0], f"{name}: no '{key}' in a step or a point")
    for p in cal["parameters"]:
        want = stiffness(text, p["ligament"]) * KNOWN[p["ligament"]]
        check(abs(p["value"] - want) <= 1e-7 * want, f"{name}: {p['ligament']} stiffness {p['value']}, known {want}")
        check("standard_error_per_mm" in p, f"{name}: no standard_error_per_mm")
    again = os.path.join(tmp, name + "_again")
    r = run(ankle, ["solve", os.path.join(out, "calibrated.xml"), "--out", again])
    check(r.returncode == 0, f"{name}: solving calibrated.xml: exit {r.returncode}")
    with open(os.path.join(out, "response.csv"), "rb") as f1, open(os.path.join(again, "response.csv"), "rb") as f2:
        check(f1.read() == f2.read(), f"{name}: ankle solve calibrated.xml does not give back response.csv")


def refused_case(ankle, model, tmp, name, body, line, message):
    curve = os.path.join(tmp, name + ".csv")
    with open(curve, "w", encoding="utf-8") as f:
        f.write(body)
    out = os.path.join(tmp, name)
    r = run(ankle, ["calibrate", model, "--curve", curve, "--out", out])
    check(r.returncode == 2, f"{name}: exit {r.returncode}, expected 2")
    lines = r.stderr.strip().splitlines()
    check(len(lines) == 1 and lines[0].startswith(f"{curve}:{line}: ") and message in lines[0],
          f"{name}: stderr is not one message '{curve}:{line}: ...{message}...': {r.stderr!r}")
    check(not os.path.exists(out), f"{name}: the output directory was made")


def main():
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--ankle", required=True)
    p.add_argument("--model", required=True)
    a = p.parse_args()
    ankle, model = os.path.abspath(a.ankle), os.path.abspath(a.model)
    tmp = tempfile.mkdtemp(prefix="ankle_cli_calibrate_tree_")
    try:
        with open(model, encoding="utf-8") as f:
            text = f.read()
        known_text = text
        for name, factor in KNOWN.items():
            known_text = with_stiffness(known_text, name, stiffness(text, name) * factor)
        known = os.path.join(tmp, "known.xml")
        with open(known, "w", encoding="utf-8") as f:
            f.write(known_text)
        r = run(ankle, ["solve", known, "--out", os.path.join(tmp, "known")])
        check(r.returncode == 0, f"solving known.xml: exit {r.returncode}: {r.stderr}")
        curve = os.path.join(tmp, "known", "response.csv")
        fitted_case(ankle, model, text, curve, tmp, "whole")

        with open(curve, encoding="utf-8") as f:
            rows = list(csv.DictReader(f))
        lab = os.path.join(tmp, "lab.csv")
        with open(lab, "w", encoding="utf-8") as f:
            f.write("force_N,displacement_mm\n")
            for row in rows[::2]:
                f.write(f"{row['force_N']},{row['displacement_mm']}\n")
        fitted_case(ankle, model, text, lab, tmp, "lab")

        refused_case(ankle, model, tmp, "two_body_columns", "moment_Nm,dtheta_deg\n1,0.5\n", 1,
                     "missing column 'force_N'")
        refused_case(ankle, model, tmp, "no_response", "force_N,dtheta_deg\n10,0.5\n", 1,
                     "missing column 'displacement_mm'")
        refused_case(ankle, model, tmp, "zero_moved", "force_N,displacement_mm\n50,3\n0,0.2\n", 3,
                     "displacement_mm is 0.2 at F = 0")
        refused_case(ankle, model, tmp, "out_of_range", "force_N,displacement_mm\n50,3\n150,9\n", 3,
                     "force 150 N is outside the model's range [-100, 100] N")
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    return finish()


if __name__ == "__main__":
    sys.exit(main())
