#!/usr/bin/python3
"""alpha(f) measured in the DEM mixture runs, against the force-based model's.

In steady state the large species' flux vanishes, f v_L = D df/dy (docs/theory.md, Eq. 4). With
the theory's D = b d_mix^2 gammadot and v_L = alpha(f) m_L g cos(theta) / (c pi eta d_L) (Eq. 5,
eta = tau / gammadot) the shear rate cancels, and each bin of a steady DEM profile gives

    alpha(y) = pi b c d_L d_mix(f)^2 tau(y) (d ln f / dy) / (m_L g cos theta),
    m_L = r^3, d_L = r, d_mix = 1 + (r - 1) f,

with tau the DEM's own shear stress in the bin, b the mixture's own b_mix (measured in the same
run from both species' displacements; the intruder run's b where the run did not record them)
and c from the intruder calibration. The model: alpha(f) = alpha0 (1 - f)(1 + k f),
alpha0 = m_N / r^3 - 1, with m_N, c from the same calibration and the paper's k.

Blocks of 100 time units of the steady part (the windows `segrheo compare` averages): the profile
of each block gives alpha in each bin, d ln f / dy by central differences over 1 d_S; mean and
standard error over the blocks, widened as `segrheo compare` widens its errors where blocks five
or more times as long scatter more (docs/theory.md, SA4). Bins with 0.05 < f < 0.95 and 2 <= y <= h - 3 d_S only (the
layering at the base and the dilute surface are outside the theory). Weighted least-squares fits
of alpha0 (1 - f)(1 + k f) with the case's k and with k = 0 (the linear form) give the alpha0 the
mixture asks for with each shape, and chi^2 per degree of freedom says which shape it follows.

    /usr/bin/python3 scripts/alpha_from_mixture.py      (Debian's numpy and matplotlib; seconds)

writes docs/validation/alpha_from_mixture.md, docs/validation/alpha_<scene>.png and
docs/validation/alpha_vs_incline.png.
Units: y in d_S, tau in m_S g / d_S^2; alpha dimensionless.
"""
import glob
import math
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from validation_report import flat_yaml as flat  # noqa: E402  (the report's reader of its YAML)

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
OUT = os.path.join(ROOT, "docs", "validation")

# scene, DEM run, intruder calibration, k of the case, inclination (deg), size ratio, layer h
SCENES = [
    ("fig2a", "dem_mixture_fig2a", "dem_intruders_r15", 1.5, 25.0, 1.5, 25.0),
    ("fig2b_29deg", "dem_mixture_fig2b_29deg", "dem_intruders_r15", 1.5, 29.0, 1.5, 25.0),
    ("fig3b_r2_fT050", "dem_mixture_fig3b_r2_f05", "dem_intruders_r2_steady", 2.0, 25.0, 2.0, 25.0),
    # Skipped until their runs exist (scripts/dem_reference_runs.sh).
    ("fig3a_fT020", "dem_mixture_fig3a_fT020", "dem_intruders_r15", 1.5, 25.0, 1.5, 25.0),
    ("fig3a_fT080", "dem_mixture_fig3a_fT080", "dem_intruders_r15", 1.5, 25.0, 1.5, 25.0),
    ("fig3b_r2_fT020", "dem_mixture_fig3b_r2_f02", "dem_intruders_r2_steady", 2.0, 25.0, 2.0, 25.0),
    ("fig3b_r2_fT080", "dem_mixture_fig3b_r2_f08", "dem_intruders_r2_steady", 2.0, 25.0, 2.0, 25.0),
    ("fig2b_23deg", "dem_mixture_fig2b_23deg", "dem_intruders_r15", 1.5, 23.0, 1.5, 25.0),
]
WINDOW = 20.0  # time units per mixture window (the reference runs' measure.profile_interval)
BLOCK = 100.0
MIN_LONG_BLOCKS = 5  # SA4's longest blocks: at least this many of them

# Intruders calibrated at a scene's own incline as well (theta -> run folder): the incline table
# then also gives alpha measured with that calibration's c and its model alpha0.
OWN_INCLINE_CALIBRATIONS = {29.0: "dem_intruders_r15_theta29"}


def long_block_growth(x):
    """SA4 of docs/theory.md for per-block values x[block, bin]: the squared errors of the longest
    blocks of m consecutive blocks with at least MIN_LONG_BLOCKS of them, over those of the
    blocks, summed over the bins (1 where there are too few blocks to tell)."""
    m = x.shape[0] // MIN_LONG_BLOCKS
    if m < 2:
        return 1.0
    n_long = x.shape[0] // m
    short = x[:n_long * m]
    longs = short.reshape(n_long, m, -1).mean(axis=1)
    v_short = (short.var(axis=0, ddof=1) / short.shape[0]).sum()
    v_long = (longs.var(axis=0, ddof=1) / n_long).sum()
    return v_long / v_short if v_short > 0 else 1.0


def calibration_values(folder):
    """m_N, c and c's 95% interval of an intruder calibration."""
    cal = open(os.path.join(ROOT, "validation_data", folder, "run", "calibration.yaml")).read()
    m_n = float(re.search(r"^\s+neutral_mass: ([^\s#]+)", cal, re.M).group(1))
    c = float(re.search(r"^\s+drag_coefficient: ([^\s#]+)", cal, re.M).group(1))
    c_lo, c_hi = (float(v) for v in re.search(
        r"drag_coefficient_ci95: \[([^,]+), ([^\]]+)\]", cal).groups())
    return m_n, c, c_lo, c_hi, cal


def windows(run):
    """(start_time, y, f_L, tau, msd) of every window record of a mixture run."""
    out = []
    for path in sorted(glob.glob(os.path.join(run, "cycles", "cycle_*.txt"))):
        words = open(path).read().split()
        start = float(words[words.index("start_time") + 1])
        at = words.index("profile")
        n = int(words[at + 1])
        rows = np.array(words[at + 2:at + 2 + 6 * n], dtype=float).reshape(n, 6)
        out.append((start, rows[:, 0], rows[:, 5], -rows[:, 3]))
    return out


def model_alpha(f, alpha0, k):
    return alpha0 * (1.0 - f) * (1.0 + k * f)


def fit_amplitude(f, a, se, k):
    """Weighted least squares of a = alpha0 (1 - f)(1 + k f) with the shape (k) fixed: alpha0,
    its standard error (scaled by the residual variance when that exceeds 1) and chi^2 per
    degree of freedom."""
    w = 1.0 / se ** 2
    g = (1.0 - f) * (1.0 + k * f)
    amp = float(np.sum(w * a * g) / np.sum(w * g * g))
    dof = max(len(a) - 1, 1)
    chi2 = float(np.sum(w * (a - amp * g) ** 2)) / dof
    return amp, math.sqrt(max(chi2, 1.0) / float(np.sum(w * g * g))), chi2


# The Fig. 2 mixture (r = 1.5, f_T = 0.5) on its three inclines, against the intruder calibration
# made at 25 deg: does alpha0 follow the incline?
INCLINE_SCENES = ("fig2b_23deg", "fig2a", "fig2b_29deg")


def inertial_number(theta_deg):
    """I of steady flow at the incline, mu(I) = tan(theta), in the calibrated mu(I)."""
    cal = open(os.path.join(ROOT, "validation_data", "dem_rheology_mono", "run",
                            "calibration.yaml")).read()
    get = lambda key: float(re.search(r"^\s+%s: ([^\s#]+)" % key, cal, re.M).group(1))
    mu = math.tan(math.radians(theta_deg))
    return get("I_0") * (mu - get("mu_s")) / (get("mu_2") - mu)


def incline_section(rows):
    """The table and figure of alpha0 against the incline (rows sorted by theta)."""
    md = ["## alpha0 against the incline (r = 1.5, f_T = 0.5)", "",
          "The intruders were calibrated at 25 deg, and the theory takes one alpha0 at every",
          "incline; measured in the mixtures it falls with the incline (and the inertial number",
          "of steady flow in the calibrated mu(I)). 25 deg's run recorded no displacements, so",
          "its alpha0 uses the intruder run's b; alpha is proportional to b, and with the b_mix",
          "of the other r = 1.5 runs at 25 deg (0.038 and 0.043 at f_T = 0.8 and 0.2) it would be",
          "0.31-0.35: still between 23 and 29 deg's. A row with other intruders: the same",
          "protocol at that incline (its m_N in the model; the mixture's alpha scaled by its c",
          "over the 25 deg one's, alpha being proportional to c).", "",
          "| theta (deg) | I | intruders (m_N, c) | alpha0 measured (se) | model | measured / model |",
          "|---|---|---|---|---|---|"]
    base = rows[0][5]
    for theta, a, se, model, own_b, intruders in rows:
        md.append("| %g | %.3f | %s | %.3f (%.3f)%s | %.3f | %.2f |" % (
            theta, inertial_number(theta), intruders, a, se,
            "" if own_b else " (intruder run's b)", model, a / model))
    fig, ax = plt.subplots(figsize=(5.5, 4))
    for theta, a, se, model, own_b, intruders in rows:
        other = intruders != base
        ax.errorbar([theta + (0.25 if other else 0.0)], [a], yerr=[1.96 * se],
                    fmt="o" if own_b else "s", ms=6, mfc=None if own_b else "white",
                    color="C2" if other else "C0")
        if other:
            ax.plot([theta - 0.6, theta + 0.9], [model, model], color="C2", lw=2,
                    label="intruders at %g deg: %.3f (and the mixture with their c)"
                    % (theta, model))
    ax.axhline(rows[0][3], color="C1", lw=2, label="intruder calibration at 25 deg: %.3f"
               % rows[0][3])
    ax.plot([], [], "o", color="C0", label="DEM mixture, its own b (95%)")
    ax.plot([], [], "s", color="C0", mfc="white", label="DEM mixture, the intruder run's b")
    ax.set_xlabel("theta (deg)")
    ax.set_ylabel("alpha0 (k of the case)")
    ax.set_ylim(bottom=0)
    ax.set_title("alpha0 of the r = 1.5, f_T = 0.5 mixture against the incline", fontsize=9)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(OUT, "alpha_vs_incline.png"), dpi=100)
    plt.close(fig)
    return md + ["", "![alpha0 against the incline](alpha_vs_incline.png)", ""]


def main():
    md = ["# alpha(f) measured in the DEM mixtures",
          "",
          "Generated by `scripts/alpha_from_mixture.py` from the committed runs of validation_data/",
          "(no DEM is rerun). In steady state f v_L = D df/dy; with the theory's D = b d_mix^2",
          "gammadot and v_L = alpha(f) m_L g cos(theta) / (c pi eta d_L) each bin of the DEM profile",
          "gives alpha = pi b c d_L d_mix^2 tau (d ln f/dy) / (m_L g cos theta), with the DEM's own",
          "tau, the mixture's own b (b_mix) where the run measured it, and c from the intruder",
          "calibration. Mean and standard error over blocks of 100 time units of the steady part",
          "(widened by SA4 of docs/theory.md where longer blocks scatter more);",
          "bins with 0.05 < f < 0.95 and 2 <= y <= h - 3. alpha is proportional to b c: the",
          "calibration's 95% interval of c alone moves every measured value by the factor given.",
          "",
          "| scene | b used | c [95%] | model alpha0 (k) | alpha0 fitted with the case's k: value, chi2/dof | with k = 0 | measured / model at f = 0.3, 0.5, 0.7 |",
          "|---|---|---|---|---|---|---|"]
    details = []
    incline = []  # (theta, alpha0 fitted, se, model alpha0, own b) of r = 1.5, f_T = 0.5
    for scene, run_name, intruders, k, theta_deg, r, h in SCENES:
        run = os.path.join(ROOT, "validation_data", run_name, "run")
        cmp_path = os.path.join(OUT, scene, "calibrated", "comparison.yaml")
        if not os.path.isdir(run) or not os.path.exists(cmp_path):
            print("skipped %s: no run or no comparison" % scene)
            continue
        cmp = flat(cmp_path)
        steady_from = float(cmp["averaged_from"])
        m_n, c, c_lo, c_hi, cal = calibration_values(intruders)
        own = re.search(r"b_mix: \[([^,]+), ([^\]]+)\]", cmp.get("dem_diffusivity", ""))
        if own:
            b, b_label = float(own.group(1)), "b_mix = %.4f (the run's own)" % float(own.group(1))
        else:
            b = float(re.search(r"^\s+b: ([^\s#]+)", cal, re.M).group(1))
            b_label = "b = %.4f (intruder run; no displacements recorded)" % b
        alpha0 = m_n / r ** 3 - 1.0
        cos_t = math.cos(math.radians(theta_deg))
        ws = [w for w in windows(run) if w[0] >= steady_from - 1e-9]
        # Bins on one grid from the base; a window's profile ends at its highest grain.
        nb = min(len(w[1]) for w in ws)
        ws = [(w[0], w[1][:nb], w[2][:nb], w[3][:nb]) for w in ws]
        per_block = int(round(BLOCK / WINDOW))
        blocks = [ws[i:i + per_block] for i in range(0, len(ws) - per_block + 1, per_block)]
        y = blocks[0][0][1]
        alphas, fs = [], []
        for blk in blocks:
            f = np.mean([w[2] for w in blk], axis=0)
            tau = np.mean([w[3] for w in blk], axis=0)
            a = np.full_like(f, np.nan)
            for i in range(1, len(y) - 1):
                if not (0.05 < f[i] < 0.95 and 2.0 <= y[i] <= h - 3.0):
                    continue
                if f[i - 1] <= 0 or f[i + 1] <= 0:
                    continue
                dlnf = (math.log(f[i + 1]) - math.log(f[i - 1])) / (y[i + 1] - y[i - 1])
                d_mix = 1.0 + (r - 1.0) * f[i]
                a[i] = math.pi * b * c * r * d_mix ** 2 * tau[i] * dlnf / (r ** 3 * cos_t)
            alphas.append(a)
            fs.append(f)
        alphas = np.array(alphas)
        fs = np.array(fs)
        keep = np.all(np.isfinite(alphas), axis=0)
        n = len(blocks)
        a_mean = alphas[:, keep].mean(axis=0)
        growth = long_block_growth(alphas[:, keep])
        a_se = alphas[:, keep].std(axis=0, ddof=1) / math.sqrt(n) * math.sqrt(max(1.0, growth))
        f_mean = fs[:, keep].mean(axis=0)
        y_keep = y[keep]
        fit_k = fit_amplitude(f_mean, a_mean, a_se, k)
        fit_0 = fit_amplitude(f_mean, a_mean, a_se, 0.0)
        ratios = []
        for fq in (0.3, 0.5, 0.7):
            order = np.argsort(f_mean)
            am = np.interp(fq, f_mean[order], a_mean[order])
            ratios.append(am / model_alpha(fq, alpha0, k))
        md.append("| %s | %s | %.3g [%.3g, %.3g] | %.3f (%.2g) | %.3f +- %.3f, %.1f | %.3f +- %.3f, %.1f | %s |" % (
            scene, b_label, c, c_lo, c_hi, alpha0, k, fit_k[0], fit_k[1], fit_k[2], fit_0[0],
            fit_0[1], fit_0[2], ", ".join("%.2f" % q for q in ratios)))
        rows = ["| y | f_L | alpha measured (se) | model alpha(f) |", "|---|---|---|---|"]
        for yi, fi, ai, si in zip(y_keep, f_mean, a_mean, a_se):
            rows.append("| %.2f | %.3f | %.4f (%.4f) | %.4f |" % (yi, fi, ai, si,
                                                                 model_alpha(fi, alpha0, k)))
        details.append((scene, n, steady_from, rows, (c_lo / c, c_hi / c), growth))
        if scene in INCLINE_SCENES:
            incline.append((theta_deg, fit_k[0], fit_k[1], alpha0, own is not None, intruders))
            # alpha is proportional to c: with the scene's own incline's intruders, measured
            # alpha0 scales by their c over the 25 deg one's, and the model takes their m_N.
            folder = OWN_INCLINE_CALIBRATIONS.get(theta_deg)
            if folder and os.path.isdir(os.path.join(ROOT, "validation_data", folder, "run")):
                m_own, c_own = calibration_values(folder)[:2]
                incline.append((theta_deg, fit_k[0] * c_own / c, fit_k[1] * c_own / c,
                                m_own / r ** 3 - 1.0, own is not None, folder))
        # The figure: measured alpha against f, the model, the fit, the band of c's interval.
        fig, ax = plt.subplots(figsize=(6, 4.5))
        ax.errorbar(f_mean, a_mean, yerr=1.96 * a_se, fmt="o", ms=4,
                    label="DEM mixture, %d blocks (95%%)" % n)
        fg = np.linspace(0, 1, 101)
        ax.plot(fg, model_alpha(fg, alpha0, k), lw=2,
                label="model: alpha0 = %.3f, k = %.2g" % (alpha0, k))
        ax.plot(fg, model_alpha(fg, fit_k[0], k), "--", lw=1.5,
                label="fit, k = %.2g: alpha0 = %.3f" % (k, fit_k[0]))
        ax.plot(fg, model_alpha(fg, fit_0[0], 0.0), ":", lw=1.5,
                label="fit, k = 0: alpha0 = %.3f" % fit_0[0])
        ax.set_xlabel("f_L")
        ax.set_ylabel("alpha(f)")
        ax.set_xlim(0, 1)
        ax.set_ylim(bottom=0)
        ax.set_title("%s: alpha from the steady DEM profile (c = %.3g: x [%.2f, %.2f])"
                     % (scene, c, c_lo / c, c_hi / c), fontsize=9)
        ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(os.path.join(OUT, "alpha_%s.png" % scene), dpi=100)
        plt.close(fig)
    md.append("")
    if len(incline) >= 2:
        md += incline_section(sorted(incline))
    for scene, n, steady_from, rows, (lo, hi), growth in details:
        md += ["## %s" % scene, "",
               "%d blocks from t = %g (SA4's g = %.2f); c's 95%% interval multiplies every "
               "measured alpha by %.2f to %.2f. ![alpha](alpha_%s.png)"
               % (n, steady_from, growth, lo, hi, scene), ""] + rows + [""]
    with open(os.path.join(OUT, "alpha_from_mixture.md"), "w") as f:
        f.write("\n".join(md) + "\n")
    print("wrote", os.path.join(OUT, "alpha_from_mixture.md"))


if __name__ == "__main__":
    main()
