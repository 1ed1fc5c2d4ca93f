#!/usr/bin/env python3
"""Prestrain set at the rest on a tree model, through the command line: `ankle solve` of the
subtalar ankle with every ligament at rest_strain solves (exit 0) and --write-model writes
the solved slack lengths; targets no rest holds fail as the two-body path fails (exit 3,
one line on stderr saying why, nothing written); and a study of that ankle with
<reference_prestrain> and rest_strain approaches records each reference prestrain equal to
its drawn rest_strain_target.

usage: cli_tree_rest_strain.py --ankle PATH/TO/ankle --model xml/ankle_subtalar.xml
"""
import argparse
import json
import os
import shutil
import sys
import tempfile

from command_checks import check, finish, run

def with_rest_strain(model_text, strain):
    # Every ligament of the shipped model is given by slack_factor="1".
    count = model_text.count('slack_factor="1"')
    return model_text.replace('slack_factor="1"', f'rest_strain="{strain}"'), count


STUDY = """<?xml version="1.0"?>
<ankle_study name="tree rest strain" version="1">
  <base_model file="{base}"/>
  <perturb geometry="true" materials="true" radii="false"/>
  <reference_prestrain rest_strain_min="0" rest_strain_max="0.04"/>
  <approaches>
    <approach name="2% at the rest" rest_strain="0.02">
      <strain ligament="CF" value="0.01"/>
    </approach>
    <approach name="1% at the rest" rest_strain="0.01"/>
  </approaches>
  <runs>
    <run id="1" geo_mod="0.5" mat_mod="0.5" m="5" candidates="500" seed="20240105"/>
  </runs>
</ankle_study>
"""


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--ankle", required=True)
    parser.add_argument("--model", required=True, help="a tree model whose ligaments say slack_factor=\"1\"")
    a = parser.parse_args()
    ankle = os.path.abspath(a.ankle)
    with open(a.model, encoding="utf-8") as f:
        shipped = f.read()
    tmp = tempfile.mkdtemp(prefix="ankle_cli_tree_rest_strain_")
    try:
        text, n_lig = with_rest_strain(shipped, 0.02)
        check(n_lig > 2, f"{a.model}: {n_lig} ligaments with slack_factor=\"1\"")
        model = os.path.join(tmp, "rest_strain.xml")
        with open(model, "w", encoding="utf-8") as f:
            f.write(text)
        written = os.path.join(tmp, "solved.xml")
        r = run(ankle, ["solve", model, "--out", os.path.join(tmp, "solved"), "--write-model", written])
        check(r.returncode == 0, f"solve: exit {r.returncode}, stderr {r.stderr!r}")
        check("rest strains held at the rest" in r.stdout, f"solve: stdout {r.stdout!r}")
        if check(os.path.exists(written), "solve: no --write-model file"):
            with open(written, encoding="utf-8") as f:
                solved = f.read()
            check(solved.count("slack_length=") == n_lig and "rest_strain=" not in solved,
                  "solve: the written model does not give every slack as a slack_length")

        bad, _ = with_rest_strain(shipped, 0.3)
        model = os.path.join(tmp, "impossible.xml")
        with open(model, "w", encoding="utf-8") as f:
            f.write(bad)
        out = os.path.join(tmp, "impossible")
        r = run(ankle, ["solve", model, "--out", out])
        check(r.returncode == 3, f"impossible: exit {r.returncode}, expected 3; stderr {r.stderr!r}")
        check(r.stderr.count("\n") == 1 and r.stderr.startswith(model + ": the ligaments cannot be balanced"),
              f"impossible: stderr {r.stderr!r}")
        check(not os.path.exists(out), "impossible: wrote its output directory")

        study = os.path.join(tmp, "study.xml")
        with open(study, "w", encoding="utf-8") as f:
            f.write(STUDY.format(base=os.path.abspath(a.model)))
        out = os.path.join(tmp, "study")
        r = run(ankle, ["study", study, "--models", "5", "--out", out, "--quiet"])
        check(r.returncode == 0, f"study: exit {r.returncode}, stderr {r.stderr!r}")
        accepted = 0
        records = os.path.join(out, "candidates.jsonl")
        with open(records if os.path.exists(records) else os.devnull, encoding="utf-8") as f:
            for line in f:
                rec = json.loads(line)
                if not rec["accepted"]:
                    continue
                accepted += 1
                for p, lig in zip(rec["prestrain"], rec["ligaments"]):
                    check(abs(p - lig["rest_strain_target"]) < 1e-9,
                          f"study: {lig['name']} prestrain {p} is not its target {lig['rest_strain_target']}")
                check([x["name"] for x in rec["approaches"]] == ["2% at the rest", "1% at the rest"],
                      f"study: approaches {rec['approaches']}")
        check(accepted == 5, f"study: {accepted} of 5 candidates accepted")
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    return finish()


if __name__ == "__main__":
    sys.exit(main())
