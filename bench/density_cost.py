#!/usr/bin/python3
"""What a density difference costs the continuum solvers: each case run with equal densities
(R = 1) and with R = 2 side by side in one run, alternating in every round, so that a slow spell of
the shared machine hits both alike; medians over the rounds, and their ratio.

    /usr/bin/python3 bench/density_cost.py --segrheo build/apps/segrheo [--rounds R] [--cpu C] \
        [--out bench/results/density_cost.csv]

With R != 1 the pressure is summed from the surface in every pass over the faces, the Jacobian
gains its rank-one upper part (RODAS3 and the steady Newton keep O(N) solves), and IDA falls back
to difference quotients over the full upper band (docs/theory.md, "Density differences").
Times in s: `solve_seconds` of summary.yaml, `run_time`, and the whole process's wall time.
"""
import argparse
import os
import shutil
import statistics
import sys
import tempfile
import time

from side_by_side import ROOT, machine_state, run, write_whole

CASES = [
    ("transient RODAS3, Fig. 2(a) from well mixed, 100 cells",
     "cases/transient_fig2a_well_mixed.yaml", []),
    ("transient IDA, Fig. 2(a) from well mixed, 100 cells",
     "cases/transient_fig2a_well_mixed.yaml", ["solver.integrator=ida"]),
    ("steady, Fig. 2(a), 100 cells", "cases/fig2a_quadratic.yaml",
     ["solver.method=steady", "solver.cells=100"]),
    ("steady, Fig. 2(a), 1000 cells", "cases/fig2a_quadratic.yaml",
     ["solver.method=steady", "solver.cells=1000"]),
]
RATIOS = ("1", "2")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--segrheo", required=True)
    ap.add_argument("--rounds", type=int, default=9)
    ap.add_argument("--cpu", type=int, default=None)
    ap.add_argument("--out", default=os.path.join(ROOT, "bench", "results", "density_cost.csv"))
    args = ap.parse_args()
    work = tempfile.mkdtemp(prefix="segrheo-density-cost-")
    results = {(k, r): [] for k in range(len(CASES)) for r in RATIOS}
    for n in range(args.rounds):
        for k, (_, case, sets) in enumerate(CASES):
            for ratio in RATIOS:
                res = run(args.segrheo, case, sets + [f"mixture.density_ratio={ratio}"], work,
                          args.cpu)
                if res is None:
                    sys.exit(f"density_cost: {case} with R = {ratio} failed")
                results[(k, ratio)].append(res)
        print(f"round {n + 1} of {args.rounds}", file=sys.stderr)
    shutil.rmtree(work, ignore_errors=True)

    def med(rows, key):
        return statistics.median(x[key] for x in rows)

    commit, load = machine_state()
    lines = [
        "# segrheo: equal densities against R = 2, alternating in each round (bench/density_cost.py)",
        f"# date: {time.strftime('%Y-%m-%dT%H:%M:%SZ', time.gmtime())}; source: {commit}; "
        f"nproc {os.cpu_count()}; load average at end {load}",
        f"# {args.rounds} rounds; processor: {'any' if args.cpu is None else args.cpu}; medians; "
        "all times in s; ratio: R = 2 / R = 1",
        "case,density_ratio,runs,solve_seconds,run_time,process_seconds",
    ]
    print()
    for k, (label, _, _) in enumerate(CASES):
        row = {r: (med(results[(k, r)], "solve_seconds"), med(results[(k, r)], "run_time"),
                   med(results[(k, r)], "process")) for r in RATIOS}
        for r in RATIOS:
            lines.append(f"\"{label}\",{r},{len(results[(k, r)])},{row[r][0]:.6e},"
                         f"{row[r][1]:.6e},{row[r][2]:.6e}")
        print(f"{label}:\n  R = 1: solve {1e3 * row['1'][0]:8.3f} ms, run {1e3 * row['1'][1]:8.3f} ms"
              f"\n  R = 2: solve {1e3 * row['2'][0]:8.3f} ms, run {1e3 * row['2'][1]:8.3f} ms"
              f"\n  R = 2 / R = 1: solve {row['2'][0] / row['1'][0]:.2f}x, "
              f"run {row['2'][1] / row['1'][1]:.2f}x")
    write_whole(args.out, lines)


if __name__ == "__main__":
    main()
