"""run_study: `ankle study` from Python, and the Study it leaves in its directory."""
import json
import os
import signal
import sys
import tempfile

from . import _core


class Study:
    """The outputs of a study in `directory`: `summary` (summary.json as a dict),
    `candidates()` (candidates.jsonl), `report` (the path of report.md)."""

    def __init__(self, directory, run):
        self.directory = directory
        self.run = run  # planned, reused, computed, accepted, recorded, summarized, wall_s

    @property
    def summary(self):
        """summary.json as a dict (written when the whole study is done)."""
        with open(os.path.join(self.directory, "summary.json"), encoding="utf-8") as f:
            return json.load(f)

    @property
    def report(self):
        return os.path.join(self.directory, "report.md")

    def candidates(self, as_frame=False):
        """Every candidate's record (candidates.jsonl) as a list of dicts, or with
        as_frame=True as a pandas DataFrame, nested fields flattened to dotted columns."""
        with open(os.path.join(self.directory, "candidates.jsonl"), encoding="utf-8") as f:
            records = [json.loads(line) for line in f if line.strip()]
        if not as_frame:
            return records
        import pandas

        return pandas.json_normalize(records)

    def __repr__(self):
        return f"Study({self.directory!r}, {self.run['accepted']} of {self.run['planned']} accepted)"


def run_study(path=None, out=None, models=None, threads=None, progress=True, resume=False, precision=None,
              max_models=None):
    """Runs the study at `path` (the embedded Table 1 study if None) into `out` (a new
    temporary directory if None), as `ankle study` does: `models` candidates per run (the
    description's count if None), on `threads` threads (every core if None), with the
    progress line on stderr, continuing an interrupted run with resume=True.

    The GIL is released while it runs. Ctrl-C (SIGINT) stops it after the candidates in
    progress, their records kept, and raises KeyboardInterrupt; SIGTERM raises SystemExit.
    Bad input raises InputError.

    With `precision` (deg), as `ankle study --precision`: each run grows in batches until
    every approach's mean-error interval has that half-width and the best approach is
    separated from the second, or until `max_models` per run (20000 if None); the Study's
    `run["precision"]` then says per run the candidates it took. Such a study is not resumed.
    """
    if out is None:
        out = tempfile.mkdtemp(prefix="ankle_study_")
    out = os.fspath(out)
    if precision is not None:
        runs = _core.run_study_to_precision("" if path is None else os.fspath(path), out, float(precision),
                                            20000 if max_models is None else int(max_models),
                                            0 if threads is None else int(threads), bool(progress))
        return Study(out, {"precision": runs})
    run = _core.run_study("" if path is None else os.fspath(path), out, 0 if models is None else int(models),
                          0 if threads is None else int(threads), bool(progress), bool(resume))
    stopped_by = run.pop("interrupted_by")
    if stopped_by:
        message = (f"study interrupted: {run['recorded']} of {run['planned']} candidates recorded in {out}; "
                   f"continue with run_study(..., out={out!r}, resume=True)")
        if stopped_by == signal.SIGINT:
            raise KeyboardInterrupt(message)
        print(message, file=sys.stderr)
        raise SystemExit(128 + stopped_by)  # the command's exit status
    return Study(out, run)


def sensitivity(path=None, run="1", samples=1024, threads=None, progress=False):
    """Sobol first-order and total indices of run `run` of the study at `path` (the
    embedded Table 1 study if None), as `ankle sensitivity --run RUN --samples N` computes
    them: each approach's error and the reference Δθ at the extreme loads, over the groups
    of the run's random inputs. Returns sensitivity.json as a dict. `samples` must be a power
    of two (ValueError otherwise, as for an unknown run id); every core if threads is None.
    """
    text = _core.sensitivity("" if path is None else os.fspath(path), str(run), int(samples),
                             0 if threads is None else int(threads), bool(progress))
    return json.loads(text)
