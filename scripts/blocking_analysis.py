#!/usr/bin/python3
"""Are the steady profiles' standard errors big enough? A blocking analysis of DEM mixture runs.

segrheo's steady average (src/study/steady_average.cpp) takes the standard error of each bin's
mean over blocks of --block-time (100 time units by default), as if the blocks were independent.
If the windows are correlated over longer than a block, that error is too small. This script
reads a run's window records (RUN/mixture_profiles.csv, written by `segrheo calibrate` or
`segrheo dem analyse-lammps`), keeps the windows from --from on, and prints for f_L and u
- the windows' autocorrelation at lags 1, 2, 3, 5 and 10 (pooled over the bins, each bin's own
  mean taken off),
- the median over the bins of the block standard error for blocks of 100 to 700 time units
  (Flyvbjerg & Petersen, J. Chem. Phys. 91, 461 (1989): the error grows with the block until the
  blocks are independent, then stays, within its own scatter of about 1/sqrt(2 (blocks - 1))).

  /usr/bin/python3 scripts/blocking_analysis.py RUN_DIR [RUN_DIR ...] [--from T] [--y-range LO HI]

Units: t in sqrt(d_S/g); f_L dimensionless; u in sqrt(g d_S).
"""
import argparse
import math
import sys

import numpy as np


def windows_of(path):
    lines = [line for line in open(path) if not line.startswith("#")]
    names = lines[0].strip().split(",")
    data = np.array([[float(x) for x in line.split(",")] for line in lines[1:]])
    return {name: data[:, i] for i, name in enumerate(names)}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("runs", nargs="+")
    parser.add_argument("--from", dest="start", type=float, default=3590.0,
                        help="first window start used (default 3590, the Fig. 2(a) runs' steady part)")
    parser.add_argument("--y-range", nargs=2, type=float, default=[1.0, 22.0],
                        help="bins used, d_S above the base (default 1 22: off the base layer and the pure top)")
    args = parser.parse_args()
    for run in args.runs:
        d = windows_of(run + "/mixture_profiles.csv")
        keep = d["t_start"] >= args.start - 1e-9
        d = {k: v[keep] for k, v in d.items()}
        windows = np.unique(d["window"])
        ys = np.unique(d["y"])
        ys = ys[(ys > args.y_range[0]) & (ys < args.y_range[1])]
        window_time = float(np.median(np.diff(np.unique(d["t_start"]))))
        print(f"{run}: {len(windows)} windows of {window_time:g} from t = {args.start:g}, "
              f"{len(ys)} bins in y = ({args.y_range[0]:g}, {args.y_range[1]:g})")
        for name in ("f_L", "u"):
            x = np.full((len(windows), len(ys)), math.nan)
            for i, w in enumerate(windows):
                rows = d["window"] == w
                for j, y in enumerate(ys):
                    hit = rows & (d["y"] == y)
                    if hit.any():
                        x[i, j] = d[name][hit][0]
            x = x[:, ~np.isnan(x).any(axis=0)]
            centred = x - x.mean(axis=0)
            variance = (centred ** 2).mean()
            lags = (1, 2, 3, 5, 10)
            rho = [(centred[:-k] * centred[k:]).mean() / variance for k in lags]
            print(f"  {name}: window autocorrelation at lags {lags}: " +
                  " ".join(f"{r:.2f}" for r in rho))
            base = None
            for per in (5, 10, 14, 20, 35):
                blocks = len(windows) // per
                if blocks < 2:
                    continue
                means = x[: blocks * per].reshape(blocks, per, -1).mean(axis=1)
                se = float(np.median(means.std(axis=0, ddof=1) / math.sqrt(blocks)))
                base = base or se
                print(f"    blocks of {per * window_time:4.0f} ({blocks:2d} blocks): median se "
                      f"{se:.4f} ({se / base:.2f} x that of the first)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
