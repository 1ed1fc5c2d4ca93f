#!/usr/bin/env python3
"""Bad input through the command line: every file of the invalid corpus, and files that
are not what they claim (a directory, a binary file, a 100 MB file, a FIFO, a device).

For each case the program must exit with the expected code, print exactly one line on
stderr, "FILE:LINE: message" naming the file as given, the expected line and what is
wrong, print nothing on stdout, and write no output: the output directory is not even
created. The corpus and its expectations are in tests/invalid/ (see expected.tsv).

usage: cli_invalid_inputs.py --ankle PATH/TO/ankle --corpus tests/invalid --model xml/planar_ankle.xml
"""
import argparse
import os
import shlex
import shutil
import subprocess
import sys
import tempfile
import time

# A refusal must not take long, even under the sanitizers: nothing is solved.
QUICK_S = 10.0
# A case that runs longer than this hangs.
TIMEOUT_S = 60.0
DEFAULT_COMMAND = "solve {file} --out {out}"
NOT_CORPUS = {"expected.tsv", "README.md"}

failures = []


def fail(case, why, result=None):
    text = f"FAIL {case}: {why}"
    if result is not None:
        text += f"\n    exit {result.returncode}\n    stdout: {result.stdout!r}\n    stderr: {result.stderr!r}"
    failures.append(text)
    print(text, flush=True)


def run(ankle, args, cwd):
    start = time.monotonic()
    try:
        result = subprocess.run([ankle] + args, cwd=cwd, capture_output=True, text=True, errors="replace",
                                timeout=TIMEOUT_S, stdin=subprocess.DEVNULL)
    except subprocess.TimeoutExpired:
        return None, TIMEOUT_S
    return result, time.monotonic() - start


def read_table(path):
    rows = []
    with open(path, encoding="utf-8") as f:
        for number, raw in enumerate(f, 1):
            line = raw.rstrip("\n")
            if not line or line.startswith("#"):
                continue
            cols = line.split("\t")
            if cols[0] == "file":  # the header
                continue
            if not 4 <= len(cols) <= 5:
                sys.exit(f"{path}:{number}: expected 4 or 5 tab-separated columns, got {len(cols)}")
            command = cols[4] if len(cols) == 5 and cols[4] else DEFAULT_COMMAND
            rows.append({"file": cols[0], "exit": int(cols[1]), "line": cols[2], "fragment": cols[3],
                         "command": command, "where": f"{path}:{number}"})
    return rows


def check_refusal(ankle, case, args, file_shown, line, fragment, expected_exit, out_dir, cwd):
    """Runs `ankle args` and checks a refusal of `file_shown` at `line` ("-": a command-line error,
    which names no file), with `fragment` in the message, and no trace of `out_dir`."""
    result, elapsed = run(ankle, args, cwd)
    if result is None:
        fail(case, f"no answer within {TIMEOUT_S:.0f} s (hangs)")
        return
    if result.returncode != expected_exit:
        fail(case, f"exit code {result.returncode}, expected {expected_exit}", result)
    if result.stdout:
        fail(case, "printed on stdout; a refused input must not print results", result)
    if not result.stderr.endswith("\n") or result.stderr.count("\n") != 1:
        fail(case, "stderr is not exactly one line", result)
    message = result.stderr.rstrip("\n")
    if line != "-":
        where = f"{file_shown}: " if int(line) == 0 else f"{file_shown}:{line}: "
        if not message.startswith(where):
            fail(case, f"message does not start with {where!r}", result)
        elif not message[len(where):].strip():
            fail(case, "message says where but not what is wrong", result)
    if fragment not in message:
        fail(case, f"message does not contain {fragment!r}", result)
    if os.path.lexists(out_dir):
        fail(case, f"the output directory {out_dir} was created")
    if elapsed > QUICK_S:
        fail(case, f"took {elapsed:.1f} s to refuse (more than {QUICK_S:.0f} s)")


def corpus_cases(ankle, corpus, model, tmp):
    rows = read_table(os.path.join(corpus, "expected.tsv"))
    # File "-": a command-line case that reads no file of the corpus.
    listed = {r["file"] for r in rows if r["file"] != "-"}
    present = {f for f in os.listdir(corpus) if f not in NOT_CORPUS}
    for missing in sorted(present - listed):
        fail(missing, "is in the corpus but not in expected.tsv: add its expectation")
    for stale in sorted(listed - present):
        fail(stale, "is listed in expected.tsv but not in the corpus")
    for number, r in enumerate(rows):
        if r["file"] != "-" and r["file"] not in present:
            continue
        path = os.path.join(corpus, r["file"])
        case = r["file"] if r["file"] != "-" else r["command"]
        # The output directory's parent does not exist either: nothing may be created.
        out = os.path.join(tmp, f"out_{number}", "results")
        args = [a.format(file=path, out=out, model=model) for a in shlex.split(r["command"])]
        # "OTHER:LINE": the message names another file of the corpus (a study's base model).
        shown, line = path, r["line"]
        if ":" in line:
            other, line = line.rsplit(":", 1)
            shown = os.path.join(corpus, other)
        check_refusal(ankle, case, args, shown, line, r["fragment"], r["exit"], os.path.dirname(out), tmp)
    return len(rows)


def special_cases(ankle, model, tmp):
    """Files that are not what they claim, made here rather than kept in the repository."""
    n = 0

    def refuse(case, path, fragment, line="0"):
        nonlocal n
        n += 1
        out = os.path.join(tmp, "out_" + case, "results")
        check_refusal(ankle, case, ["solve", path, "--out", out], path, line, fragment, 2, os.path.dirname(out), tmp)

    directory = os.path.join(tmp, "a_directory.xml")
    os.mkdir(directory)
    refuse("directory", directory, "it is a directory")
    refuse("missing file", os.path.join(tmp, "no_such_model.xml"), "it does not exist")
    refuse("missing directory", os.path.join(tmp, "no_such_dir", "model.xml"), "it does not exist")
    refuse("device", "/dev/null", "it is not a regular file")
    fifo = os.path.join(tmp, "a_fifo.xml")
    os.mkfifo(fifo)  # opening it would block: it must be refused without being opened
    refuse("fifo", fifo, "it is not a regular file")

    binary = os.path.join(tmp, "random.xml")
    with open(binary, "wb") as f:
        f.write(bytes((i * 7919 + 13) % 256 for i in range(1 << 20)))
    refuse("binary file", binary, "NUL bytes", "1")  # a fault of the text: line 1, as xmllint

    # 100 MB: a valid model followed by a comment that makes it huge. Refused by its size,
    # before it is read.
    with open(model, encoding="utf-8") as f:
        text = f.read()
    big = os.path.join(tmp, "big.xml")
    with open(big, "w", encoding="utf-8") as f:
        f.write(text + "<!--\n")
        block = ("x" * 1023 + "\n") * 1024
        for _ in range(100):
            f.write(block)
        f.write("-->\n")
    refuse("100 MB file", big, "too large")
    os.remove(big)

    # Output into an existing directory: the refusal leaves it empty.
    existing = os.path.join(tmp, "existing_out")
    os.mkdir(existing)
    bad = os.path.join(tmp, "bad.xml")
    with open(bad, "w", encoding="utf-8") as f:
        f.write(text.replace('A="10"', 'A="ten"', 1))
    result, _ = run(ankle, ["solve", bad, "--out", existing], tmp)
    n += 1
    if result is None or result.returncode != 2 or os.listdir(existing):
        fail("existing output directory", f"not refused cleanly; it holds {os.listdir(existing)}", result)
    return n


def positive_control(ankle, model, tmp):
    """The checks above would pass for a program that never writes anything: make sure
    this one does when the input is good."""
    out = os.path.join(tmp, "good", "results")
    result, _ = run(ankle, ["solve", model, "--out", out], tmp)
    if result is None or result.returncode != 0:
        fail("positive control", f"the valid model {model} did not solve", result)
        return
    for name in ("response.csv", "response.json"):
        if not os.path.isfile(os.path.join(out, name)):
            fail("positive control", f"{name} was not written")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--ankle", required=True, help="the built program")
    parser.add_argument("--corpus", required=True, help="the directory of invalid files (tests/invalid)")
    parser.add_argument("--model", required=True, help="a valid model (xml/planar_ankle.xml)")
    a = parser.parse_args()
    ankle = os.path.abspath(a.ankle)
    tmp = tempfile.mkdtemp(prefix="ankle_cli_invalid_")
    try:
        positive_control(ankle, os.path.abspath(a.model), tmp)
        n = corpus_cases(ankle, os.path.abspath(a.corpus), os.path.abspath(a.model), tmp)
        n += special_cases(ankle, os.path.abspath(a.model), tmp)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    if failures:
        print(f"\n{len(failures)} failure(s) in {n} cases", flush=True)
        return 1
    print(f"all {n} invalid inputs refused as expected")
    return 0


if __name__ == "__main__":
    sys.exit(main())
