#!/usr/bin/python3
"""Two builds of segrheo timed side by side in one run: each round runs every case with the old
build and then the new one (`segrheo run CASE --out DIR --no-plot [--set ...]`), so that a slow
spell of the shared machine hits both alike; medians over the rounds, and their ratio.

    /usr/bin/python3 bench/side_by_side.py --old OLD/segrheo --new build/apps/segrheo \
        [--rounds R] [--cpu C] [--out bench/results/side_by_side.csv]

--cpu C pins every run to processor C (taskset): on the shared development machine the two
processors differ by up to 1.6x in speed, and which one a run lands on is otherwise chance.

Times, all in s: `solve_seconds` of summary.yaml (the time stepping or the steady solve; absent
for the closed form), `run_time` (segrheo's own wall time of the solve: closures, solve, profile),
and the wall time of the whole process (start-up, case reading, solve, writing the files).
A case the old build cannot run (a method it does not have) is timed with the new one only.
"""
import argparse
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CASES = [
    ("transient, Fig. 2(a) default (100 cells, each build's default rtol)",
     "cases/transient_fig2a_well_mixed.yaml", []),
    ("transient, 100 cells, rtol 1e-4 for both", "cases/transient_fig2a_well_mixed.yaml",
     ["solver.rtol=1e-4"]),
    ("transient, 400 cells", "cases/transient_fig2a_well_mixed.yaml", ["solver.cells=400"]),
    ("closed form, Fig. 2(a), 201 points", "cases/fig2a_quadratic.yaml", []),
    ("steady, Fig. 2(a), 100 cells", "cases/fig2a_quadratic.yaml",
     ["solver.method=steady", "solver.cells=100"]),
]


def summary_values(path):
    out = {}
    with open(path) as fh:
        for line in fh:
            if line.startswith("#") or ":" not in line:
                continue
            key, rest = line.split(":", 1)
            try:
                out[key.strip()] = float(rest.split("#")[0])
            except ValueError:
                pass
    return out


def run(binary, case, sets, work, cpu):
    out = os.path.join(work, "out")
    shutil.rmtree(out, ignore_errors=True)
    cmd = ([] if cpu is None else ["taskset", "-c", str(cpu)]) + \
        [binary, "run", os.path.join(ROOT, case), "--out", out, "--no-plot"]
    for s in sets:
        cmd += ["--set", s]
    t0 = time.perf_counter()
    done = subprocess.run(cmd, capture_output=True, text=True)
    wall = time.perf_counter() - t0
    if done.returncode != 0:
        return None
    v = summary_values(os.path.join(out, "summary.yaml"))
    return {"solve_seconds": v.get("solve_seconds", float("nan")),
            "run_time": v.get("run_time", float("nan")), "process": wall,
            "error": v.get("max_error_vs_closed_form", float("nan"))}


def machine_state():
    """The checkout's commit and the load average, for a results file's header."""
    commit = subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"],
                            capture_output=True, text=True).stdout.strip()
    with open("/proc/loadavg") as fh:
        load = " ".join(fh.read().split()[:3])
    return commit, load


def write_whole(path, lines):
    """The results file whole (written beside it, then renamed)."""
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path + ".tmp", "w") as fh:
        fh.write("\n".join(lines) + "\n")
    os.replace(path + ".tmp", path)
    print(f"wrote {path}")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--old", required=True)
    ap.add_argument("--new", required=True)
    ap.add_argument("--rounds", type=int, default=9)
    ap.add_argument("--cpu", type=int, default=None)
    ap.add_argument("--out", default=os.path.join(ROOT, "bench", "results", "side_by_side.csv"))
    args = ap.parse_args()
    work = tempfile.mkdtemp(prefix="segrheo-side-by-side-")
    results = {(k, b): [] for k in range(len(CASES)) for b in ("old", "new")}
    for r in range(args.rounds):
        for k, (_, case, sets) in enumerate(CASES):
            for build, binary in (("old", args.old), ("new", args.new)):
                res = run(binary, case, sets, work, args.cpu)
                if res is not None:
                    results[(k, build)].append(res)
        print(f"round {r + 1} of {args.rounds}", file=sys.stderr)
    shutil.rmtree(work, ignore_errors=True)

    def med(rows, key):
        vals = [x[key] for x in rows if x[key] == x[key]]
        return statistics.median(vals) if vals else float("nan")

    commit, load = machine_state()
    def version(binary):
        return subprocess.run([binary, "--version"], capture_output=True, text=True).stdout.strip()
    # The builds by their versions, not by where they lie on this machine.
    command = " ".join("OLD" if a == args.old else "NEW" if a == args.new else a for a in sys.argv)
    lines = [
        "# segrheo side by side: two builds, alternating in each round (bench/side_by_side.py)",
        f"# command: {command}",
        f"# OLD: {version(args.old)}; NEW: {version(args.new)}",
        f"# date: {time.strftime('%Y-%m-%dT%H:%M:%SZ', time.gmtime())}; source: {commit}; "
        f"nproc {os.cpu_count()}; load average at end {load}",
        f"# {args.rounds} rounds; processor: {'any' if args.cpu is None else args.cpu}; medians; all times in s; max_error: max |f_L - Eq. 7| at the "
        "cell centres (1; nan for the closed form); ratio: old / new",
        "case,build,runs,solve_seconds,run_time,process_seconds,max_error",
    ]
    print()
    for k, (label, _, _) in enumerate(CASES):
        row = {}
        for build in ("old", "new"):
            rows = results[(k, build)]
            row[build] = (med(rows, "solve_seconds"), med(rows, "run_time"),
                          med(rows, "process"), rows[0]["error"] if rows else float("nan"))
            lines.append(f"\"{label}\",{build},{len(rows)},{row[build][0]:.6e},"
                         f"{row[build][1]:.6e},{row[build][2]:.6e},{row[build][3]:.6e}")
        ratio = [o / n if n == n and o == o and n > 0 else float("nan")
                 for o, n in zip(row["old"][:3], row["new"][:3])]
        print(f"{label}:\n  old: solve {1e3 * row['old'][0]:8.3f} ms, run {1e3 * row['old'][1]:8.3f}"
              f" ms, process {1e3 * row['old'][2]:8.1f} ms, error {row['old'][3]:.3e}\n"
              f"  new: solve {1e3 * row['new'][0]:8.3f} ms, run {1e3 * row['new'][1]:8.3f}"
              f" ms, process {1e3 * row['new'][2]:8.1f} ms, error {row['new'][3]:.3e}\n"
              f"  old/new: solve {ratio[0]:.2f}x, run {ratio[1]:.2f}x, process {ratio[2]:.2f}x")
    write_whole(args.out, lines)


if __name__ == "__main__":
    main()
