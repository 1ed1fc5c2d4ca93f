#!/usr/bin/env python3
"""`ankle calibrate` through the command line: its outputs, exit codes and the round trip.

- A curve made by `ankle solve` from known slack lengths (the reference ankle's
  0.97-1.02 x, written as slack factors) is fed back as it is (response.csv): exit 0,
  calibrated.xml, response.csv and calibration.json written, every step fitted to 1e-4 deg,
  and `ankle solve calibrated.xml` gives back the calibration's response.csv byte for byte.
- A subset of the steps, with only moment_Nm,dtheta_deg, fits too.
- An iteration limit of 1 does not converge: exit 3, a message in words on stderr, and the
  best point written with "converged": false.
- A lab's curves: `ankle solve`'s curve at moments between the model's load steps, its zero
  moved, fitted with --free-offset; two curves at once; a spreadsheet's export (a UTF-8
  byte-order mark, quoted header fields, CRLF) and a denormal read as they are.
- The free joint (xml/ankle_3d.xml) fitted to its flexion and inversion curves, exact and
  with noise of a known SD: the slack lengths called identifiable are recovered within 3
  standard errors.

usage: cli_calibrate.py --ankle PATH/TO/ankle --model xml/planar_ankle.xml
"""
import argparse
import csv
import json
import os
import random
import re
import shutil
import sys
import tempfile

from command_checks import check, finish, run

# The known slack factors (a fixed draw in [0.97, 1.02]).
FACTORS = {"ATT": 0.985, "TC": 1.012, "PTT": 0.974, "ATF": 1.004, "CF": 0.993, "PTF": 1.017}

# The free joint's: FACTORS but TC's, which at 1.012 leaves TC slack over the whole sweep
# but at its end, where the fit then sits on the kink of the law (see the report).
FREE_FACTORS = {**FACTORS, "TC": 0.992}

def read_csv(path):
    with open(path, encoding="utf-8") as f:
        return list(csv.DictReader(f))


def with_factors(text, factors):
    """A model's text with each named ligament's slack_factor="1" replaced by its factor."""
    for name, factor in factors.items():
        text, n = re.subn(r'(<ligament name="%s"[^>]*slack_factor=")1(")' % name, r"\g<1>%r\2" % factor, text)
        assert n == 1, name
    return text


def solve_known(ankle, model, factors, tmp, name):
    """`model` with the known slack factors written to TMP/NAME.xml and solved into TMP/NAME:
    its text, its path and its response.csv."""
    with open(model, encoding="utf-8") as f:
        text = with_factors(f.read(), factors)
    known = os.path.join(tmp, name + ".xml")
    with open(known, "w", encoding="utf-8") as f:
        f.write(text)
    r = run(ankle, ["solve", known, "--out", os.path.join(tmp, name)])
    check(r.returncode == 0, f"solving {name}.xml: exit {r.returncode}: {r.stderr}")
    return text, known, os.path.join(tmp, name, "response.csv")


def free_joint_case(ankle, model, tmp):
    """The free joint end to end: xml/ankle_3d.xml calibrated to the flexion and inversion
    curves `ankle solve` gives for the known slack factors, as they are (fitted to 1e-6 deg)
    and with noise of a known SD (0.05 deg, sd_deg given, three seeds; a fit at the iteration
    limit included): every slack length
    calibration.json calls identifiable lies within 3 reported standard errors of the truth."""
    free_model = os.path.join(os.path.dirname(model), "ankle_3d.xml")
    rows = read_csv(solve_known(ankle, free_model, FREE_FACTORS, tmp, "free_known")[2])
    for seed in (None, 1, 2, 3):
        noise = random.Random(seed)
        sd = "" if seed is None else ",0.05"
        curve = os.path.join(tmp, f"free_{seed}.csv")
        with open(curve, "w", encoding="utf-8") as f:
            f.write("moment_Nm,dtheta_deg,inversion_deg" + (",sd_deg" if sd else "") + "\n")
            for row in rows:
                m, dtheta, inversion = float(row["moment_Nm"]), float(row["dtheta_deg"]), float(row["inversion_deg"])
                if sd:
                    dtheta += noise.gauss(0, 0.05) if m != 0 else 0  # Δθ is 0 at M = 0 by definition
                    inversion += noise.gauss(0, 0.05)
                f.write(f"{row['moment_Nm']},{dtheta!r},{inversion!r}{sd}\n")
        out = os.path.join(tmp, f"free_{seed}")
        r = run(ankle, ["calibrate", free_model, "--curve", curve, "--out", out])
        # A noisy curve's fit may end at the iteration limit (exit 3, its best point written)
        # on a kink of the response: what it calls identifiable must still hold.
        check(r.returncode == 0 or (sd and r.returncode == 3),
              f"calibrating the free joint (seed {seed}): exit {r.returncode}: {r.stderr}")
        if r.returncode not in (0, 3):
            continue
        with open(os.path.join(out, "calibration.json"), encoding="utf-8") as f:
            cal = json.load(f)
        check(cal["curves"][0]["columns"] == ["dtheta_deg", "inversion_deg"],
              f"free joint: the columns fitted are {cal['curves'][0]['columns']}")
        if seed is None:
            check(cal["rms_deg"] <= 1e-6, f"free joint: the exact curves fitted to {cal['rms_deg']} deg RMS")
            continue
        identified = [q for q in cal["parameters"] if q["identifiable"]]
        check(len(identified) >= 4, f"free joint (seed {seed}): only {len(identified)} slack lengths identifiable")
        for q in identified:
            truth = q["start"] * FREE_FACTORS[q["ligament"]]
            error = abs(q["value"] - truth)
            check(error <= 3 * q["standard_error"],
                  f"free joint (seed {seed}): {q['ligament']} slack {q['value']} mm, the truth {truth} mm: "
                  f"{error:.3g} mm off, more than 3 standard errors ({q['standard_error']:.3g} mm)")


def lab_cases(ankle, model, text, tmp):
    """Curves as a lab has them, from the known model solved at moments off the load steps."""
    known_text = text  # the known model's
    lab_xml = re.sub(r'<load [^>]*/>', '<load moment_min="-4.9" moment_max="4.7" steps="25"/>', known_text)
    assert lab_xml != known_text
    lab_model = os.path.join(tmp, "lab.xml")
    with open(lab_model, "w", encoding="utf-8") as f:
        f.write(lab_xml)
    r = run(ankle, ["solve", lab_model, "--out", os.path.join(tmp, "lab")])
    check(r.returncode == 0, f"solving the lab's model: exit {r.returncode}: {r.stderr}")
    rows = read_csv(os.path.join(tmp, "lab", "response.csv"))
    check(len(rows) == 25, "the lab's curve has not 25 points")

    # Off the steps, the zero 0.6 deg away, a standard deviation per point, CRLF, a BOM,
    # quoted header fields and an extra column with a comma in it.
    shifted = os.path.join(tmp, "shifted.csv")
    with open(shifted, "w", encoding="utf-8", newline="") as f:
        f.write("\ufeff\"moment_Nm\",\"dtheta_deg\",sd_deg,\"note, free text\"\r\n")
        for row in rows:
            f.write(f"{row['moment_Nm']},{float(row['dtheta_deg']) + 0.6!r},0.05,\"a, b\"\r\n")
    out = os.path.join(tmp, "shifted")
    r = run(ankle, ["calibrate", model, "--curve", shifted, "--free-offset", "--out", out])
    check(r.returncode == 0, f"calibrate a shifted curve off the steps: exit {r.returncode}: {r.stderr}")
    if r.returncode == 0:
        with open(os.path.join(out, "calibration.json"), encoding="utf-8") as f:
            cal = json.load(f)
        offset = cal["curves"][0]["offsets"][0]["value_deg"]
        # Within the curve's stated noise (the further starts are no global search: a fit may
        # end in a local minimum near the truth).
        check(abs(offset - 0.6) <= 0.1, f"the fitted offset is {offset}, not 0.6 within 0.1")
        worst = max(abs(q["residual_deg"]) for q in cal["points"])
        check(worst <= 3 * 0.05, f"the shifted curve is not fitted within 3 sd: {worst} deg")
        check(cal["curves"][0]["weights"] == "sd_deg", "the weights are not sd_deg")
        check("calibrated to" in cal["fitted_model"], "the fitted model's name does not say it was calibrated")
        for q in cal["parameters"]:
            check(not (q["identifiable"] and not (q["standard_error"] <= abs(q["value"]))),
                  f"{q['ligament']}: identifiable beside a standard error above its value")
            check(bool(q["identifiability"]), f"{q['ligament']}: no identifiability in words")

    # Two curves at once: the lab's off the steps and the model's own steps.
    own = os.path.join(tmp, "own.csv")
    with open(own, "w", encoding="utf-8") as f:
        f.write("moment_Nm,dtheta_deg\n")
        for row in rows[::3]:
            f.write(f"{row['moment_Nm']},{row['dtheta_deg']}\n")
    r = run(ankle, ["calibrate", model, "--curve", own, "--curve", shifted, "--free-offset",
                    "--out", os.path.join(tmp, "two")])
    check(r.returncode == 0, f"two curves: exit {r.returncode}: {r.stderr}")
    if r.returncode == 0:
        with open(os.path.join(tmp, "two", "calibration.json"), encoding="utf-8") as f:
            cal = json.load(f)
        check(len(cal["curves"]) == 2 and len(cal["points"]) == len(rows[::3]) + len(rows),
              "calibration.json does not list the two curves' points")


def denormal_case(ankle, known, curve, tmp):
    """A moment of 1e-310 (a denormal: a finite number, here the step M = 0) reads."""
    path = os.path.join(tmp, "denormal.csv")
    with open(path, "w", encoding="utf-8") as f:
        f.write("moment_Nm,dtheta_deg\n")
        for row in read_csv(curve)[::5]:
            f.write(f"{'1e-310' if float(row['moment_Nm']) == 0 else row['moment_Nm']},{row['dtheta_deg']}\n")
    r = run(ankle, ["calibrate", known, "--curve", path, "--fit", "ATF.slack", "--out", os.path.join(tmp, "denormal")])
    check(r.returncode == 0, f"a curve with a denormal moment: exit {r.returncode}: {r.stderr}")


def main():
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--ankle", required=True)
    p.add_argument("--model", required=True)
    a = p.parse_args()
    ankle, model = os.path.abspath(a.ankle), os.path.abspath(a.model)
    tmp = tempfile.mkdtemp(prefix="ankle_cli_calibrate_")
    try:
        text, known, curve = solve_known(ankle, model, FACTORS, tmp, "known")

        # The whole curve, as ankle solve wrote it.
        out = os.path.join(tmp, "fit")
        r = run(ankle, ["calibrate", model, "--curve", curve, "--out", out])
        check(r.returncode == 0, f"calibrate: exit {r.returncode}, expected 0: {r.stderr}")
        for name in ("calibrated.xml", "response.csv", "calibration.json"):
            check(os.path.isfile(os.path.join(out, name)), f"{name} was not written")
        with open(os.path.join(out, "calibration.json"), encoding="utf-8") as f:
            cal = json.load(f)
        for key in ("converged", "iterations", "steps", "rms_deg", "parameters", "fisher", "observations"):
            check(key in cal, f"calibration.json has no '{key}'")
        check(cal["converged"] is True, "the fit did not converge")
        check(len(cal["steps"]) == 51, f"{len(cal['steps'])} steps, expected 51")
        worst = max(abs(s["residual_deg"]) for s in cal["steps"])
        check(worst <= 1e-4, f"largest residual {worst} deg > 1e-4")
        check(len(cal["parameters"]) == 6, "not six parameters")
        for q in cal["parameters"]:
            for key in ("name", "ligament", "start", "value", "unit", "bounds", "standard_error", "identifiable"):
                check(key in q, f"parameter has no '{key}'")
            check(q["name"] == "slack" and q["unit"] == "mm", f"parameter {q['ligament']} is not a slack in mm")
        check(cal["fisher"]["condition_number"] is None or cal["fisher"]["condition_number"] >= 1,
              "condition number below 1")
        check(len(cal["fisher"]["eigenvalues"]) == 6, "not six eigenvalues")
        fitted = {row["moment_Nm"]: float(row["dtheta_deg"]) for row in read_csv(os.path.join(out, "response.csv"))}
        target = {row["moment_Nm"]: float(row["dtheta_deg"]) for row in read_csv(curve)}
        check(fitted.keys() == target.keys(), "response.csv has other moments than the curve")
        check(max(abs(fitted[m] - target[m]) for m in target) <= 1e-4, "response.csv differs from the curve")
        with open(os.path.join(out, "calibrated.xml"), encoding="utf-8") as f:
            cxml = f.read()
        check(cxml.count("slack_length=") == 6 and "slack_factor=" not in cxml,
              "calibrated.xml does not give every slack as slack_length")

        # Round trip: ankle solve on calibrated.xml gives back response.csv.
        again = os.path.join(tmp, "again")
        r = run(ankle, ["solve", os.path.join(out, "calibrated.xml"), "--out", again])
        check(r.returncode == 0, f"solving calibrated.xml: exit {r.returncode}")
        with open(os.path.join(out, "response.csv"), "rb") as f1, open(os.path.join(again, "response.csv"), "rb") as f2:
            check(f1.read() == f2.read(), "ankle solve calibrated.xml does not give back response.csv")

        # Every second step, with only the two columns.
        rows = read_csv(curve)
        subset = os.path.join(tmp, "subset.csv")
        with open(subset, "w", encoding="utf-8") as f:
            f.write("moment_Nm,dtheta_deg\n")
            for row in rows[::2]:
                f.write(f"{row['moment_Nm']},{row['dtheta_deg']}\n")
        r = run(ankle, ["calibrate", model, "--curve", subset, "--out", os.path.join(tmp, "subset")])
        check(r.returncode == 0, f"calibrate on a subset: exit {r.returncode}: {r.stderr}")
        with open(os.path.join(tmp, "subset", "calibration.json"), encoding="utf-8") as f:
            sub = json.load(f)
        check(len(sub["steps"]) == len(rows[::2]), "the subset's steps are not the curve's")
        check(max(abs(s["residual_deg"]) for s in sub["steps"]) <= 1e-4, "the subset is not fitted to 1e-4 deg")

        # One slack length only, by name.
        r = run(ankle, ["calibrate", known, "--curve", curve, "--fit", "ATF.slack", "--out", os.path.join(tmp, "one")])
        check(r.returncode == 0, f"calibrate --fit ATF.slack: exit {r.returncode}: {r.stderr}")

        lab_cases(ankle, model, text, tmp)
        free_joint_case(ankle, model, tmp)
        denormal_case(ankle, known, curve, tmp)

        # Not converged: exit 3, said on stderr, the best point written and marked.
        nc = os.path.join(tmp, "nc")
        r = run(ankle, ["calibrate", model, "--curve", curve, "--max-iterations", "1", "--out", nc])
        check(r.returncode == 3, f"--max-iterations 1: exit {r.returncode}, expected 3")
        check("did not converge" in r.stderr, f"stderr does not say it did not converge: {r.stderr!r}")
        check("iteration limit" in r.stderr and "Ipopt status" not in r.stderr,
              f"stderr does not say why in words: {r.stderr!r}")
        with open(os.path.join(nc, "calibration.json"), encoding="utf-8") as f:
            check(json.load(f)["converged"] is False, "a fit that did not converge is not marked so")
        for name in ("calibrated.xml", "response.csv"):
            check(os.path.isfile(os.path.join(nc, name)), f"not converged: {name} was not written")
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    return finish()


if __name__ == "__main__":
    sys.exit(main())
