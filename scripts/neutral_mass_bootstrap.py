#!/usr/bin/python3
"""How far the m_N interval of an intruder calibration can be trusted: Fieller's interval as
`segrheo calibrate` gives it, against a bootstrap over the protocol's cycles.

`segrheo calibrate` fits x = eta d_L v_L = a + beta m_L by weighted least squares, each mass's
v_L the mean of its trajectories' least-squares slopes with the standard error of that mean
(docs/theory.md, "DEM scene and protocol"; NM1, NM2 of src/dem/protocol/neutral_mass_fit.hpp), and
gives m_N = -a / beta with Fieller's 95% interval: normal quantiles, or, when the reduced chi^2
exceeds 1, the covariance scaled by it and Student's t of n_masses - 2 degrees of freedom. Two
things the fit takes on trust are checked here from the recorded trajectories:

- that trajectories are independent: the intruders of a cycle share one flow, so the slopes of
  two of one mass in one cycle may be correlated; their correlation is measured (0: as the fit
  takes them);
- that the interval covers as stated: the bootstrap over whole cycles (cycles drawn with
  replacement, 4,000 times, every trajectory of a drawn cycle kept) needs neither independence
  within a cycle nor the chi^2 rule (it does take the cycles as independent and alike), and its
  percentile interval is set beside Fieller's, and beside Fieller's with normal quantiles and no
  scaling (the rule's other branch).

x = eta v_L with eta = tau / gammadot of the cycles' mean profile at each mass's mean height, as
`segrheo calibrate` takes it (d_L is common to all intruders of a run and cancels from m_N); a
bootstrap sample recomputes that profile from its own cycles. Units: m_N in m_S (the small
grains' mass).

    /usr/bin/python3 scripts/neutral_mass_bootstrap.py [RUN_DIR ...]    (numpy; seconds)

With no argument it reads every validation_data/dem_intruders_*/run and writes
docs/validation/neutral_mass_bootstrap.md; runs named on the command line are only printed.
"""
import glob
import math
import os
import re
import sys

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
OUT = os.path.join(ROOT, "docs", "validation", "neutral_mass_bootstrap.md")
DRAWS = 4000
SEED = 2021
Z975 = 1.959963984540054
# Student's t, 97.5% quantile, for 1-10 degrees of freedom (neutral_mass_fit.cpp's table).
T975 = [12.706205, 4.302653, 3.182446, 2.776445, 2.570582, 2.446912, 2.364624, 2.306004,
        2.262157, 2.228139]


def read_cycles(run):
    """Per cycle: its trajectories as (mass, slope, mean height) and its depth profile's y, u
    and shear stress tau = -sigma_xy (the cycle record's columns y phi u sigma_xy sigma_yy ...)."""
    cycles = []
    for path in sorted(glob.glob(os.path.join(run, "cycles", "cycle_*.txt"))):
        t, rows, profile, in_profile, diameters = None, [], [], False, set()
        with open(path) as f:
            for line in f:
                words = line.split()
                if not words:
                    continue
                if words[0] == "t":
                    t = np.array([float(w) for w in words[1:]])
                elif words[0] == "intruder":
                    mass = float(words[words.index("mass") + 1])
                    diameters.add(float(words[words.index("diameter") + 1]))
                    y = np.array([float(w) for w in words[words.index("y") + 1:]])
                    rows.append((mass, y))
                elif words[0] == "profile":
                    in_profile = True
                elif in_profile:
                    try:
                        profile.append([float(w) for w in words[:4]])
                    except ValueError:
                        in_profile = False
        if t is None:
            continue
        tc = t - t.mean()
        trajectories = [(m, float(np.dot(tc, y - y.mean()) / np.dot(tc, tc)), float(y.mean()))
                        for m, y in rows]
        prof = np.array(profile)
        cycles.append({"traj": trajectories, "y": prof[:, 0], "u": prof[:, 2],
                       "tau": -prof[:, 3], "diameters": diameters})
    return cycles


def viscosity(cycles):
    """eta = tau / gammadot of the cycles' mean profile (calibration_analysis.cpp), on its y."""
    bins = min(len(c["y"]) for c in cycles)
    y = cycles[0]["y"][:bins]
    u = np.mean([c["u"][:bins] for c in cycles], axis=0)
    tau = np.mean([c["tau"][:bins] for c in cycles], axis=0)
    lo = np.maximum(np.arange(bins) - 1, 0)
    hi = np.minimum(np.arange(bins) + 1, bins - 1)
    gd = (u[hi] - u[lo]) / (y[hi] - y[lo])
    with np.errstate(divide="ignore", invalid="ignore"):
        eta = np.where(gd != 0.0, tau / gd, 0.0)
    return y, eta


def per_mass(cycles):
    """Masses, x = eta v_L and its standard error per mass (eta at the mass's mean height; d_L
    is common to every intruder and cancels from m_N)."""
    by_mass = {}
    for cycle in cycles:
        for m, s, h in cycle["traj"]:
            by_mass.setdefault(m, []).append((s, h))
    y, eta = viscosity(cycles)
    masses = np.array(sorted(by_mass))
    x, se = [], []
    for m in masses:
        slopes = np.array([s for s, _ in by_mass[m]])
        e = np.interp(np.mean([h for _, h in by_mass[m]]), y, eta)
        x.append(e * slopes.mean())
        se.append(e * slopes.std(ddof=1) / math.sqrt(len(slopes)))
    return masses, np.array(x), np.array(se)


def fieller(masses, v, se, rule=True):
    """m_N and its 95% interval as neutral_mass_fit.cpp computes them (rule=False: normal
    quantiles, never scaled)."""
    w = 1.0 / se ** 2
    sw = w.sum()
    mb = (w * masses).sum() / sw
    vb = (w * v).sum() / sw
    smm = (w * (masses - mb) ** 2).sum()
    b = (w * (masses - mb) * (v - vb)).sum() / smm
    a = vb - b * mb
    chi2 = (w * (v - a - b * masses) ** 2).sum()
    dof = len(masses) - 2
    scale, q = 1.0, Z975
    if rule and dof > 0 and chi2 / dof > 1.0:
        scale, q = chi2 / dof, T975[dof - 1]
    vaa, vbb, vab = scale * (1.0 / sw + mb * mb / smm), scale / smm, -scale * mb / smm
    q2 = q * q
    qa = b * b - q2 * vbb
    qb = 2.0 * (a * b - q2 * vab)
    qc = a * a - q2 * vaa
    disc = qb * qb - 4.0 * qa * qc
    lo = hi = math.nan
    if qa > 0 and disc >= 0:
        r = math.sqrt(disc)
        lo, hi = (-qb - r) / (2 * qa), (-qb + r) / (2 * qa)
    return -a / b, lo, hi, chi2, dof


def same_mass_correlation(cycles):
    """Correlation of the slopes of two intruders of one mass in one cycle (their residuals from
    the mass's mean slope, in units of its spread), over every such pair, with its standard error
    1 / sqrt(pairs); None where no cycle holds two intruders of one mass. The per-mass standard
    errors of the fit take these trajectories as independent (0)."""
    by_mass = {}
    for c in cycles:
        for m, s, _ in c["traj"]:
            by_mass.setdefault(m, []).append(s)
    stats = {m: (np.mean(v), np.std(v, ddof=1)) for m, v in by_mass.items()}
    products, squares = [], []
    for c in cycles:
        z = {}
        for m, s, _ in c["traj"]:
            z.setdefault(m, []).append((s - stats[m][0]) / stats[m][1])
        for zs in z.values():
            for i in range(len(zs)):
                for j in range(i + 1, len(zs)):
                    products.append(zs[i] * zs[j])
                    squares.append(0.5 * (zs[i] ** 2 + zs[j] ** 2))
    if not products:
        return None
    return float(np.sum(products) / np.sum(squares)), 1.0 / math.sqrt(len(products)), len(products)


def calibration_values(run):
    """m_N and its 95% interval from the run's calibration.yaml (None without one)."""
    path = os.path.join(run, "calibration.yaml")
    if not os.path.exists(path):
        return None
    with open(path) as f:
        text = f.read()
    m = re.search(r"^\s+neutral_mass: ([^\s#]+)", text, re.M)
    ci = re.search(r"^\s+neutral_mass_ci95: \[([^,]+), ([^\]]+)\]", text, re.M)
    return float(m.group(1)), float(ci.group(1)), float(ci.group(2))


def analyse(run):
    cycles = read_cycles(run)
    masses, v, se = per_mass(cycles)
    m_n, lo, hi, chi2, dof = fieller(masses, v, se)
    _, lo_n, hi_n, _, _ = fieller(masses, v, se, rule=False)
    rng = np.random.default_rng(SEED)
    draws = []
    for _ in range(DRAWS):
        pick = rng.integers(0, len(cycles), len(cycles))
        mb, vb, sb = per_mass([cycles[i] for i in pick])
        # A resample without some mass, or with one trajectory of it, is not the protocol's fit.
        if len(mb) == len(masses) and np.all(sb > 0):
            draws.append(fieller(mb, vb, sb)[0])
    if len(draws) < 0.99 * DRAWS:
        sys.exit("%s: %d of %d resamplings lack a mass" % (run, DRAWS - len(draws), DRAWS))
    draws = np.array(draws)
    return {
        "run": os.path.relpath(run, ROOT),
        "cycles": len(cycles),
        "trajectories": sum(len(c["traj"]) for c in cycles),
        "masses": len(masses),
        "m_n": m_n,
        "calibration": calibration_values(run),
        "diameters": {d for c in cycles for d in c["diameters"]},
        "fieller": (lo, hi),
        "chi2": chi2,
        "dof": dof,
        "normal": (lo_n, hi_n),
        "boot": tuple(np.percentile(draws, [2.5, 97.5])),
        "boot_sd": float(draws.std(ddof=1)),
        "pairs": same_mass_correlation(cycles),
    }


def half_width(interval, centre):
    lo, hi = interval
    return 100.0 * (hi - lo) / (2.0 * centre)


def main():
    runs = sys.argv[1:] or sorted(
        d for d in glob.glob(os.path.join(ROOT, "validation_data", "dem_intruders_*", "run"))
        if glob.glob(os.path.join(d, "cycles", "cycle_*.txt")))
    rows = [analyse(os.path.abspath(r)) for r in runs]
    lines = [
        "# m_N's 95% interval: Fieller's against a bootstrap over cycles",
        "",
        "Written by `/usr/bin/python3 scripts/neutral_mass_bootstrap.py` from the committed",
        "trajectories (its docstring says what is computed). m_N in m_S; half-widths in % of m_N.",
        "*Fieller (calibrate)*: the interval `segrheo calibrate` reports (normal quantiles, or the",
        "covariance scaled by chi^2/dof and Student's t of dof when chi^2/dof > 1); *normal*: the",
        "same fit with normal quantiles, never scaled (the two agree where chi^2/dof <= 1);",
        "*bootstrap*: the 2.5 and 97.5 percentiles of m_N over %d resamplings of whole cycles" %
        DRAWS,
        "(seed %d), which keeps whatever correlation the intruders of a cycle have but takes the" %
        SEED,
        "cycles as independent and alike. *Same-mass rho*: the correlation of the slopes of two",
        "intruders of one mass released in one cycle, +- its standard error (the fit's per-mass",
        "errors take them as independent, 0; a cycle of the r = 2 runs holds one intruder a mass).",
        "",
        "| run | cycles | trajectories | m_N | Fieller (calibrate) | chi^2, dof | normal | "
        "bootstrap | same-mass rho |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        if len(r["diameters"]) != 1:
            sys.exit("%s: intruders of several diameters; d_L does not cancel" % r["run"])
        cal = r["calibration"]
        if cal is not None and not np.allclose(cal, (r["m_n"],) + tuple(r["fieller"]),
                                               rtol=1e-6):
            sys.exit("%s: m_N %.9g [%.9g, %.9g] here but %s in its calibration.yaml" %
                     ((r["run"], r["m_n"]) + tuple(r["fieller"]) + (cal,)))
        f, n, b = r["fieller"], r["normal"], r["boot"]
        pairs = ("%.2f +- %.2f (%d pairs)" % r["pairs"]) if r["pairs"] else "-"
        lines.append(
            "| %s | %d | %d | %.3f | [%.2f, %.2f] (+-%.0f%%) | %.2f, %d | [%.2f, %.2f] (+-%.0f%%) "
            "| [%.2f, %.2f] (+-%.0f%%) | %s |" %
            (r["run"].replace("validation_data/", "").replace("/run", ""), r["cycles"],
             r["trajectories"], r["m_n"], f[0], f[1], half_width(f, r["m_n"]), r["chi2"], r["dof"],
             n[0], n[1], half_width(n, r["m_n"]), b[0], b[1], half_width(b, r["m_n"]), pairs))
    print("\n".join(lines))
    if sys.argv[1:]:
        return  # runs named on the command line: printed only, the committed table stays
    os.makedirs(os.path.dirname(OUT), exist_ok=True)
    tmp = OUT + ".tmp"
    with open(tmp, "w") as f:
        f.write("\n".join(lines) + "\n")
    os.replace(tmp, OUT)


if __name__ == "__main__":
    main()
