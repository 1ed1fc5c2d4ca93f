"""run_study: `ankle study` from Python, and the Study it leaves in its directory."""
import json
import os
import signal
import sys
import tempfile
import warnings

from . import _arguments, _core


class Study:
    """The outputs of a study in `directory`: `summary` (summary.json as a dict),
    `candidates()` (candidates.jsonl), `report` (the path of report.md)."""

    def __init__(self, directory, run):
        self.directory = directory
        # planned, reused, computed, accepted, recorded, summarized, wall_s; for a precision
        # study precision (per run), precision_deg (precision_mm for a force sweep), max_models, reused
        self.run = run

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
        as_frame=True as a tidy pandas DataFrame: one row per candidate and approach, with
        `run`, `run_id`, `index`, `accepted`, `approach`, `error_deg`, `error_lo_deg` and
        `error_hi_deg` (its range over the neutral zones; `error_mm`, `error_lo_mm` and
        `error_hi_mm` for a force sweep's displacement), the rest (`rest_theta_deg`, ...)
        and a `prestrain_<ligament>` column per ligament (the reference's prestrain at its
        rest), so that `frame.groupby(["run_id", "approach"]).error_deg.mean()` needs no
        unpacking. A candidate without approaches (rejected before them) has one row, its
        approach None."""
        with open(os.path.join(self.directory, "candidates.jsonl"), encoding="utf-8") as f:
            records = [json.loads(line) for line in f if line.strip()]
        if not as_frame:
            return records
        import pandas

        return pandas.DataFrame([row for r in records for row in _rows(r)])

    def errors(self):
        """The approaches' errors as a tidy pandas DataFrame: one row per run, candidate and
        approach, with `run_id`, `index`, `approach`, `error_deg` (`error_mm` for a force
        sweep; NaN where the approach did not solve), `accepted` and one column per ligament, named after it, holding the
        reference's prestrain at its rest (a fraction); a calibrated approach's rows also
        say how its fit ended (`fit_rms_deg`, `fit_optimum`; NaN/None for the others). A
        candidate rejected before its approaches has one row, its approach None.
        `study.errors().groupby(["run_id", "approach"]).error_deg.mean()` is Table 3's mean."""
        import pandas

        rows = []
        error = "error_deg"
        for r in self.candidates():
            names = [l["name"] for l in r.get("ligaments", [])]
            common = {"run_id": r.get("run_id"), "index": r.get("index"), "accepted": r.get("accepted")}
            common.update(zip(names, r.get("prestrain") or [None] * len(names)))
            approaches = r.get("approaches") or [{}]
            error = "error_" + _error_unit(approaches, error[len("error_"):])
            for a in approaches:
                fit = a.get("fit") or {}
                rows.append({**common, "approach": a.get("name"), error: a.get(error),
                             "fit_rms_deg": fit.get("rms_deg"), "fit_optimum": fit.get("optimum")})
        columns = ["run_id", "index", "approach", error, "accepted"]
        frame = pandas.DataFrame(rows)
        return frame[columns + [c for c in frame.columns if c not in columns]] if rows else frame

    def __repr__(self):
        if "precision" in self.run:
            counts = [r["candidates"] for r in self.run["precision"]]
            key = next(k for k in self.run if k.startswith("precision_"))
            return f"Study({self.directory!r}, to {self.run[key]} {key[len('precision_'):]}: {counts} candidates)"
        return f"Study({self.directory!r}, {self.run['accepted']} of {self.run['planned']} accepted)"


def _error_unit(approaches, default="deg"):
    """The unit of a record's errors, which its keys name (error_deg or error_mm)."""
    return next((k[len("error_"):] for a in approaches for k in a if k in ("error_deg", "error_mm")), default)


def _rows(record):
    """A record's rows of the tidy frame: one per approach."""
    common = {k: record.get(k) for k in ("run", "run_id", "index", "accepted", "solves")}
    for key, value in (record.get("rest") or {}).items():
        if not isinstance(value, (dict, list)):
            common[f"rest_{key}"] = value
    names = [l["name"] for l in record.get("ligaments", [])]
    for name, strain in zip(names, record.get("prestrain") or []):
        common[f"prestrain_{name}"] = strain
    approaches = record.get("approaches") or [{}]
    unit = _error_unit(approaches)
    for a in approaches:
        lo, hi = a.get(f"error_range_{unit}") or (None, None)
        yield {**common, "approach": a.get("name"), f"error_{unit}": a.get(f"error_{unit}"), f"error_lo_{unit}": lo,
               f"error_hi_{unit}": hi}


def open_study(directory):
    """The Study of the finished or interrupted study in `directory` (as run_study or
    `ankle study` left it): its records so far, its summary and report once finished.
    FileNotFoundError if the directory holds no study."""
    directory = os.fspath(directory)
    manifest = os.path.join(directory, "study.json")
    if not os.path.isfile(manifest):
        raise FileNotFoundError(f"{directory}: no study here (no study.json)")
    with open(manifest, encoding="utf-8") as f:
        planned = json.load(f).get("planned")
    records = []
    path = os.path.join(directory, "candidates.jsonl")
    if os.path.exists(path):
        with open(path, encoding="utf-8") as f:
            records = [json.loads(line) for line in f if line.strip()]
    run = {"planned": planned, "reused": len(records), "computed": 0,
           "accepted": sum(bool(r.get("accepted")) for r in records), "recorded": len(records),
           "summarized": os.path.exists(os.path.join(directory, "summary.json")), "wall_s": 0.0}
    return Study(directory, run)


def run_study(path=None, out=None, models=None, threads=None, progress=True, resume=False, precision=None,
              max_models=None, records=None, shard=None):
    """Runs the study at `path` (the embedded Table 1 study if None) into `out` (a new
    temporary directory if None), as `ankle study` does: `models` candidates per run (the
    description's count if None), on `threads` threads (every core if None), with the
    progress line on stderr. `records` is what candidates.jsonl keeps of each candidate:
    "compact" (what the summary, report and resume need) or "full" (every approach's curve,
    slack lengths, rest and solver statistics too), as `--records`; ValueError otherwise.

    shard=(k, n) runs only share k of n (the candidates whose number modulo n is k), as
    `ankle study --shard K/N`: `out` then holds the shard's records and no summary or report,
    and merge() of the n shards' directories gives the whole study's bytes. ValueError for a
    share that is not 0 <= k < n.

    resume=True continues the study in `out` from its records, as `ankle study --resume`:
    the study, `models`, share and `records` it holds are used unless given (then `path` may
    be None); resuming with another `records` than the directory's raises InputError, nothing
    written. Without a study in `out`, it starts afresh.

    The GIL is released while it runs. Ctrl-C (SIGINT) stops it after the candidates in
    progress, their records kept, and raises KeyboardInterrupt; SIGTERM raises SystemExit.
    Bad input raises InputError. A study with a single approach has nothing to compare: it
    is run and written complete (no comparisons in its summary), and a UserWarning says so
    with the command's message, where `ankle study` exits with 2.

    With `precision` (in the response's unit: deg, or mm for a force sweep), as
    `ankle study --precision`: each run grows in batches until
    every approach's mean-error interval has that half-width and the best approach is
    separated from the second, or until `max_models` per run (20000 if None); the Study's
    `run["precision"]` then says per run the candidates it took. `models` is refused with
    it, and so are `shard`, and `max_models` without it (ValueError). Such a study appends its records as they
    come and resumes like any other: resume=True continues an interrupted or complete
    precision study to the bytes of one never stopped, to the target in its study.json when
    `precision` is None (another target is refused).
    """
    models = _arguments.count("models", models, "ankle study --models")
    threads = _arguments.count("threads", threads, "ankle study --threads")
    precision = None if precision is None else _arguments.number("precision", precision)
    max_models = None if max_models is None else _arguments.integer("max_models", max_models)
    if records is not None and not isinstance(records, str):
        raise TypeError(f"records must be 'compact' or 'full', not {type(records).__name__} {records!r}")
    if out is None:
        out = tempfile.mkdtemp(prefix="ankle_study_")
    out = os.fspath(out)
    run = _core.run_study("" if path is None else os.fspath(path), out, 0 if models is None else int(models),
                          0 if threads is None else int(threads), bool(progress), bool(resume),
                          None if records is None else str(records),
                          None if precision is None else float(precision),
                          None if max_models is None else int(max_models), _shard_text(shard))
    stopped_by = run.pop("interrupted_by")
    single_approach = run.pop("single_approach")
    if stopped_by:
        if "precision" in run:
            done = f"{out} holds the records so far"
        else:
            done = f"{run['recorded']} of {run['planned']} candidates recorded in {out}"
        message = f"study interrupted: {done}; continue with run_study(..., out={out!r}, resume=True)"
        if stopped_by == signal.SIGINT:
            raise KeyboardInterrupt(message)
        print(message, file=sys.stderr)
        raise SystemExit(128 + stopped_by)  # the command's exit status
    if single_approach:
        # The command writes everything and then exits 2; here the Study is still returned.
        warnings.warn(single_approach, UserWarning, stacklevel=2)
    return Study(out, run)


def _shard_text(shard):
    """(k, n) as the command's K/N, None as None."""
    if shard is None:
        return None
    k, n = shard
    return f"{int(k)}/{int(n)}"


def merge(dirs, out):
    """Combines the directories of shards 0 to n-1 of one study, each finished (run_study with
    shard=(k, n), or `ankle study --shard`), into `out` as `ankle merge DIR... --out OUT`:
    candidates.jsonl byte for byte as an unsharded run writes it, then summary.json and
    report.md. Returns the Study in `out`. Shards of another study, missing, duplicated or
    unfinished ones raise RuntimeError with the command's message, and `out` is left as it
    was; a single approach is warned of as by run_study."""
    out = os.fspath(out)
    run = _core.merge([os.fspath(d) for d in dirs], out)
    single_approach = run.pop("single_approach")
    if single_approach:
        warnings.warn(single_approach, UserWarning, stacklevel=2)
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
