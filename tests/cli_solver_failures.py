#!/usr/bin/env python3
"""A model that cannot be solved, through `ankle solve`: every failed point says why, and
no NaN or infinity reaches response.csv or response.json as a number.

The model has no ligaments and a single convex-convex contact: the contact force passes
through both centres, so nothing resists a flexion moment and only M = 0 has an
equilibrium. The reference model is run too, as the control: its files must pass the
same checks with every point solved.

usage: cli_solver_failures.py --ankle PATH/TO/ankle --model xml/planar_ankle.xml
"""
import argparse
import csv
import json
import math
import os
import shutil
import sys
import tempfile

from command_checks import check, failures, finish, run

REASONS = {"no_convergence", "dislocation", "unstable", "neutral", "non_finite"}
PATHS = {"newton", "assembler", "ipopt"}
TEXT_COLUMNS = {"solver", "reason", "last_path"}
# Numbers that describe the pose and the elements, meaningless where the point failed.
POSE_COLUMNS = ("theta_deg", "x_mm", "y_mm", "dtheta_deg")

# Few subdivisions and iterations: each failure is then quick (the defaults spend seconds
# on a point that has no equilibrium).
UNSOLVABLE = """<?xml version="1.0"?>
<ankle_model name="unsolvable: one convex-convex contact, no ligaments" version="1">
  <units length="mm" force="N" moment="N*m" modulus="MPa"/>
  <bodies>
    <body name="tibia_fibula" fixed="true"/>
    <body name="talus_calcaneus"/>
  </bodies>
  <joint type="planar" parent="tibia_fibula" child="talus_calcaneus"/>
  <ligaments/>
  <contacts>
    <contact name="only">
      <convex body="tibia_fibula" x="0" y="10" radius="10" E="30" nu="0.4"/>
      <convex body="talus_calcaneus" x="0" y="-10" radius="10" E="30" nu="0.4"/>
    </contact>
  </contacts>
  <load moment_min="-2" moment_max="2" steps="9"/>
  <solver subdivisions="1" assembler_iterations="200" ipopt_iterations="50"/>
</ankle_model>
"""

def reject_constant(name):
    raise ValueError(f"non-finite number {name} in JSON")


def check_csv(path, case, expect_all_solved):
    with open(path, newline="", encoding="utf-8") as f:
        text = f.read()
    lowered = text.lower()
    check("nan" not in lowered and "inf" not in lowered, f"{case}: response.csv contains nan or inf")
    rows = list(csv.DictReader(text.splitlines()))
    check(len(rows) > 0, f"{case}: response.csv has no rows")
    failed = 0
    for r in rows:
        where = f"{case}: response.csv row M = {r['moment_Nm']}"
        for column, cell in r.items():
            if column in TEXT_COLUMNS or cell == "":
                continue
            try:
                check(math.isfinite(float(cell)), f"{where}: {column} = {cell!r} is not finite")
            except ValueError:
                check(False, f"{where}: {column} = {cell!r} is not a number")
        if r["solver"] == "failed":
            failed += 1
            check(r["reason"] in REASONS, f"{where}: failed with reason {r['reason']!r}, not one of {sorted(REASONS)}")
            check(r["last_path"] in PATHS, f"{where}: failed, last path tried {r['last_path']!r}")
            for column in POSE_COLUMNS:
                check(r[column] == "", f"{where}: failed, yet {column} = {r[column]!r} (must be empty)")
        else:
            check(r["solver"] in PATHS, f"{where}: solver {r['solver']!r}")
            check(r["reason"] == "", f"{where}: solved, yet reason {r['reason']!r}")
            check(r["last_path"] == "", f"{where}: solved, yet last_path {r['last_path']!r}")
            for column in POSE_COLUMNS:
                check(r[column] != "", f"{where}: solved, yet {column} is empty")
    if expect_all_solved:
        check(failed == 0, f"{case}: {failed} points failed")
    return rows, failed


def check_json(path, case, csv_rows):
    with open(path, encoding="utf-8") as f:
        try:
            doc = json.load(f, parse_constant=reject_constant)
        except ValueError as e:
            check(False, f"{case}: response.json: {e}")
            return

    def walk(v, where):
        if isinstance(v, float):
            check(math.isfinite(v), f"{case}: response.json {where} = {v}")
        elif isinstance(v, dict):
            for k, x in v.items():
                walk(x, f"{where}.{k}")
        elif isinstance(v, list):
            for i, x in enumerate(v):
                walk(x, f"{where}[{i}]")

    walk(doc, "")
    points = doc.get("points", [])
    check(len(points) == len(csv_rows), f"{case}: response.json has {len(points)} points, the CSV {len(csv_rows)}")
    for p in points:
        if p.get("solver") == "failed":
            check(p.get("reason") in REASONS, f"{case}: response.json point {p.get('moment_Nm')}: reason {p.get('reason')!r}")
            for column in POSE_COLUMNS:
                check(p.get(column) is None, f"{case}: response.json failed point has {column} = {p.get(column)!r}")


def solve(ankle, model, out):
    return run(ankle, ["solve", model, "--out", out], timeout=300)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--ankle", required=True)
    parser.add_argument("--model", required=True, help="a model that solves (xml/planar_ankle.xml)")
    a = parser.parse_args()
    ankle = os.path.abspath(a.ankle)
    tmp = tempfile.mkdtemp(prefix="ankle_cli_failures_")
    try:
        # The control: everything solves, and the files hold only finite numbers.
        out = os.path.join(tmp, "reference")
        r = solve(ankle, os.path.abspath(a.model), out)
        if check(r.returncode == 0, f"reference: exit {r.returncode}, stderr {r.stderr!r}"):
            rows, _ = check_csv(os.path.join(out, "response.csv"), "reference", True)
            check_json(os.path.join(out, "response.json"), "reference", rows)

        model = os.path.join(tmp, "unsolvable.xml")
        with open(model, "w", encoding="utf-8") as f:
            f.write(UNSOLVABLE)
        out = os.path.join(tmp, "unsolvable")
        r = solve(ankle, model, out)
        check(r.returncode == 3, f"unsolvable: exit {r.returncode}, expected 3 (some points did not solve); "
                                 f"stderr {r.stderr!r}")
        check(r.stderr.count("\n") == 1 and "did not solve" in r.stderr, f"unsolvable: stderr {r.stderr!r}")
        rows, failed = check_csv(os.path.join(out, "response.csv"), "unsolvable", False)
        check(failed == len(rows) - 1, f"unsolvable: {failed} of {len(rows)} points failed; all but M = 0 should")
        check_json(os.path.join(out, "response.json"), "unsolvable", rows)
        # stdout: the table marks each shown failed point with its reason, and the list
        # after it accounts for every failed point with reason and path.
        table_failures = [line for line in r.stdout.splitlines() if " failed (" in line]
        check(len(table_failures) > 0, f"unsolvable: no failed row in the table:\n{r.stdout}")
        for line in table_failures:
            check(line.rstrip().endswith(tuple(f"({x})" for x in REASONS)), f"unsolvable: table row {line!r}")
        check(f"{failed} of {len(rows)} load steps did not solve" in r.stdout,
              f"unsolvable: stdout does not count the failed steps:\n{r.stdout}")
        listed = 0
        for line in r.stdout.splitlines():
            if line.startswith("  M = "):
                check(any(x in line for x in REASONS) and "last path tried:" in line, f"unsolvable: {line!r}")
                listed += int(line.split("(")[1].split()[0]) if " steps): " in line else 1
        check(listed == failed, f"unsolvable: stdout lists {listed} failed steps, the CSV has {failed}")
        if failures:
            print(r.stdout)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    return finish()


if __name__ == "__main__":
    sys.exit(main())
