#!/usr/bin/env python3
"""Model.solve() from Python against the same work in C++, on the reference planar model:
Model.solve() against the whole 51-step curve (tests/benchmarks/bench_statics,
BM_WholeCurve), and Model.solve() with its Response read (which makes the per-step table)
against the curve and its response table (tests/benchmarks/bench_response_table).
Prints the median times and the overheads. Not a test: timing depends on the machine's load.

usage: PYTHONPATH=build/python python3 tests/benchmarks/bench_python_solve.py [--build build] [--rounds 15]
"""
import argparse
import json
import os
import statistics
import subprocess
import time

import ankle_prestrain as ap


def cxx_median_us(executable, name, repetitions):
    run = subprocess.run([executable, f"--benchmark_filter=^{name}$", "--benchmark_format=json",
                          f"--benchmark_repetitions={repetitions}", "--benchmark_report_aggregates_only=true"],
                         capture_output=True, text=True, check=True)
    for b in json.loads(run.stdout)["benchmarks"]:
        if b.get("aggregate_name") == "median":
            assert b["time_unit"] == "us"
            return b["real_time"], b["cpu_time"]
    raise RuntimeError(f"no median for {name}")


def python_median_us(model, rounds, calls, read):
    model.solve().dtheta_deg  # builds the Simbody systems once, as the C++ benchmarks do before timing
    wall, cpu = [], []
    for _ in range(rounds):
        start, start_cpu = time.perf_counter(), time.process_time()
        for _ in range(calls):
            r = model.solve()
            if read:
                r.dtheta_deg
        wall.append((time.perf_counter() - start) / calls * 1e6)
        cpu.append((time.process_time() - start_cpu) / calls * 1e6)
    return statistics.median(wall), statistics.median(cpu)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--build", default="build", help="the build directory (for the C++ benchmarks)")
    parser.add_argument("--rounds", type=int, default=15)
    parser.add_argument("--calls", type=int, default=200, help="solves per round")
    args = parser.parse_args()
    benchmarks = os.path.join(args.build, "tests", "benchmarks")
    model = ap.load_model()
    # interleaved, so that a change in the machine's load hits both
    sweep_us, table_us, solve_us, read_us = [], [], [], []
    for _ in range(3):
        sweep_us.append(cxx_median_us(os.path.join(benchmarks, "bench_statics"), "BM_WholeCurve", args.rounds))
        table_us.append(cxx_median_us(os.path.join(benchmarks, "bench_response_table"), "BM_WholeCurveAndTable",
                                      args.rounds))
        solve_us.append(python_median_us(model, args.rounds, args.calls, read=False))
        read_us.append(python_median_us(model, args.rounds, args.calls, read=True))
    # wall and CPU time: on a loaded machine the CPU time is the steadier figure
    for clock, k in (("wall", 0), ("CPU", 1)):
        sweep, table, solve, read = (statistics.median(t[k] for t in v)
                                     for v in (sweep_us, table_us, solve_us, read_us))
        print(f"{clock} time per curve, median of {len(sweep_us)} x {args.rounds} rounds:")
        print(f"  C++ solveSweep (BM_WholeCurve):                         {sweep:8.1f} us")
        print(f"  Python Model.solve():                                   {solve:8.1f} us  "
              f"({100 * (solve / sweep - 1):+.1f} %)")
        print(f"  C++ solveSweep + responseTable (BM_WholeCurveAndTable): {table:8.1f} us")
        print(f"  Python Model.solve().dtheta_deg:                        {read:8.1f} us  "
              f"({100 * (read / table - 1):+.1f} %)")


if __name__ == "__main__":
    main()
