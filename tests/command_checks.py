"""What the command-line tests share: running the program, and checks that collect their
failures (each printed as it happens) for the exit status at the end."""
import subprocess
import time

failures = []


def check(ok, what, result=None):
    """Records `what` as failed unless `ok`, with the run's exit status and output if given;
    returns `ok`."""
    if not ok:
        if result is not None:
            what += f"\n    exit {result.returncode}\n    stdout: {result.stdout[-2000:]!r}"
            what += f"\n    stderr: {result.stderr[-2000:]!r}"
        failures.append(what)
        print("FAIL " + what, flush=True)
    return ok


def run(ankle, args, cwd=None, env=None, timeout=600):
    """The program's run with `args`, its output captured and its wall time in `elapsed` [s]."""
    start = time.monotonic()
    result = subprocess.run([ankle] + args, cwd=cwd, env=env, capture_output=True, text=True, errors="replace",
                            timeout=timeout, stdin=subprocess.DEVNULL)
    result.elapsed = time.monotonic() - start
    return result


def finish():
    """The exit status: 1 when a check failed."""
    print(f"{len(failures)} check(s) failed" if failures else "all checks passed")
    return 1 if failures else 0
