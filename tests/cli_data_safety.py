#!/usr/bin/env python3
"""Nothing lost, nothing misread: the faults an attack on the program found, through the
command line.

  refused resume   a resume with another --models, another study, another --records or
                   a garbage line in candidates.jsonl is refused and changes nothing: every
                   file of the finished study keeps its bytes, study.json stays finished
                   with summary.json and report.md beside it;
  own input        `calibrate --curve D/response.csv --out D` is refused at once (exit 2,
                   `D/response.csv: is the input curve; choose another --out`), D unchanged;
                   a calibrate --out that cannot be written is refused before the fit;
  full disk        a study into a small tmpfs (three sizes, so that the disk fills at
                   different outputs) exits non-zero with `FILE: cannot write: ...`; once
                   the tmpfs is grown, --resume completes it to the bytes of an undisturbed
                   run, figures included (root only: the test mounts and unmounts the tmpfs
                   itself, also on failure; exit 77, skipped, when it cannot mount);
  by content       a study resumed by another relative path, from another working
                   directory, or from a byte-identical copy is the same study; `ankle merge`
                   takes shards run from different working directories;
  CSV round trip   response.csv reads back as a curve (`calibrate --curve`).

usage: cli_data_safety.py --ankle PATH/TO/ankle --model xml/planar_ankle.xml
"""
import argparse
import os
import shutil
import subprocess
import sys
import tempfile

from command_checks import check, failures, finish, run

TIMEOUT_S = 600.0
QUICK_S = 10.0
SKIP = 77

def snapshot(directory):
    """Every file under `directory` (the lock aside) with its bytes."""
    files = {}
    for root, _, names in os.walk(directory):
        for name in names:
            path = os.path.join(root, name)
            rel = os.path.relpath(path, directory)
            if rel == ".lock":
                continue
            with open(path, "rb") as f:
                files[rel] = f.read()
    return files


def differences(a, b):
    """What differs between two snapshots, for a message."""
    out = [f"only in the first: {k}" for k in sorted(set(a) - set(b))]
    out += [f"only in the second: {k}" for k in sorted(set(b) - set(a))]
    out += [f"differs: {k}" for k in sorted(set(a) & set(b)) if a[k] != b[k]]
    return out


def same_file(a, b):
    if not (os.path.isfile(a) and os.path.isfile(b)):
        return False
    with open(a, "rb") as f1, open(b, "rb") as f2:
        return f1.read() == f2.read()


def finished(directory):
    with open(os.path.join(directory, "study.json"), encoding="utf-8") as f:
        return '"finished": true' in f.read()


def refused_resume(ankle, tmp, other_study):
    out = os.path.join(tmp, "r")
    first = run(ankle, ["study", "--models", "20", "--threads", "2", "--quiet", "--out", out])
    check(first.returncode == 0, "refused resume: the study to resume did not run", first)
    if first.returncode != 0:
        return
    pristine = os.path.join(tmp, "r_pristine")
    shutil.copytree(out, pristine)
    before = snapshot(out)
    check("summary.json" in before and "report.md" in before and finished(out),
          "refused resume: the finished study lacks summary.json, report.md or a finished study.json")
    cases = [
        ("another --models", ["study", "--models", "30", "--out", out, "--resume", "--quiet"]),
        ("another study file", ["study", other_study, "--out", out, "--resume", "--quiet"]),
        ("another --records", ["study", "--records", "full", "--out", out, "--resume", "--quiet"]),
    ]
    for what, args in cases:
        shutil.rmtree(out)
        shutil.copytree(pristine, out)
        r = run(ankle, args)
        check(r.returncode != 0 and r.stderr.count("\n") == 1, f"refused resume ({what}): not refused with one line", r)
        check(not differences(before, snapshot(out)),
              f"refused resume ({what}) changed the directory: {differences(before, snapshot(out))}")
        check(finished(out) and os.path.exists(os.path.join(out, "summary.json")),
              f"refused resume ({what}): study.json finished without summary.json")
    shutil.rmtree(out)
    shutil.copytree(pristine, out)
    with open(os.path.join(out, "candidates.jsonl"), "ab") as f:
        f.write(b"this is not a record\n")
    before = snapshot(out)
    r = run(ankle, ["study", "--models", "20", "--out", out, "--resume", "--quiet"])
    check(r.returncode != 0 and "not a record of this study" in r.stderr,
          "refused resume (garbage line): not refused", r)
    check(not differences(before, snapshot(out)),
          f"refused resume (garbage line) changed the directory: {differences(before, snapshot(out))}")


def own_input(ankle, model, tmp):
    d = os.path.join(tmp, "calib")
    r = run(ankle, ["solve", model, "--out", d])
    check(r.returncode == 0, "own input: ankle solve failed", r)
    before = snapshot(d)
    curve = os.path.join(d, "response.csv")
    r = run(ankle, ["calibrate", model, "--curve", curve, "--out", d])
    check(r.returncode == 2 and r.stderr == f"{curve}: is the input curve; choose another --out\n" and not r.stdout,
          "own input: calibrate over its own curve not refused with the one message", r)
    check(r.elapsed < QUICK_S, f"own input: the refusal took {r.elapsed:.1f} s (after the fit?)")
    check(not differences(before, snapshot(d)), f"own input: the directory changed: {differences(before, snapshot(d))}")
    # The CSV the program writes reads back as a curve: into another directory it calibrates.
    r = run(ankle, ["calibrate", model, "--curve", curve, "--out", os.path.join(tmp, "calib2")])
    check(r.returncode == 0, "CSV round trip: response.csv does not read back as a curve", r)
    # An --out that cannot be written is refused before the fit, and nothing is written.
    blocker = os.path.join(tmp, "a_file")
    with open(blocker, "w", encoding="utf-8") as f:
        f.write("x\n")
    r = run(ankle, ["calibrate", model, "--curve", curve, "--out", os.path.join(blocker, "out")])
    check(r.returncode == 2 and "--out" in r.stderr and "is not a directory" in r.stderr and not r.stdout,
          "unwritable --out: calibrate not refused before the fit", r)
    check(r.elapsed < QUICK_S, f"unwritable --out: the refusal took {r.elapsed:.1f} s (after the fit?)")
    # The solve's model as its own --write-model.
    copy = os.path.join(tmp, "model_copy.xml")
    shutil.copyfile(model, copy)
    r = run(ankle, ["solve", copy, "--out", os.path.join(tmp, "solve2"), "--write-model", copy])
    check(r.returncode == 2 and r.stderr.startswith(f"{copy}: is the input model; choose another --write-model"),
          "own input: solve --write-model over its model not refused", r)
    check(not os.path.exists(os.path.join(tmp, "solve2")), "own input: solve wrote before refusing")


def mount_tmpfs(where, size_kib):
    os.makedirs(where, exist_ok=True)
    r = subprocess.run(["mount", "-t", "tmpfs", "-o", f"size={size_kib}k", "tmpfs", where], capture_output=True,
                       text=True)
    return r.returncode == 0


def full_disk(ankle, tmp, sizes_kib):
    if os.geteuid() != 0:
        print("full disk: not root, cannot mount a tmpfs: skipped", flush=True)
        return False
    args = ["study", "--models", "40", "--threads", "2", "--quiet"]
    reference = os.path.join(tmp, "reference")
    r = run(ankle, args + ["--out", reference])
    check(r.returncode == 0, "full disk: the reference study failed", r)
    want = snapshot(reference)
    for size in sizes_kib:
        mnt = os.path.join(tmp, f"tmpfs_{size}")
        if not mount_tmpfs(mnt, size):
            print("full disk: cannot mount a tmpfs here: skipped", flush=True)
            return False
        try:
            out = os.path.join(mnt, "study")
            r = run(ankle, args + ["--out", out])
            check(r.returncode != 0 and ": cannot write: " in r.stderr and r.stderr.count("\n") == 1,
                  f"full disk ({size} KiB): not a failure with one 'cannot write' line", r)
            check(not r.stdout.count("wrote "), f"full disk ({size} KiB): says it wrote the outputs", r)
            if os.path.exists(os.path.join(out, "study.json")):
                finished_now = finished(out)
                present = all(os.path.exists(os.path.join(out, f)) for f in ("summary.json", "report.md"))
                check(not finished_now or present, f"full disk ({size} KiB): study.json finished without its outputs")
            subprocess.run(["mount", "-o", "remount,size=256m", mnt], check=True)
            r = run(ankle, args + ["--out", out, "--resume"])
            check(r.returncode == 0, f"full disk ({size} KiB): --resume with room did not complete", r)
            got = snapshot(out)
            got.pop("study.json", None)
            ref = dict(want)
            ref.pop("study.json", None)
            check(not differences(ref, got),
                  f"full disk ({size} KiB): resumed outputs differ from the reference: {differences(ref, got)}")
            check(finished(out), f"full disk ({size} KiB): study.json not finished after the resume")
        finally:
            subprocess.run(["umount", mnt])
    return True


def by_content(ankle, model, tmp):
    a = os.path.join(tmp, "content", "a")
    sub = os.path.join(a, "sub")
    os.makedirs(sub)
    shutil.copyfile(model, os.path.join(a, "base.xml"))
    study = """<?xml version="1.0"?>
<ankle_study name="by content" version="1">
  <base_model file="base.xml"/>
  <approaches>
    <approach name="strain-free" slack_factor="1"/>
    <approach name="2% shortening" slack_factor="0.98"/>
  </approaches>
  <runs>
    <run id="1" geo_mod="0.5" mat_mod="0.5" m="5" candidates="16" seed="7"/>
  </runs>
</ankle_study>
"""
    with open(os.path.join(a, "study.xml"), "w", encoding="utf-8") as f:
        f.write(study)
    b = os.path.join(tmp, "content", "b")
    shutil.copytree(a, b)
    common = ["--threads", "1", "--quiet"]
    ref = os.path.join(tmp, "content", "ref")
    r = run(ankle, ["study", "study.xml", "--out", ref] + common, cwd=a)
    check(r.returncode == 0, "by content: the reference study failed", r)
    # Interrupted (here: half the candidates, as a shard would leave them) and resumed by other paths.
    others = [("another relative path", sub, "../study.xml"),
              ("a byte-identical copy", tmp, os.path.join(b, "study.xml"))]
    for what, cwd, path in others:
        out = os.path.join(tmp, "content", "resumed_" + what.replace(" ", "_"))
        shutil.copytree(ref, out)
        os.remove(os.path.join(out, "summary.json"))
        with open(os.path.join(out, "candidates.jsonl"), "rb") as f:
            lines = f.readlines()
        with open(os.path.join(out, "candidates.jsonl"), "wb") as f:
            f.writelines(lines[: len(lines) // 2])
        r = run(ankle, ["study", path, "--out", out, "--resume"] + common, cwd=cwd)
        check(r.returncode == 0, f"by content: resumed from {what}: refused", r)
        for name in ("candidates.jsonl", "summary.json"):
            check(same_file(os.path.join(ref, name), os.path.join(out, name)),
                  f"by content: resumed from {what}: {name} differs or is missing")
    s0, s1, merged = (os.path.join(tmp, "content", n) for n in ("s0", "s1", "merged"))
    r0 = run(ankle, ["study", "study.xml", "--shard", "0/2", "--out", s0] + common, cwd=a)
    r1 = run(ankle, ["study", "../study.xml", "--shard", "1/2", "--out", s1] + common, cwd=sub)
    check(r0.returncode == 0 and r1.returncode == 0, "by content: a shard failed", r1 if r0.returncode == 0 else r0)
    r = run(ankle, ["merge", s0, s1, "--out", merged])
    check(r.returncode == 0, "by content: merge of shards run from different directories refused", r)
    check(same_file(os.path.join(ref, "candidates.jsonl"), os.path.join(merged, "candidates.jsonl")),
          "by content: merged candidates.jsonl differs from the unsharded run's or is missing")


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--ankle", required=True)
    p.add_argument("--model", required=True)
    p.add_argument("--other-study", required=True, help="a study file other than the default (tests/data/...)")
    p.add_argument("--tmpfs-kib", default="16,800,1500", help="the full-disk sizes, comma-separated")
    a = p.parse_args()
    ankle, model = os.path.abspath(a.ankle), os.path.abspath(a.model)
    tmp = tempfile.mkdtemp(prefix="ankle_cli_data_safety_")
    mounted = True
    try:
        refused_resume(ankle, tmp, os.path.abspath(a.other_study))
        own_input(ankle, model, tmp)
        by_content(ankle, model, tmp)
        mounted = full_disk(ankle, tmp, [int(s) for s in a.tmpfs_kib.split(",")])
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    if failures:
        return finish()
    if not mounted:
        return SKIP
    print("all data-safety checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
