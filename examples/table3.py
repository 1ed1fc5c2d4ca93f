#!/usr/bin/env python3
"""The paper's Table 3 from Python: runs a prestrain study (the embedded Table 1 study by
default), shows each approach's average and maximal error per run beside the paper's, and
draws the distribution of the candidates' errors per approach and run.

    PYTHONPATH=build/python python3 examples/table3.py --models 50 --out results/table3

writes OUT/table3.csv and OUT/table3_errors.png (and the study's own outputs in OUT).
"""
import argparse
import os

import matplotlib

matplotlib.use(os.environ.get("MPLBACKEND", "Agg"))
import matplotlib.pyplot as plt  # noqa: E402
import pandas as pd  # noqa: E402

import ankle_prestrain as ap  # noqa: E402

# Table 3 of Ciszkiewicz (2024): per run id, avg and max error [deg] per approach.
PAPER_TABLE3 = {
    ("1", "avg"): [1.32, 2.05, 1.11, 1.40, 1.12], ("1", "max"): [1.55, 2.97, 1.87, 1.64, 1.86],
    ("2", "avg"): [1.79, 2.07, 1.58, 1.79, 1.59], ("2", "max"): [2.38, 3.66, 2.71, 2.48, 2.71],
    ("3", "avg"): [1.32, 2.51, 1.37, 1.38, 1.33], ("3", "max"): [2.72, 5.16, 3.88, 3.98, 4.31],
    ("4", "avg"): [1.73, 2.30, 1.62, 1.70, 1.57], ("4", "max"): [2.06, 3.13, 2.09, 2.24, 2.13],
}
PAPER_APPROACHES = ["strain-free", "2% shortening", "random #0", "random #1", "random #2"]


def table3(summary):
    """Our Table 3: rows (run id, avg/max), a column per approach [deg]."""
    rows = {}
    for run in summary["runs"]:
        for stat in ("avg", "max"):
            rows[(run["id"], stat)] = {a: e[stat] for a, e in run["error_deg"].items()}
    frame = pd.DataFrame.from_dict(rows, orient="index")
    frame.index.names = ["run", "stat"]
    return frame


def candidate_errors(records):
    """One row per accepted candidate and approach: run id, approach, error [deg]."""
    rows = [{"run": r["run_id"], "approach": a["name"], "error_deg": a["error_deg"]}
            for r in records if r["accepted"] for a in r["approaches"]]
    return pd.DataFrame(rows)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("study", nargs="?", help="study description (XML); the embedded Table 1 study if omitted")
    parser.add_argument("--models", type=int, default=None, help="candidates per run (the paper: 500)")
    parser.add_argument("--threads", type=int, default=None, help="worker threads (default: every core)")
    parser.add_argument("--out", default="results/table3", help="output directory")
    args = parser.parse_args()

    study = ap.run_study(args.study, out=args.out, models=args.models, threads=args.threads)
    ours = table3(study.summary)
    paper = pd.DataFrame.from_dict(PAPER_TABLE3, orient="index", columns=PAPER_APPROACHES)
    paper.index = pd.MultiIndex.from_tuples(paper.index, names=["run", "stat"])
    both = pd.concat({"ours": ours, "paper": paper.reindex(ours.index)}, axis=1)
    print("Table 3: error of the prestrain approaches [deg]")
    print(both.round(2).to_string())
    both.to_csv(os.path.join(args.out, "table3.csv"))

    errors = candidate_errors(study.candidates())
    runs = list(ours.index.get_level_values("run").unique())
    fig, axes = plt.subplots(1, len(runs), figsize=(3.2 * len(runs), 3.6), sharey=True, squeeze=False)
    for ax, run in zip(axes[0], runs):
        of_run = errors[errors["run"] == run]
        approaches = list(ours.columns)
        ax.boxplot([of_run.loc[of_run["approach"] == a, "error_deg"] for a in approaches], labels=approaches)
        ax.set_title(f"run {run}")
        ax.tick_params(axis="x", labelrotation=60)
    axes[0][0].set_ylabel("mean |Δθ − Δθ_ref| per load step [deg]")
    fig.tight_layout()
    figure = os.path.join(args.out, "table3_errors.png")
    fig.savefig(figure, dpi=120)
    print(f"wrote {os.path.join(args.out, 'table3.csv')} and {figure}")


if __name__ == "__main__":
    main()
