#!/usr/bin/env python3
"""The statistical answer through the command line:

  summary    `ankle study --models 30` writes runs[].comparisons with exactly its documented keys,
             runs[].error_deg[name].ci95 and best_share beside the old avg and max, and the
             same summary.json bytes with 1 and 2 threads;
  report     report.md has the comparison table, the generated findings and the paper's claim;
  precision  `--precision 5 --max-models 100` stops after one batch and writes precision.json,
             whose half-widths are in the response's unit (mm on the knee's force sweep);
             a precision study whose records were cut short resumes (`--resume`) to the bytes
             of one never stopped, and refuses another target;
  sensitivity `ankle sensitivity --samples 4` unsharded, and as shards 0/2 and 1/2 merged,
             give the same sensitivity.json; moved into the study's directory, it becomes a
             section of report.md with its bar chart;
  bad input  --precision 0, --max-models below a batch, --samples not a power of two, an
             unknown run id: exit 2, one line on stderr, nothing written;
  one approach  a study with a single approach (nothing to compare): exit 2 and one line on
             stderr, STUDY:LINE of its approach, after writing the rest complete (summary.json
             with empty comparisons, report.md saying so); the same through shards and merge.

usage: cli_statistics.py --ankle PATH/TO/ankle
"""
import argparse
import json
import os
import sys
import tempfile

from command_checks import check, finish, run


def fail(case, why):
    check(False, f"{case}: {why}")


def one_approach(ankle, tmp):
    study = os.path.join(os.path.dirname(os.path.abspath(__file__)), "data", "study_one_approach.xml")
    whole, s0, s1, merged = (os.path.join(tmp, n) for n in ("one", "one_s0", "one_s1", "one_merged"))
    steps = [(["study", study, "--quiet", "--out", whole], whole, True),
             (["study", study, "--quiet", "--shard", "0/2", "--out", s0], s0, False),
             (["study", study, "--quiet", "--shard", "1/2", "--out", s1], s1, False),
             (["merge", s0, s1, "--out", merged], merged, True)]
    for args, out, complete in steps:
        case = "one approach: " + " ".join(args[:1] + args[2:3] + args[4:5])
        r = run(ankle, args)
        lines = [l for l in r.stderr.splitlines() if l.strip()]
        if r.returncode != 2 or len(lines) != 1:
            fail(case, f"exit {r.returncode}, stderr {r.stderr!r}")
            continue
        if not lines[0].startswith(f"{study}:5: the study has a single approach ('strain-free'): nothing to compare"):
            fail(case, f"message {lines[0]!r}")
        if not complete:
            continue
        try:
            summary = json.load(open(os.path.join(out, "summary.json")))
            report = open(os.path.join(out, "report.md"), encoding="utf-8").read()
        except OSError as e:
            fail(case, f"outputs not written: {e}")
            continue
        if summary["candidates"] != 12 or any(run_["comparisons"] != [] for run_ in summary["runs"]):
            fail(case, "summary.json is not the complete summary without comparisons")
        if "Nothing to compare: the study has a single approach" not in report:
            fail(case, "report.md does not say there is nothing to compare")


def precision_resume(ankle, tmp):
    """A precision study cut short (its records truncated mid-line, as a crash leaves them) and
    resumed gives the bytes of one never stopped; so does resuming the complete study."""
    full, cut = os.path.join(tmp, "prec_full"), os.path.join(tmp, "prec_cut")
    args = ["study", "--precision", "0.3", "--max-models", "300", "--threads", "2", "--quiet"]
    r = run(ankle, args + ["--out", full])
    if r.returncode != 0:
        fail("precision resume", f"exit {r.returncode}: {r.stderr}")
        return
    manifest = json.load(open(os.path.join(full, "study.json")))
    if manifest.get("precision_deg") != 0.3 or manifest.get("max_models") != 300 or not manifest["finished"]:
        fail("precision resume", f"study.json does not hold the target: {manifest}")
    counts = [x["candidates"] for x in json.load(open(os.path.join(full, "precision.json")))["runs"]]
    if max(counts) <= 100:
        fail("precision resume", f"the test needs a run of several batches, got {counts}")
    os.makedirs(cut)
    lines = open(os.path.join(full, "candidates.jsonl"), "rb").read().split(b"\n")
    # Run 1 complete or nearly, run 2 inside a batch, the rest not started, a line cut short.
    keep = counts[0] + 50
    with open(os.path.join(cut, "candidates.jsonl"), "wb") as f:
        f.write(b"\n".join(lines[:keep]) + b"\n" + lines[keep][:40])
    with open(os.path.join(cut, "study.json"), "w") as f:
        json.dump(dict(manifest, finished=False), f)
    for attempt in ("after a crash", "when complete"):
        r = run(ankle, ["study", "--resume", "--quiet", "--threads", "1", "--out", cut])
        if r.returncode != 0:
            fail("precision resume", f"{attempt}: exit {r.returncode}: {r.stderr}")
            return
        for name in ("candidates.jsonl", "summary.json", "precision.json", "report.md"):
            if open(os.path.join(full, name), "rb").read() != open(os.path.join(cut, name), "rb").read():
                fail("precision resume", f"{attempt}: {name} differs from the study never stopped")
    r = run(ankle, ["study", "--resume", "--quiet", "--precision", "0.2", "--out", cut])
    if r.returncode == 0 or "another study or precision target" not in r.stderr:
        fail("precision resume", f"resumed to another target: exit {r.returncode}, {r.stderr!r}")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--ankle", required=True)
    ankle = ap.parse_args().ankle
    with tempfile.TemporaryDirectory() as tmp:
        one, two = os.path.join(tmp, "one"), os.path.join(tmp, "two")
        for d, t in ((one, "1"), (two, "2")):
            r = run(ankle, ["study", "--models", "30", "--threads", t, "--quiet", "--out", d])
            if r.returncode != 0:
                fail("summary", f"study exited {r.returncode}: {r.stderr}")
                return finish()
        s1 = open(os.path.join(one, "summary.json"), "rb").read()
        if s1 != open(os.path.join(two, "summary.json"), "rb").read():
            fail("summary", "summary.json differs between 1 and 2 threads")
        summary = json.loads(s1)
        keys = {"a", "b", "n", "mean_diff_deg", "ci95_deg", "wilcoxon_p", "holm_p", "a_better_share"}
        for run_ in summary["runs"]:
            names = list(run_["error_deg"])
            k = len(names)
            if len(run_["comparisons"]) != k * (k - 1) // 2:
                fail("summary", f"run {run_['id']}: {len(run_['comparisons'])} comparisons for {k} approaches")
            for c in run_["comparisons"]:
                if set(c) != keys:
                    fail("summary", f"comparison keys {sorted(c)}")
                if c["a"] not in names or c["b"] not in names or len(c["ci95_deg"]) != 2:
                    fail("summary", f"comparison {c}")
                if not (c["holm_p"] >= c["wilcoxon_p"]):
                    fail("summary", f"holm_p below wilcoxon_p in {c}")
            for name, e in run_["error_deg"].items():
                if not {"avg", "max", "ci95", "best_share"} <= set(e):
                    fail("summary", f"error_deg[{name}] keys {sorted(e)}")
                elif not (e["ci95"][0] <= e["avg"] <= e["ci95"][1]):
                    fail("summary", f"error_deg[{name}]: avg outside its interval")
        report = open(os.path.join(one, "report.md"), encoding="utf-8").read()
        for heading in ("## Pairwise comparisons", "## Findings from the statistics", "## The paper's claim on our data"):
            if heading not in report:
                fail("report", f"no '{heading}'")

        prec = os.path.join(tmp, "prec")
        r = run(ankle, ["study", "--precision", "5", "--max-models", "100", "--threads", "2", "--quiet", "--out", prec])
        if r.returncode != 0:
            fail("precision", f"exit {r.returncode}: {r.stderr}")
        else:
            p = json.load(open(os.path.join(prec, "precision.json")))
            if [x["candidates"] for x in p["runs"]] != [100] * len(p["runs"]):
                fail("precision", f"counts {[x['candidates'] for x in p['runs']]}")
            if json.load(open(os.path.join(prec, "summary.json")))["candidates"] != 100 * len(p["runs"]):
                fail("precision", "summary.json does not hold the batches")
            if "precision_deg" not in p or any("widest_half_width_deg" not in x for x in p["runs"]):
                fail("precision", f"the ankle's precision.json is not in degrees: {sorted(p)}")
        knee = os.path.join(os.path.dirname(os.path.abspath(__file__)), "data", "study_knee_precision_small.xml")
        prec_mm = os.path.join(tmp, "prec_mm")
        r = run(ankle, ["study", knee, "--precision", "50", "--max-models", "100", "--threads", "2", "--quiet",
                        "--out", prec_mm])
        if r.returncode != 0:
            fail("precision (mm)", f"exit {r.returncode}: {r.stderr}")
        else:
            p = json.load(open(os.path.join(prec_mm, "precision.json")))
            if p.get("precision_mm") != 50 or "precision_deg" in p:
                fail("precision (mm)", f"the knee's target is not in mm: {sorted(p)}")
            if any("widest_half_width_mm" not in x or "widest_half_width_deg" in x for x in p["runs"]):
                fail("precision (mm)", f"the knee's half-widths are not in mm: {p['runs']}")

        precision_resume(ankle, tmp)

        whole, s0, s1_, merged = (os.path.join(tmp, n) for n in ("whole", "s0", "s1", "merged"))
        common = ["sensitivity", "--run", "1", "--samples", "4", "--threads", "2", "--quiet"]
        steps = [common + ["--out", whole], common + ["--shard", "0/2", "--out", s0],
                 common + ["--shard", "1/2", "--out", s1_], ["sensitivity-merge", s0, s1_, "--out", merged]]
        for args in steps:
            r = run(ankle, args)
            if r.returncode != 0:
                fail("sensitivity", f"{' '.join(args)} exited {r.returncode}: {r.stderr}")
                break
        else:
            a = open(os.path.join(whole, "sensitivity.json"), "rb").read()
            if a != open(os.path.join(merged, "sensitivity.json"), "rb").read():
                fail("sensitivity", "merged shards differ from the unsharded analysis")
            if len(json.loads(a)["outputs"]) < 3:
                fail("sensitivity", "too few outputs")
            # The report picks up an analysis in a folder of the study's directory.
            os.rename(whole, os.path.join(one, "sensitivity_run1"))
            r = run(ankle, ["study", "--resume", "--quiet", "--out", one])
            report = open(os.path.join(one, "report.md"), encoding="utf-8").read()
            if r.returncode != 0 or "## Global sensitivity" not in report or \
                    "### Run 1 (`sensitivity_run1/sensitivity.json`, N = 4 base samples" not in report:
                fail("sensitivity in the report", f"exit {r.returncode}, no section in report.md: {r.stderr}")
            figure = [l for l in report.splitlines() if l.startswith("![Sobol indices of run 1")]
            if len(figure) != 1 or not os.path.exists(os.path.join(one, figure[0].split("](")[1].rstrip(")"))):
                fail("sensitivity in the report", f"no bar chart linked and drawn: {figure}")

        bad = os.path.join(tmp, "bad")
        for args in (["study", "--precision", "0"], ["study", "--precision", "0.05", "--max-models", "50"],
                     ["sensitivity", "--run", "1", "--samples", "100"], ["sensitivity", "--run", "nope"]):
            r = run(ankle, args + ["--out", bad])
            lines = [l for l in r.stderr.splitlines() if l.strip()]
            if r.returncode != 2 or len(lines) != 1:
                fail("bad input", f"{' '.join(args)}: exit {r.returncode}, stderr {r.stderr!r}")
            if os.path.exists(bad):
                fail("bad input", f"{' '.join(args)} wrote {bad}")
        one_approach(ankle, tmp)
    return finish()


if __name__ == "__main__":
    sys.exit(main())
