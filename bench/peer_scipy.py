#!/usr/bin/python3
"""The method of lines a researcher would write instead of segrheo, as a peer for the work-precision
chart: the same finite-volume model of the Fig. 2(a) case (docs/theory.md, "Transient problem":
quasi-steady momentum, so the shear rate is explicit in f; Scharfetter-Gummel fluxes with the
logarithmic mean of the acceptors softened below 1e-6; uniform grid of N cells) integrated by
scipy's solve_ivp with method BDF and the tridiagonal Jacobian sparsity (jac_sparsity), from the
well-mixed start until max |df/dt| < 1e-8 (a terminal event, segrheo's steady test). Its error
is max |f_L - Eq. 7| at the cell centres, Eq. 7 from segrheo's closed form (its Python module).
Not a dependency of segrheo: bench/ only (Debian's python3-scipy).

    PYTHONPATH=build/python /usr/bin/python3 bench/peer_scipy.py [--reps R] [--out FILE] [--quick]

Writes bench/results/work_precision_peer.csv (units in its header). Checks first that its steady
state is segrheo's: the peer, run to a rate of 1e-12, against `solver.method: steady` with the
softened scheme's tolerance (they solve the same discrete equations; the softening moves f by
~1e-6, so agreement to 1e-5 is expected and stated in the header).
"""
import argparse
import os
import platform
import statistics
import subprocess
import sys
import time

import numpy as np
import scipy
from scipy.integrate import solve_ivp
from scipy.sparse import diags

import segrheo

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CASE = os.path.join(ROOT, "cases", "fig2a_quadratic.yaml")
RHO_P = 6.0 / np.pi  # grains of equal density, a grain of diameter d has mass d^3
SOFTENING = 1e-6


class Model:
    """df/dt = -div J on N uniform cells, J = 0 at the base and the surface."""

    def __init__(self, case, cells):
        v = case.value
        self.r = float(v("mixture.size_ratio"))
        self.f_t = float(v("mixture.large_fraction"))
        theta = np.radians(float(v("flow.inclination_deg")))
        h = float(v("flow.height"))
        m_n = float(v("segregation.neutral_mass"))
        self.k = float(v("segregation.k"))
        c = float(v("segregation.drag_coefficient"))
        self.b = float(v("diffusion.b"))
        mu_s, mu_2, i_0 = (float(v("rheology." + k)) for k in ("mu_s", "mu_2", "I_0"))
        phi = float(v("rheology.phi_max")) - float(v("rheology.phi_slope")) * (
            i_0 * (np.tan(theta) - mu_s) / (mu_2 - np.tan(theta)))
        resolved = case.resolved_yaml()  # the peer implements these choices only
        assert "alpha: quadratic" in resolved and "mean_diameter: volume" in resolved
        i_steady = i_0 * (np.tan(theta) - mu_s) / (mu_2 - np.tan(theta))
        rho = phi * RHO_P
        self.n = cells
        self.dy = h / cells
        self.y = (np.arange(cells) + 0.5) * self.dy
        y_face = np.arange(1, cells) * self.dy  # interior faces
        p_centre = rho * np.cos(theta) * (h - self.y)
        self.shear_scale = i_steady * np.sqrt(p_centre / RHO_P)  # gammadot d_mix
        self.tau_face = rho * np.sin(theta) * (h - y_face)
        alpha0 = m_n / self.r**3 - 1.0
        self.speed_per_inverse_viscosity = alpha0 * self.r**2 * np.cos(theta) / (c * np.pi)
        self.sparsity = diags([1, 1, 1], [-1, 0, 1], shape=(cells, cells))

    def rate(self, _t, f):
        d = 1.0 + (self.r - 1.0) * f
        g = self.shear_scale / d
        a, b = f[:-1], f[1:]
        g_face = 0.5 * (g[:-1] + g[1:])
        speed = self.speed_per_inverse_viscosity * g_face / self.tau_face  # 1 / eta = g / tau
        m = 0.5 * (a + b)
        q = np.maximum(1.0 - f, 0.0)
        soft = q * q / (q + SOFTENING)
        p, s = soft[:-1], soft[1:]
        with np.errstate(divide="ignore", invalid="ignore"):
            e = (p - s) / (p + s)
            lm = np.where(np.abs(e) < 1e-4, 0.5 * (p + s) * (1.0 - e * e / 3.0),
                          (p - s) / np.log(p / s))
        lm = np.where((p > 0) & (s > 0), lm, 0.0)
        v = speed * (1.0 + self.k * m) * lm
        diff = self.b * (1.0 + (self.r - 1.0) * m) ** 2 * g_face
        pe = v * self.dy / diff
        with np.errstate(divide="ignore", invalid="ignore"):
            bern = np.where(np.abs(pe) < 1e-10, 1.0 - 0.5 * pe, pe / np.expm1(pe))
        flux = diff / self.dy * ((bern + pe) * a - bern * b)
        j = np.concatenate(([0.0], flux, [0.0]))
        return -(j[1:] - j[:-1]) / self.dy


def solve(model, rtol, steady_tolerance=1e-8, t_end=1e7):
    def steady(t, f):
        return np.max(np.abs(model.rate(t, f))) - steady_tolerance
    steady.terminal = True
    steady.direction = -1
    f0 = np.full(model.n, model.f_t)
    return solve_ivp(model.rate, (0.0, t_end), f0, method="BDF", rtol=rtol, atol=1e-10,
                     jac_sparsity=model.sparsity, events=steady)


def eq7_at_centres(case, cells):
    exact = segrheo.solve(case.with_values({"solver.method": "closed_form",
                                            "solver.points": 2 * cells + 1}))
    return exact["profile"]["f_L"][1::2]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--reps", type=int, default=5)
    ap.add_argument("--out", default=os.path.join(ROOT, "bench", "results",
                                                  "work_precision_peer.csv"))
    ap.add_argument("--quick", action="store_true")
    args = ap.parse_args()
    case = segrheo.load_case(CASE)
    cells = [25, 100] if args.quick else [25, 50, 100, 200, 400]
    rtols = [1e-4] if args.quick else [1e-3, 1e-4, 1e-5, 1e-6]

    # The same discrete model: the peer's steady state against segrheo's steady solver.
    model = Model(case, 100)
    tight = solve(model, 1e-8, steady_tolerance=1e-12)
    ours = segrheo.solve(case.with_values({"solver.method": "steady", "solver.cells": 100}))
    agreement = float(np.max(np.abs(tight.y[:, -1] - ours["profile"]["f_L"])))
    print(f"same model: max |f_peer - f_segrheo steady| at N = 100 = {agreement:.2e}")

    rows = []
    start = time.time()
    for n in cells:
        exact = eq7_at_centres(case, n)
        model = Model(case, n)
        for rtol in rtols:
            walls = []
            for _ in range(args.reps):
                t0 = time.perf_counter()
                sol = solve(model, rtol)
                walls.append(time.perf_counter() - t0)
            steady = sol.status == 1
            error = float(np.max(np.abs(sol.y[:, -1] - exact))) if steady else float("nan")
            rows.append((n, rtol, statistics.median(walls), min(walls), error, sol.nfev, sol.njev,
                         sol.t[-1], "ok" if steady else "not_steady"))
            print(f"peer N = {n:3d} rtol = {rtol:.0e}: median {1e3 * rows[-1][2]:8.2f} ms, "
                  f"error {error:.3e}, nfev {sol.nfev}, njev {sol.njev}, t {sol.t[-1]:.0f}")
            sys.stdout.flush()

    commit = subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"],
                            capture_output=True, text=True).stdout.strip()
    with open("/proc/loadavg") as fh:
        load = fh.read().split()[:3]
    header = [
        "# peer: scipy solve_ivp BDF with the tridiagonal jac_sparsity, the same finite-volume "
        "model as segrheo's transient (bench/peer_scipy.py), Fig. 2(a) case (cases/"
        "fig2a_quadratic.yaml), uniform grid, well-mixed start, to max |df/dt| < 1e-8 (event)",
        f"# command: {' '.join(sys.argv)}",
        f"# date: {time.strftime('%Y-%m-%dT%H:%M:%SZ', time.gmtime())}; source: {commit}; "
        f"python {platform.python_version()}, numpy {np.__version__}, scipy {scipy.__version__}; "
        f"machine: nproc {os.cpu_count()}, {platform.machine()}; load average at end "
        f"{' '.join(load)}",
        f"# same model: max |f_peer (rate 1e-12) - f_segrheo (solver.method: steady)| at N = 100 "
        f"= {agreement:.2e} (the peer keeps the 1e-6 acceptor softening of time stepping)",
        f"# {args.reps} timed repetitions each; atol 1e-10",
        "# median_seconds, min_seconds: wall time of solve_ivp in s (one thread); max_error: "
        "max |f_L - Eq. 7| at the cell centres (1); nfev, njev: scipy's counts; t_final: "
        "sqrt(d_S/g)",
        "cells,rtol,median_seconds,min_seconds,max_error,nfev,njev,t_final,status",
    ]
    rows.sort(key=lambda r: (r[1], r[0]))  # by rtol, then N: the chart's lines run over N
    os.makedirs(os.path.dirname(args.out), exist_ok=True)
    tmp = args.out + ".tmp"
    with open(tmp, "w") as fh:
        fh.write("\n".join(header) + "\n")
        for r in rows:
            fh.write(f"{r[0]},{r[1]:.0e},{r[2]:.6e},{r[3]:.6e},{r[4]:.6e},{r[5]},{r[6]},"
                     f"{r[7]:.6g},{r[8]}\n")
    os.replace(tmp, args.out)
    print(f"wrote {args.out} ({time.time() - start:.0f} s)")


if __name__ == "__main__":
    main()
