#!/usr/bin/python3
"""Regenerates docs/validation.md and its figures from the committed DEM data (no DEM rerun).

For every scene with a DEM mixture reference in validation_data/dem_mixture_*/ it runs, with the
segrheo of the build directory given:
  (a) the prediction from the project's own calibration, no fitting (cases/<scene>.yaml), with
      the uncertainty band of the calibration's 95% intervals of m_N, c and b;
  (b) the best fit of k to the DEM f_L profile, from (a)'s case;
  (c) the paper's and the literature's parameter values (cases/<scene>_literature.yaml);
and writes the rms of each, the overlays, and the sensitivity numbers the discussion cites.
Standard library only (Debian's /usr/bin/python3).

  scripts/validation_report.py [--segrheo build/apps/segrheo] [--out docs] [--include-unfinished]

and the checks of the DEM reference itself (REFERENCE_CHECKS: another box size, LAMMPS) by
`segrheo compare RUN_A RUN_B` once their second run is finished.
"""
import argparse
import math
import os
import re
import shutil
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# The scene's own case run in time from a well-mixed start (solver.method transient), for the
# comparison of the centre-of-mass separation in time where the scene has no transient case.
IN_TIME = "in_time"

# scene: (DEM reference directory, continuum case stem, intruder calibration folder, transient
# case of the same scene from a well-mixed start, or IN_TIME)
SCENES = [
    ("fig2a", "validation_data/dem_mixture_fig2a/run", "fig2a_quadratic", "dem_intruders_r15",
     "transient_fig2a_well_mixed"),
    ("fig2b_29deg", "validation_data/dem_mixture_fig2b_29deg/run", "fig2b_theta29",
     "dem_intruders_r15", IN_TIME),
    ("fig3b_r2_fT050", "validation_data/dem_mixture_fig3b_r2_f05/run", "fig3b_fT050",
     "dem_intruders_r2_steady", IN_TIME),
    # Queued in scripts/dem_reference_runs.sh; each is skipped until its run/ exists.
    ("fig3a_fT020", "validation_data/dem_mixture_fig3a_fT020/run", "fig3a_fT020",
     "dem_intruders_r15", IN_TIME),
    ("fig3a_fT080", "validation_data/dem_mixture_fig3a_fT080/run", "fig3a_fT080",
     "dem_intruders_r15", IN_TIME),
    ("fig3b_r2_fT020", "validation_data/dem_mixture_fig3b_r2_f02/run", "fig3b_fT020",
     "dem_intruders_r2_steady", IN_TIME),
    ("fig3b_r2_fT080", "validation_data/dem_mixture_fig3b_r2_f08/run", "fig3b_fT080",
     "dem_intruders_r2_steady", IN_TIME),
    ("fig2b_23deg", "validation_data/dem_mixture_fig2b_23deg/run", "fig2b_theta23",
     "dem_intruders_r15", IN_TIME),
]


def run(cmd):
    p = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit("failed (%d): %s\n%s%s" % (p.returncode, " ".join(cmd), p.stdout, p.stderr))
    return p.stdout


def flat_yaml(path):
    """key: value pairs of the top level of our own flat YAML files (values as text)."""
    out = {}
    with open(os.path.join(ROOT, path)) as f:
        for line in f:
            m = re.match(r"^([A-Za-z_0-9.]+):\s*(.*?)\s*(#.*)?$", line)
            if m:
                out[m.group(1)] = m.group(2)
    return out


def flat_braces(text):
    """{key: value, ...} of our flat YAML maps, values as text."""
    body = text.split("#")[0].strip().strip("{}")
    return dict((k.strip(), v.strip()) for k, v in (item.split(":", 1) for item in body.split(",")))


# The time scale alone (docs/validation_discussion.md, "The time scale"): b times lambda and c
# over lambda leave b c, and with it A of Eq. 7 and the steady profile, as they are.
TIME_SCALES = (0.5, 0.6, 0.7, 0.85, 1.0, 1.15, 1.3, 1.5, 1.75, 2.0, 2.25, 2.5, 3.0)


def time_scale_scan(segrheo, in_time, intruders, out, steady_compared):
    """(lambda, separation rms) at each TIME_SCALES, and the best lambda by a parabola in
    log(lambda) through the smallest rms and its neighbours. steady_compared: the case's f_L is
    its steady profile (a steady case run in time), which lambda must leave as it is."""
    cal = dict(zip([v.split("=")[0] for v in provided(intruders)[1::2]],
                   [float(v.split("=")[1]) for v in provided(intruders)[1::2]]))
    b, c = cal["diffusion.b"], cal["segregation.drag_coefficient"]
    points = []
    for lam in TIME_SCALES:
        d = os.path.join(out, "time_scale", "lambda_%g" % lam)
        run([segrheo] + in_time + ["--set", "diffusion.b=%.10g" % (b * lam), "--set",
                                   "segregation.drag_coefficient=%.10g" % (c / lam), "--out", d,
                                   "--no-plot"])
        y = flat_yaml(os.path.join(d, "comparison.yaml"))
        points.append((lam, number(y["separation_rms"]), number(y["f_L_rms"])))
    shutil.rmtree(os.path.join(out, "time_scale"), ignore_errors=True)  # 13 directories of it
    spread = max(p[2] for p in points) - min(p[2] for p in points)
    if steady_compared and spread > 1e-6:
        sys.exit("time_scale_scan: the steady f_L rms moved by %g with lambda: b c is not all "
                 "that the steady profile depends on (%s)" % (spread, " ".join(in_time)))
    k = min(range(len(points)), key=lambda i: points[i][1])
    best = points[k][0]
    if 0 < k < len(points) - 1:
        (x0, y0, _), (x1, y1, _), (x2, y2, _) = points[k - 1:k + 2]
        u0, u1, u2 = (math.log(x) for x in (x0, x1, x2))
        den = (u0 - u1) * (u0 - u2) * (u1 - u2)
        a = (u2 * (y1 - y0) + u1 * (y0 - y2) + u0 * (y2 - y1)) / den
        bb = (u2 * u2 * (y0 - y1) + u1 * u1 * (y2 - y0) + u0 * u0 * (y1 - y2)) / den
        if a > 0:
            best = math.exp(-bb / (2 * a))
    at_edge = k in (0, len(points) - 1)
    return points, best, points[k][1], at_edge


def time_constant_ratio(comparison):
    """The theory's approach time over the DEM's, or "not determined" (comparison.yaml)."""
    text = comparison.get("separation_time_constant_ratio", "null")
    return "not determined" if text.startswith("null") else "%.2f" % number(text)


def number(text):
    return float(text.strip().strip("{}[]").split(",")[0])


def interval(text):
    a, b = text.strip().strip("[]").split(",")
    return float(a), float(b)


def provided(folder):
    """--set options for the values a calibration file provides (its `provides:` block)."""
    out, section = [], None
    with open(os.path.join(ROOT, "validation_data", folder, "run", "calibration.yaml")) as f:
        inside = False
        for line in f:
            if line.startswith("provides:"):
                inside = True
                continue
            if inside and not line.startswith(" "):
                break
            m = re.match(r"^  ([a-z_]+):\s*$", line)
            if inside and m:
                section = m.group(1)
                continue
            m = re.match(r"^    ([A-Za-z_0-9]+):\s*([^#\s]+)", line)
            if inside and m and section:
                out += ["--set", "%s.%s=%s" % (section, m.group(1), m.group(2))]
    return out


def calibration_intervals(folder):
    cal = flat_yaml(os.path.join("validation_data", folder, "run", "calibration.yaml"))
    # results: are indented; read them by hand
    vals = {}
    with open(os.path.join(ROOT, "validation_data", folder, "run", "calibration.yaml")) as f:
        for line in f:
            m = re.match(r"^\s+([a-z_0-9]+):\s*([^#]*)", line)
            if m:
                vals.setdefault(m.group(1), m.group(2).strip())
    m_n = interval(vals["neutral_mass_ci95"])
    c = interval(vals["drag_coefficient_ci95"])
    b, b_se = float(vals["b"]), float(vals["b_standard_error"])
    del cal
    return {
        "segregation.neutral_mass": m_n,
        "segregation.drag_coefficient": c,
        "diffusion.b": (b - 1.96 * b_se, b + 1.96 * b_se),
    }


def rheology_intervals():
    """95% intervals (1.96 standard errors of the fit) of the monodisperse sweep's mu_2, I_0."""
    vals = {}
    path = os.path.join(ROOT, "validation_data", "dem_rheology_mono", "run", "calibration.yaml")
    with open(path) as f:
        for line in f:
            m = re.match(r"^  ([A-Za-z_0-9]+):\s*([^#\s]+)", line)
            if m:
                vals.setdefault(m.group(1), float(m.group(2)) if re.match(
                    r"^[-+0-9.eE]+$", m.group(2)) else m.group(2))
    out = {}
    for key in ("mu_2", "I_0"):
        v, e = vals[key], vals[key + "_error"]
        out["rheology." + key] = (max(v - 1.96 * e, 1e-3), v + 1.96 * e)
    return out


# The rheology of cases/*_literature.yaml, for the variant with the calibrated segregation.
LITERATURE_RHEOLOGY = {"mu_s": "0.382", "mu_2": "0.643", "I_0": "0.279", "phi_max": "0.60",
                       "phi_slope": "0.31"}


def cell(y, key):
    return "%.3g" % number(y[key]) if key in y else "-"


# Scenes whose incline differs from the calibration's (25 deg) and whose intruders were also
# calibrated at the scene's incline: scene -> (intruder run folder, what it is).
OWN_INCLINE_CALIBRATIONS = {
    "fig2b_29deg": ("dem_intruders_r15_theta29", "m_N, c and b of intruders flowing at 29 deg"),
}


# Other published flux models set beside the force-based theory on every scene (docs/theory.md,
# "Other flux models"): name, label, the case's segregation and diffusion sections (starting
# values of the fit), the keys fitted, and whether the starting values are the literature's
# (then they are compared as they are, too). Where the steady profile depends on a ratio alone
# (S / D, C_s / b, A / b and B / b) the diffusivity is held and the segregation side fitted.
OTHER_MODELS = [
    ("percolation",
     "percolation flux of Fan et al. (2014) / Schlick et al. (2015), v_L = C_s d_S ln(r) gammadot "
     "(1 - f), with its own D = 0.042 gammadot d_mix^2",
     "model: percolation\n  percolation_coefficient: 0.26", "model: shear_scaled\n  b: 0.042",
     ["segregation.percolation_coefficient"], True),
    ("gray_thornton",
     "Gray & Thornton (2005), v_L = S (1 - f), with a constant D = 0.05 d_S sqrt(g d_S) (Gray & "
     "Chugunov 2006; the profile depends on S / D alone)",
     "model: gray_thornton\n  segregation_speed: 0.02", "model: constant\n  diffusivity: 0.05",
     ["segregation.segregation_speed"], False),
    ("gajjar_gray",
     "Gajjar & Gray (2014), v_L = S (1 - f)(1 - a (1 - f)), with the same constant D",
     "model: gajjar_gray\n  segregation_speed: 0.02\n  asymmetry: 0.5",
     "model: constant\n  diffusivity: 0.05",
     ["segregation.segregation_speed", "segregation.asymmetry"], False),
    ("two_term",
     "two-term form of Jones et al. (2018) / Duan et al. (2021), v_L = gammadot d_S (1 - f)(A + B "
     "(1 - f)), with D = 0.042 gammadot d_mix^2",
     "model: two_term\n  linear_coefficient: 0.05\n  quadratic_coefficient: 0.05",
     "model: shear_scaled\n  b: 0.042",
     ["segregation.linear_coefficient", "segregation.quadratic_coefficient"], False),
]


# The Fig. 2(a) scene's runs of the embedded engine that differ only in the seed.
FIG2A_SEEDS = ["validation_data/dem_mixture_fig2a/run", "validation_data/dem_mixture_fig2a_seed2/run",
               "validation_data/dem_mixture_fig2a_seed3/run"]


# Checks of the DEM reference itself: a second run of a scene that must agree with the first within
# the error bars (name, what differs, the first run, the second run). Each is compared by `segrheo
# compare RUN_A RUN_B` once the second run is finished (docs/validation/checks/<name>/).
REFERENCE_CHECKS = [
    ("box_20x20", "the paper's 20 x 20 d_S box against the 10 x 10 box of the reference",
     "validation_data/dem_mixture_fig2a/run", "validation_data/dem_mixture_fig2a_box20/run"),
    ("seed_2", "a second seed of the 10 x 10 box (the run-to-run scatter)",
     "validation_data/dem_mixture_fig2a/run", "validation_data/dem_mixture_fig2a_seed2/run"),
    ("lammps", "LAMMPS on the same grains and schedule against the embedded engine",
     "validation_data/dem_mixture_fig2a/run", "validation_data/lammps_mixture_fig2a/run"),
    # The second side a list: the engine's seeds taken together, errors with their run-to-run
    # scatter (docs/theory.md, RE1-RE3); the first run then carries that scatter too.
    ("lammps_vs_seeds", "LAMMPS against the embedded engine's seeds 1-3 taken together (errors "
     "with the run-to-run scatter)", "validation_data/lammps_mixture_fig2a/run", FIG2A_SEEDS),
    ("box_20x20_vs_seeds", "the 20 x 20 box against the 10 x 10 box's seeds 1-3 taken together",
     "validation_data/dem_mixture_fig2a_box20/run", FIG2A_SEEDS),
    # The steady profile bracketed from two starts (the method notes' other test of steadiness).
    ("fig3a_fT020_two_starts", "Fig. 3(a), f_T = 0.2: the pre-segregated start against the "
     "well-mixed start", "validation_data/dem_mixture_fig3a_fT020/run",
     "validation_data/dem_mixture_fig3a_fT020_presegregated/run"),
    ("ternary_two_starts", "the ternary mixture: the start with the small grains near the base "
     "against the well-mixed start", "validation_data/dem_mixture_ternary/run",
     "validation_data/dem_mixture_ternary_small_near_base/run"),
]


# Density segregation (docs/theory.md, "Density differences"): (name, what, DEM run, case). The
# case is compared as it is (its own inputs, no fit), then with the drag coefficient c fitted
# (the input carried over from the size calibration), each once the run is finished.
DENSITY_SCENES = [
    ("density_r1", "one size, R = rho_L/rho_S = 2, f_T = 0.5, 25 deg, 10 x 10 box",
     "validation_data/dem_mixture_density_r1/run", "cases/density_equal_size.yaml"),
]


# A prediction against several runs of its scene taken together (docs/theory.md, RE1-RE3): the
# DEM profile with error bars that carry the run-to-run scatter. (name, case, runs).
ENSEMBLE_COMPARISONS = [
    ("fig2a_seeds", "cases/fig2a_quadratic.yaml", FIG2A_SEEDS),
]


def ensemble_comparisons(segrheo, figures, include_unfinished, extra):
    """Each of ENSEMBLE_COMPARISONS: (name, case, runs, comparison or None)."""
    out = []
    for name, case, runs in ENSEMBLE_COMPARISONS:
        folder = os.path.join(figures, "ensembles", name)
        shutil.rmtree(os.path.join(ROOT, folder), ignore_errors=True)
        found = [finished(r, include_unfinished)[0] for r in runs]
        if None in found:
            out.append((name, case, [r for r, f in zip(runs, found) if f is None], None))
            continue
        run([segrheo, "compare", case] + found + ["--out", folder] + extra)
        out.append((name, case, found, flat_yaml(os.path.join(folder, "comparison.yaml"))))
    return out


# Mixtures of three species (docs/theory.md, "Mixtures of N species"): (name, what, DEM run, case[,
# --set arguments: the run's start]), compared species by species (the case's and the run's
# species have the same names), in time from the run's start.
SPECIES_SCENES = [
    ("ternary", "sizes 1 : 1.5 : 2 d_S in equal volumes, 25 deg, 10 x 10 box",
     "validation_data/dem_mixture_ternary/run", "cases/ternary_equal_volumes.yaml"),
    ("ternary_small_near_base", "the same mixture from the start with the small grains near the "
     "base", "validation_data/dem_mixture_ternary_small_near_base/run",
     "cases/ternary_equal_volumes.yaml",
     ["--set", "initial.composition=small_near_base", "--set", "solver.method=transient"]),
]


# The same three species with the multi-component Gray & Thornton flux, fitted beside the
# force-based pairs on every species scene.
GRAY_THORNTON_SPECIES_CASE = "cases/ternary_gray_thornton.yaml"


def fitted_parameters(path):
    """{key: (value, ci_low, ci_high, start, at_limit)} of a fit.yaml's parameters (keys quoted
    or not)."""
    out = {}
    pattern = re.compile(r'^  "?([^":]+)"?: \{value: ([^,]+), ci95: \[([^,]+), ([^\]]+)\], '
                         r'se: [^,]+, start: ([^,]+),.*at_limit: (true|false)')
    with open(os.path.join(ROOT, path)) as f:
        for line in f:
            m = pattern.match(line)
            if m:
                out[m.group(1)] = tuple(float(m.group(k)) for k in (2, 3, 4, 5)) + (
                    m.group(6) == "true",)
    return out


def species_scenes(segrheo, figures, include_unfinished, extra):
    """Each of SPECIES_SCENES: (name, what, run or None, case, comparison, force-based pair fit,
    Gray & Ancey pair fit), the last three None until the run is finished."""
    out = []
    for name, what, reference, case, *settings in SPECIES_SCENES:
        settings = settings[0] if settings else []  # the case's own start unless set
        folder = os.path.join(figures, "species", name)
        shutil.rmtree(os.path.join(ROOT, folder), ignore_errors=True)
        run_dir, _ = finished(reference, include_unfinished)
        if run_dir is None:
            out.append((name, what, reference, case, None, None, None))
            continue
        run([segrheo, "compare", case, run_dir, "--out", folder] + settings + extra)
        given = flat_yaml(os.path.join(folder, "comparison.yaml"))
        # Every pair's neutral mass fitted on every species' share: which pair the data ask to
        # change (the ternary case's 2-in-1.5 pair is the uncalibrated one).
        species = sum(1 for k in given if k.startswith("f_") and k.endswith("_rms")
                      and k not in ("f_L_rms",) and not k.startswith("f_L_"))
        def fit_every_pair(fit_case, key, sub):
            """fit.yaml of fit_case with `key` of every pair free, and its parameters."""
            fit_folder = os.path.join(folder, sub)
            free = ",".join("segregation.pairs[%d].%s" % (p, key)
                            for p in range(species * (species - 1) // 2))
            run([segrheo, "fit", fit_case, run_dir, "--out", fit_folder, "--free", free] +
                settings + extra)
            path = os.path.join(fit_folder, "fit.yaml")
            return (flat_yaml(path), fitted_parameters(path),
                    flat_yaml(os.path.join(fit_folder, "comparison.yaml")))

        fit = fit_every_pair(case, "neutral_mass", "fit_pairs")
        # The multi-component Gray & Thornton flux (Gray & Ancey 2011) beside it, each pair's
        # constant speed fitted the same way (the profile depends on S_ij / D alone).
        gt = fit_every_pair(GRAY_THORNTON_SPECIES_CASE, "segregation_speed", "gray_thornton")
        out.append((name, what, run_dir, case, given, fit, gt))
    return out


def density_scenes(segrheo, figures, include_unfinished, extra):
    """Each of DENSITY_SCENES: (name, what, run, case, comparison or None, fit comparison, c)."""
    out = []
    for name, what, reference, case in DENSITY_SCENES:
        folder = os.path.join(figures, "density", name)
        shutil.rmtree(os.path.join(ROOT, folder), ignore_errors=True)
        run_dir = reference if os.path.isdir(os.path.join(ROOT, reference)) else None
        if run_dir is None and include_unfinished and os.path.isdir(
                os.path.join(ROOT, reference + ".incomplete")):
            run_dir = reference + ".incomplete"
        if run_dir is None:
            out.append((name, what, reference, case, None, None, None))
            continue
        run([segrheo, "compare", case, run_dir, "--out", os.path.join(folder, "as_given")] + extra)
        fit_dir = os.path.join(folder, "fit_c")
        run([segrheo, "fit", case, run_dir, "--free", "segregation.drag_coefficient", "--out",
             fit_dir, "--set", "solver.method=steady"] + extra)
        fitted = open(os.path.join(ROOT, fit_dir, "fit.yaml")).read()
        c = re.search(r"segregation.drag_coefficient: \{value: ([^,]+), ci95: \[([^,]+), ([^\]]+)\]",
                      fitted)
        out.append((name, what, run_dir, case,
                    flat_yaml(os.path.join(folder, "as_given", "comparison.yaml")),
                    flat_yaml(os.path.join(fit_dir, "comparison.yaml")),
                    c.groups() if c else ("?", "?", "?")))
    return out


def finished(path, include_unfinished):
    """The run directory to read (path, or path.incomplete when allowed) and whether it is
    unfinished; (None, False) when there is none."""
    if os.path.isdir(os.path.join(ROOT, path)):
        return path, False
    if include_unfinished and os.path.isdir(os.path.join(ROOT, path + ".incomplete")):
        return path + ".incomplete", True
    return None, False


def reference_checks(segrheo, figures, include_unfinished, extra):
    """Each of REFERENCE_CHECKS whose runs are there: [(name, what, a, b, agreement or None,
    unfinished)]; b is one run or a list of runs taken together."""
    out = []
    for name, what, a, b in REFERENCE_CHECKS:
        folder = os.path.join(figures, "checks", name)
        shutil.rmtree(os.path.join(ROOT, folder), ignore_errors=True)
        runs = b if isinstance(b, list) else [b]
        second, unfinished = [], False
        for run_dir in runs:
            path, late = finished(run_dir, include_unfinished)
            second.append(path)
            unfinished = unfinished or late
        missing = [r for r, path in zip(runs, second) if path is None]
        if missing or not os.path.isdir(os.path.join(ROOT, a)):
            out.append((name, what, a, " ".join(missing or [a]), None, False))
            continue
        shown = " ".join(second)
        run([segrheo, "compare", a] + second + ["--out", folder] + extra)
        out.append((name, what, a, shown, flat_yaml(os.path.join(folder, "agreement.yaml")),
                    unfinished))
    return out


def model_case(segrheo, case, folder, name, segregation, diffusion):
    """The scene of `case` (its mixture, flow and rheology, calibrated values resolved) with
    another flux model's segregation and diffusion sections: written as folder/case.yaml,
    returned (relative to the checkout)."""
    tmp = os.path.join(folder, "resolved")
    shutil.rmtree(tmp, ignore_errors=True)
    run([segrheo, "run", case, "--out", tmp, "--no-plot"])
    with open(os.path.join(tmp, "case.resolved.yaml")) as f:
        text = f.read()
    shutil.rmtree(tmp, ignore_errors=True)
    block = lambda section: re.compile(r"^%s:\n(?:  .*\n)+" % section, re.M)
    text = block("segregation").sub("segregation:\n  %s\n" % segregation, text)
    text = block("diffusion").sub("diffusion:\n  %s\n" % diffusion, text)
    text = block("solver").sub("", text)
    text = block("output").sub("", text)
    text = re.sub(r"^# Resolved from .*\n", "# %s's scene with the %s flux model, written by "
                  "scripts/validation_report.py\n" % (case, name), text, flags=re.M)
    path = os.path.join(folder, "case.yaml")
    os.makedirs(folder, exist_ok=True)
    with open(path, "w") as f:
        f.write(text)
    return os.path.relpath(path, ROOT)  # relative, so no file names this machine's paths


def fitted_values(fit_yaml, keys):
    """(key, value, low, high, at_limit) of each fitted key in a fit.yaml."""
    text = open(fit_yaml).read()
    out = []
    for key in keys:
        m = re.search(re.escape(key) + r": \{value: ([^,]+), ci95: \[([^,]+), ([^\]]+)\].*"
                      r"at_limit: (true|false)", text)
        out.append((key, *(float(v.replace(".inf", "inf")) for v in m.groups()[:3]),
                    m.group(4) == "true") if m else (key, NAN, NAN, NAN, False))
    return out


NAN = float("nan")


def other_models(segrheo, case, reference, out, extra):
    """Each of OTHER_MODELS on the scene: compared at its literature values where it has them,
    and fitted; returns {name: (literature comparison or None, fit comparison, fitted values)}."""
    results = {}
    for name, _, segregation, diffusion, keys, literature in OTHER_MODELS:
        folder = os.path.join(out, name)
        path = model_case(segrheo, case, folder, name, segregation, diffusion)
        lit = None
        if literature:
            run([segrheo, "compare", path, reference, "--out", os.path.join(folder, "literature")] +
                extra)
            lit = flat_yaml(os.path.join(folder, "literature", "comparison.yaml"))
        run([segrheo, "fit", path, reference, "--free", ",".join(keys), "--out",
             os.path.join(folder, "fit")] + extra)
        results[name] = (lit, flat_yaml(os.path.join(folder, "fit", "comparison.yaml")),
                         fitted_values(os.path.join(ROOT, folder, "fit", "fit.yaml"), keys))
    return results


def models_overlay(out, scene, force_based_dirs):
    """One figure per scene with every model's f_L(y) over the DEM profile: the force-based
    theory (no fit, best k) and each of OTHER_MODELS fitted (gnuplot, from the files compare and
    fit wrote)."""
    folder = os.path.join(out, "models")
    os.makedirs(os.path.join(ROOT, folder), exist_ok=True)
    curves = [(os.path.relpath(os.path.join(ROOT, d, "prediction.csv"), os.path.join(ROOT, folder)),
               label) for d, label in force_based_dirs]
    names = {"percolation": "percolation (Fan et al.)", "gray_thornton": "Gray & Thornton",
             "gajjar_gray": "Gajjar & Gray", "two_term": "two-term (Jones et al.)"}
    for name, *_ in OTHER_MODELS:
        curves.append((os.path.join("..", name, "fit", "prediction.csv"),
                       names.get(name, name) + ", fitted"))
    reference = os.path.relpath(os.path.join(ROOT, force_based_dirs[0][0], "comparison.csv"),
                                os.path.join(ROOT, folder))
    colours = ["#1f5fa8", "#6baed6", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"]
    plots = ["'%s' using 2:1 with lines lw 2 lc rgb '%s' title '%s' noenhanced" %
             (path, colours[i % 6], label)
             for i, (path, label) in enumerate(curves)]
    plots.append("'%s' using 2:1:(column(3) == column(3) ? 1.96*column(3) : 0) with xerrorbars "
                 "pt 7 ps 0.6 lc rgb '#c03020' title 'DEM (95%%)' noenhanced" % reference)
    script = "\n".join([
        "# written by scripts/validation_report.py: every flux model on %s" % scene,
        "set terminal pngcairo size 640,720 enhanced font 'Sans,11'",
        "set datafile separator ','", "set datafile commentschars '#'",
        "set datafile missing 'nan'", "set key bottom right", "set grid",
        "set ylabel 'y / d_S'", "set xlabel 'f_L (large-grain volume fraction)'",
        "set xrange [0:1]", "set yrange [0:*]",
        "set title '%s: flux models against the DEM' noenhanced" % scene,
        "set output 'f_L.png'", "plot " + ", ".join(plots), "unset output", ""])
    with open(os.path.join(ROOT, folder, "plot.gp"), "w") as f:
        f.write(script)
    p = subprocess.run(["gnuplot", "plot.gp"], cwd=os.path.join(ROOT, folder),
                       capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit("gnuplot failed in %s:\n%s" % (folder, p.stderr))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--segrheo", default=os.path.join(ROOT, "build", "apps", "segrheo"))
    ap.add_argument("--out", default=os.path.join(ROOT, "docs"))
    ap.add_argument("--include-unfinished", action="store_true",
                    help="also scenes whose DEM run is not finished (REFERENCE.incomplete)")
    ap.add_argument("--steady-from", help="passed to compare and fit (to look at a run that "
                    "is not finished; the report then says so)")
    args = ap.parse_args()
    extra = ["--steady-from", args.steady_from] if args.steady_from else []
    figures = os.path.join(args.out, "validation")
    rows, sections = [], []
    for scene, reference, case, intruders, transient in SCENES:
        if not os.path.isdir(os.path.join(ROOT, reference)):
            if not (args.include_unfinished and
                    os.path.isdir(os.path.join(ROOT, reference + ".incomplete"))):
                print("skipped %s: no finished run %s" % (scene, reference))
                continue
        out = os.path.join(figures, scene)
        # Generated whole each time: segrheo replaces only output directories of its own.
        shutil.rmtree(out, ignore_errors=True)
        vary = []
        for key, (lo, hi) in calibration_intervals(intruders).items():
            vary += ["--vary", "%s=%.10g:%.10g" % (key, lo, hi)]
        cases = {"calibrated": "cases/%s.yaml" % case, "literature": "cases/%s_literature.yaml" % case}
        run([args.segrheo, "compare", cases["calibrated"], reference, "--out",
             os.path.join(out, "calibrated")] + vary + extra)
        run([args.segrheo, "fit", cases["calibrated"], reference, "--free", "segregation.k",
             "--out", os.path.join(out, "fit_k")] + extra)
        run([args.segrheo, "compare", cases["literature"], reference, "--out",
             os.path.join(out, "literature")] + extra)
        # What moves the no-fit prediction: each calibrated input at the ends of its 95%
        # interval, the literature's rheology with the calibrated segregation, the layer height
        # of the DEM's surface, and the fits of A alone (through b) and of k with it.
        variants = []
        for key, (lo, hi) in calibration_intervals(intruders).items():
            for v in (lo, hi):
                variants.append(("%s = %.4g" % (key, v), ["--set", "%s=%.10g" % (key, v)]))
        literature_rheology = []
        for key in ("mu_s", "mu_2", "I_0", "phi_max", "phi_slope"):
            literature_rheology += ["--set", "rheology.%s=%s" % (key, LITERATURE_RHEOLOGY[key])]
        variants.append(("literature mu(I), phi(I) (Jop et al. 2006; da Cruz et al. 2005)",
                         literature_rheology))
        for key, (lo, hi) in rheology_intervals().items():
            for v in (lo, hi):
                variants.append(("%s = %.4g (95%% end, the other rheology fixed)" % (key, v),
                                 ["--set", "%s=%.10g" % (key, v)]))
        variants.append(("layer height from the DEM surface", ["--height-from", "reference"]))
        # The other mixture mean diameter in I (the velocity's remedy the rheology literature
        # leaves open: Tripathi & Khakhar 2011 do not say which mean they took).
        variants.append(("rheology.mean_diameter = sauter (1/(f/d_L + (1-f)/d_S) in I)",
                         ["--set", "rheology.mean_diameter=sauter"]))
        # The mixture's own diffusivity (SA3), where the run recorded the species' displacements.
        own = flat_yaml(os.path.join(out, "calibrated", "comparison.yaml")).get("dem_diffusivity")
        m = re.search(r"b_mix: \[([^,]+),", own or "")
        if m:
            variants.append(("diffusion.b = %.4g, the mixture's own b_mix (SA3)" % float(m.group(1)),
                             ["--set", "diffusion.b=%s" % m.group(1)]))
        # The intruders calibrated at the scene's own incline, where such a run exists (the
        # theory carries the incline into A through cot(theta) and phi alone: Eq. 7).
        # Both: every input of that run, and the paper's assumption (m_N independent of the
        # incline, after van der Vaart et al. 2015; c and phi carry it): m_N of 25 deg, the rest
        # of the scene's incline.
        own_incline = OWN_INCLINE_CALIBRATIONS.get(scene)
        if own_incline and os.path.isdir(os.path.join(ROOT, "validation_data", own_incline[0], "run")):
            values = provided(own_incline[0])
            pairs = list(zip(values[0::2], values[1::2]))
            variants.append(("%s (validation_data/%s): %s" % (
                own_incline[1], own_incline[0],
                ", ".join(v.split(".", 1)[1] for _, v in pairs)), values))
            kept = [x for pair in pairs if "neutral_mass" not in pair[1] for x in pair]
            variants.append(("c and b of %s, m_N of 25 deg (the paper's assumption): %s" % (
                own_incline[0], ", ".join(v.split(".", 1)[1] for v in kept[1::2])), kept))
        sensitivity = []
        for label, opts in variants:
            d = os.path.join(out, "variants", re.sub(r"[^A-Za-z0-9_.=-]+", "_", label)[:60])
            run([args.segrheo, "compare", cases["calibrated"], reference, "--out", d,
                 "--no-plot"] + opts + extra)
            sensitivity.append((label, flat_yaml(os.path.join(d, "comparison.yaml"))))
        for label, free, on in (("fit of A alone (diffusion.b free)", "diffusion.b", "f_L"),
                                ("fit of k and A (segregation.k, diffusion.b free)",
                                 "segregation.k,diffusion.b", "f_L"),
                                ("fit of rheology.I_0 to f_L and u", "rheology.I_0", "f_L,u"),
                                ("fit of rheology.mu_2 to f_L and u", "rheology.mu_2", "f_L,u")):
            d = os.path.join(out, "variants", free.replace(",", "_"))
            run([args.segrheo, "fit", cases["calibrated"], reference, "--free", free, "--on", on,
                 "--out", d, "--no-plot"] + extra)
            fitted = open(os.path.join(d, "fit.yaml")).read()
            for key in free.split(","):
                m = re.search(re.escape(key) + r": \{value: ([^,]+), ci95: \[([^,]+), ([^\]]+)\]",
                              fitted)
                if m:
                    label += "; %s = %.3g [%.3g, %.3g]" % (key, float(m.group(1)),
                                                            float(m.group(2)), float(m.group(3)))
            sensitivity.append((label, flat_yaml(os.path.join(d, "comparison.yaml"))))
        transient_result = None
        if transient:
            # The same inputs as (a) in time, against the DEM's separation in time.
            d = os.path.join(out, "transient")
            if transient == IN_TIME:
                label = "cases/%s.yaml --set solver.method=transient" % case
                in_time = ["compare", "cases/%s.yaml" % case, reference, "--set",
                           "solver.method=transient"] + extra
            else:
                label = "cases/%s.yaml" % transient
                in_time = (["compare", label, reference] + provided(intruders) +
                           provided("dem_rheology_mono") + extra)
            run([args.segrheo] + in_time + ["--out", d])
            transient_result = (label, flat_yaml(os.path.join(d, "comparison.yaml")),
                                time_scale_scan(args.segrheo, in_time, intruders, out,
                                                transient == IN_TIME))
        # The other published fluxes on the same scene, each with its free parameters fitted.
        models = other_models(args.segrheo, cases["calibrated"], reference, out, extra)
        models_overlay(out, scene, [(os.path.join(out, "calibrated"), "force-based, no fit"),
                                    (os.path.join(out, "fit_k"), "force-based, best k")])
        cal = flat_yaml(os.path.join(out, "calibrated", "comparison.yaml"))
        lit = flat_yaml(os.path.join(out, "literature", "comparison.yaml"))
        fit = flat_yaml(os.path.join(out, "fit_k", "comparison.yaml"))
        fit_y = open(os.path.join(out, "fit_k", "fit.yaml")).read()
        k = re.search(r"segregation.k: \{value: ([^,]+), ci95: \[([^,]+), ([^\]]+)\]", fit_y)
        rows.append((scene, cal, fit, lit, k.groups() if k else ("?", "?", "?"), models))
        sections.append((scene, reference, case, cal, fit, lit, k, sensitivity, transient_result))
    checks = reference_checks(args.segrheo, figures, args.include_unfinished, extra)
    density = density_scenes(args.segrheo, figures, args.include_unfinished, extra)
    species = species_scenes(args.segrheo, figures, args.include_unfinished, extra)
    ensembles = ensemble_comparisons(args.segrheo, figures, args.include_unfinished, extra)
    write_markdown(args.out, rows, sections, checks, density, species, ensembles)
    relative_fitted_cases(figures)


def relative_fitted_cases(figures):
    """The fitted cases name their output directory absolutely (as segrheo writes resolved
    cases); in the committed report it is made relative to each file's folder, which is how a
    case file's paths are read, so that they hold no path of this machine."""
    for folder, _, files in os.walk(figures):
        if "fitted_case.yaml" not in files:
            continue
        path = os.path.join(folder, "fitted_case.yaml")
        with open(path) as f:
            text = f.read()
        def relative(m):
            return '%sdirectory: "%s"' % (m.group(1), os.path.relpath(m.group(2), folder))
        text = re.sub(r'^(\s*)directory: "(/[^"]*)"', relative, text, flags=re.M)
        with open(path, "w") as f:
            f.write(text)


def write_markdown(out, rows, sections, checks=(), density=(), species=(), ensembles=()):
    md = ["# Validation: the theory against the project's own DEM of the mixture",
          "",
          "Generated by `scripts/validation_report.py` from the committed data of",
          "validation_data/ (no DEM is rerun); edit the script, not this file.",
          "Units: y in d_S, u in sqrt(g d_S). rms over the DEM bins inside the layer (0.5 d_S bins,",
          "standard errors over 100-time-unit blocks of the steady part of the run, widened",
          "where longer blocks scatter more: docs/theory.md, SA4).",
          "",
          "| scene | (a) own calibration, no fit: f_L rms | f_L rms without y < 1 | u rms | f_L bins in band | (b) best k: value [95%] | f_L rms | (c) paper's values: f_L rms | u rms |",
          "|---|---|---|---|---|---|---|---|---|"]
    for scene, cal, fit, lit, k, _ in rows:
        md.append("| %s | %.3f | %.3f | %.3f | %.0f%% | %.3g [%.3g, %.3g] | %.3f | %.3f | %.3f |" % (
            scene, number(cal["f_L_rms"]), number(cal["f_L_rms_above_base_layer"]),
            number(cal["u_rms"]), 100 * number(cal.get("f_L_in_band_share", "nan")),
            float(k[0]), float(k[1]), float(k[2]), number(fit["f_L_rms"]),
            number(lit["f_L_rms"]), number(lit["u_rms"])))
    md += ["",
           "**Flux models side by side** (f_L rms against the same DEM profile): the force-based",
           "theory with the project's calibration, with no fit and with its best k, beside the",
           "other published fluxes, each on the scene's calibrated rheology with its free",
           "parameters fitted by `segrheo fit` (`docs/validation/<scene>/<model>/`; the figure",
           "of every model on a scene: `docs/validation/<scene>/models/f_L.png`):",
           ""] + ["- `%s`: %s%s." % (name, label, "; also at its literature values" if lit else "")
                  for name, label, _, _, _, lit in OTHER_MODELS] + [
           "",
           "| scene | force-based, no fit | force-based, best k | percolation, C_s = 0.26 | percolation, best C_s | Gray & Thornton, best S | Gajjar & Gray, best S, a | two-term, best A, B |",
           "|---|---|---|---|---|---|---|---|"]

    def fitted(result):
        _, fit_cmp, values = result
        return "%.3f (%s)" % (number(fit_cmp["f_L_rms"]), ", ".join(
            ("%.3g, at its limit" % v[1]) if v[4] else ("%.3g [%.3g, %.3g]" % v[1:4])
            for v in values))

    for scene, cal, fit, lit, k, models in rows:
        md.append("| %s | %.3f | %.3f | %.3f | %s | %s | %s | %s |" % (
            scene, number(cal["f_L_rms"]), number(fit["f_L_rms"]),
            number(models["percolation"][0]["f_L_rms"]), fitted(models["percolation"]),
            fitted(models["gray_thornton"]), fitted(models["gajjar_gray"]),
            fitted(models["two_term"])))
    md += ["", "Values in brackets: the fitted parameters with their 95% intervals (S in sqrt(g d_S),",
           "a, A, B and C_s dimensionless); \"at its limit\": the fit ran into the edge of the",
           "parameter's range (a < 1, a >= 0, A + B > 0), so that model's best lies outside it;",
           "\"[-inf, inf]\": the two parameters are not separately determined by the profile."]
    # In time: the separation's approach to its plateau (SA1) fitted to the DEM and to the
    # prediction from a well-mixed start over the same times.
    timed = [(scene, transient) for scene, _, _, _, _, _, _, _, transient in sections if transient
             and "separation_approach_reference" in transient[1]]
    if timed:
        md += ["",
               "**In time** (each scene's case from a well-mixed start, (a)'s inputs, against the",
               "DEM's y_L - y_S of every window): the approach to the plateau, s_inf - (s_inf - s_0)",
               "exp(-t/T), fitted to both over the DEM's times (docs/theory.md, SA1; T in",
               "sqrt(d_S/g), s_inf in d_S; the DEM's errors with SA5). A ratio above 1: the theory",
               "segregates slower than the particles.",
               "",
               "The last two columns: b times lambda and c over lambda (b c, and with it the",
               "steady profile, unchanged: the steady f_L rms stays the same at every lambda), the lambda",
               "of the smallest separation rms over lambda = %s, and that rms: the time"
               % ", ".join("%g" % v for v in TIME_SCALES),
               "scale the particles ask for, apart from where the separation ends.",
               "",
               "| scene | separation rms | DEM: T | theory: T | T theory / DEM | DEM: s_inf | theory: s_inf | best lambda | its rms |",
               "|---|---|---|---|---|---|---|---|---|"]
        for scene, (label, y, scan) in timed:
            ref = flat_braces(y["separation_approach_reference"])
            pred = flat_braces(y["separation_approach_prediction"])
            _, best, best_rms, at_edge = scan
            md.append("| %s | %.2f | %.0f +- %.0f | %.0f | %s | %.2f +- %.2f | %.2f | %s | %.2f |" % (
                scene, number(y["separation_rms"]), float(ref["time_constant"]),
                float(ref["time_constant_se"]), float(pred["time_constant"]),
                time_constant_ratio(y), float(ref["s_inf"]), float(ref["s_inf_se"]),
                float(pred["s_inf"]), ("%.2f" % best) + (" (at the scan's end)" if at_edge else ""),
                best_rms))
    md.append("")
    for scene, reference, case, cal, fit, lit, k, sensitivity, transient in sections:
        md += ["## %s" % scene, "",
               "DEM reference: `%s` (%s). Steady: %s; %s." % (
                   reference, cal.get("reference_averaging", "").strip('"'),
                   cal.get("steady_shown", "?"), cal.get("plateau_fit", "").split("#")[0]),
               "",
               ("The mixture's own diffusivity (SA3): %s; the intruder run's b: see its "
                "calibration." % cal["dem_diffusivity"].split("#")[0].strip()
                if "dem_diffusivity" in cal else
                "The mixture's own diffusivity (SA3): not recorded by this run (its windows carry "
                "no displacements)."),
               "",
               "| | f_L | u |", "|---|---|---|",
               "| (a) own calibration | ![](validation/%s/calibrated/f_L.png) | ![](validation/%s/calibrated/u.png) |" % (scene, scene),
               "| (b) best k | ![](validation/%s/fit_k/f_L.png) | ![](validation/%s/fit_k/u.png) |" % (scene, scene),
               "| (c) paper's values | ![](validation/%s/literature/f_L.png) | ![](validation/%s/literature/u.png) |" % (scene, scene),
               "| (d) percolation flux, best C_s | ![](validation/%s/percolation/fit/f_L.png) | ![](validation/%s/percolation/fit/u.png) |" % (scene, scene),
               "| (e) every flux model | ![](validation/%s/models/f_L.png) | |" % scene,
               "",
               "What moves the no-fit prediction (one change at a time from (a)):",
               "",
               "| change | A | f_0L | f_L rms | f_L rms without y < 1 | u rms | phi rms |",
               "|---|---|---|---|---|---|---|",
               "| none: (a) | %s | %s | %.3f | %.3f | %.3f | %s |" % (
                   cell(cal, "prediction_A"), cell(cal, "prediction_f_0L"),
                   number(cal["f_L_rms"]), number(cal["f_L_rms_above_base_layer"]),
                   number(cal["u_rms"]), cell(cal, "phi_rms"))]
        for label, y in sensitivity:
            md.append("| %s | %s | %s | %.3f | %.3f | %.3f | %s |" % (
                label, cell(y, "prediction_A"), cell(y, "prediction_f_0L"), number(y["f_L_rms"]),
                number(y["f_L_rms_above_base_layer"]), number(y["u_rms"]), cell(y, "phi_rms")))
        if transient:
            md += ["",
                   "In time, from a well-mixed start: `%s` with (a)'s inputs against "
                   "the DEM's centre-of-mass separation y_L - y_S of every window: rms %.2f d_S; "
                   "approach time constant T of the theory over the DEM's: %s."
                   % (transient[0], number(transient[1]["separation_rms"]),
                      time_constant_ratio(transient[1])),
                   "",
                   "![](validation/%s/transient/separation.png)" % scene]
        md += ["",
               "Commands (from the checkout, after the README's build):",
               "",
               "    segrheo compare cases/%s.yaml %s --vary ... (the calibration's intervals)" % (case, reference),
               "    segrheo fit cases/%s.yaml %s --free segregation.k" % (case, reference),
               "    segrheo compare cases/%s_literature.yaml %s" % (case, reference),
               ""]
    md += ["## Checks of the DEM reference", "",
           "A second run of a scene that must agree with the reference run within the error bars",
           "(`segrheo compare RUN_A RUN_B`: b - a per common bin with the combined standard error;",
           "within 95%: the share of bins that agree within 1.96 combined errors, about 0.95 for",
           "runs that agree).", "",
           "| check | what differs | f_L rms | f_L chi2 per bin | f_L within 95% | u rms | u within 95% |",
           "|---|---|---|---|---|---|---|"]
    for name, what, a, b, agreement, unfinished in checks:
        if agreement is None:
            md.append("| %s | %s | queued: `%s` not finished | | | | |" % (name, what, b))
            continue
        md.append("| %s | %s%s | %.3f | %.2f | %.0f%% | %.3f | %.0f%% |" % (
            name, what, " (**unfinished run**)" if unfinished else "",
            number(agreement["f_L_rms"]), number(agreement.get("f_L_chi2_per_point", "nan")),
            100 * number(agreement.get("f_L_within_95", "nan")), number(agreement.get("u_rms", "nan")),
            100 * number(agreement.get("u_within_95", "nan"))))
    md += [""] + ["![](validation/checks/%s/f_L.png)" % name
                  for name, _, _, _, agreement, _ in checks if agreement is not None] + [""]
    md += ["**The prediction against several runs taken together** (`segrheo compare CASE RUN1 RUN2",
           "...`: their mean per bin, the errors with the run-to-run scatter, RE1-RE3; chi2 per bin",
           "and the share of bins within 1.96 errors are then meaningful for the theory too):", "",
           "| scene | case | runs | f_L rms | f_L chi2 per bin | u rms | run scatter (kappa^2 of f_L, u) |",
           "|---|---|---|---|---|---|---|"]
    for name, case, runs, c in ensembles:
        if c is None:
            md.append("| %s | `%s` | queued: `%s` not finished | | | | |" % (name, case, " ".join(runs)))
            continue
        scatter = c.get("run_scatter", "")
        kf = re.search(r"f_L_kappa2: ([^,}]+)", scatter)
        ku = re.search(r"u_kappa2: ([^,}]+)", scatter)
        md.append("| %s | `%s` | %d | %.3f | %s | %.3f | %s, %s |" % (
            name, case, len(runs), number(c["f_L_rms"]), cell(c, "f_L_chi2_per_point"),
            number(c.get("u_rms", "nan")), kf.group(1) if kf else "-", ku.group(1) if ku else "-"))
    md += [""] + ["![](validation/ensembles/%s/f_L.png)" % name
                  for name, _, _, c in ensembles if c is not None] + [""]
    md += ["## Density segregation", "",
           "Grains of one size that differ in density (docs/theory.md, \"Density differences\"):",
           "the case's own inputs (m_N = 1 exactly, linear alpha, the project's b and mu(I), c",
           "carried over from the r = 1.5 intruder calibration), then with c fitted.", "",
           "| scene | f_L rms, as given | u rms | separation rms in time (d_S) | best c [95%] | f_L rms |",
           "|---|---|---|---|---|---|"]
    for name, what, reference, case, given, fit, c in density:
        if given is None:
            md.append("| %s (%s) | queued: `%s` not finished | | | | |" % (name, what, reference))
            continue
        md.append("| %s (%s)%s | %.3f | %.3f | %s | %.3g [%.3g, %.3g] | %.3f |" % (
            name, what, " (**unfinished run**)" if reference.endswith(".incomplete") else "",
            number(given["f_L_rms"]), number(given.get("u_rms", "nan")),
            "%.2f" % number(given["separation_rms"]) if "separation_rms" in given else "-",
            float(c[0]), float(c[1]), float(c[2]), number(fit["f_L_rms"])))
    md += [""] + ["![](validation/density/%s/as_given/f_L.png) ![](validation/density/%s/fit_c/f_L.png)"
                  % (name, name) for name, _, _, _, given, _, _ in density if given is not None] + [""]
    md += ["## Three species", "",
           "The continuum's mixture of N species (each pair exchanging by the binary force-based",
           "flux of its own size ratio) against a DEM run of the same three species, species by",
           "species (`segrheo compare CASE RUN`, matched by name); the case's own inputs, no fit;",
           "then every pair's neutral mass fitted on the shares of every species (`segrheo fit",
           "--free segregation.pairs[i].neutral_mass,...`: the value, its 95% interval and the",
           "case's); last, the multi-component Gray & Thornton flux of Gray & Ancey (2011,",
           "`%s`) with each pair's constant speed S_ij fitted the same way." % GRAY_THORNTON_SPECIES_CASE,
           "",
           "| scene | f_L rms (largest) | per species f rms | u rms | pairs' m_N fitted [95%] (case) "
           "| per species f rms fitted | Gray & Ancey: S_ij fitted [95%] | its per species f rms |",
           "|---|---|---|---|---|---|---|---|"]
    for name, what, reference, case, c, fit, gt in species:
        if c is None:
            md.append("| %s (%s) | queued: `%s` not finished | | | | | | |" % (name, what, reference))
            continue
        def per_species(cmp):
            """'name rms, ...' of a comparison.yaml's species (f_<name>_rms but f_L's)."""
            return ", ".join("%s %.3f" % (k[2:-4], number(v)) for k, v in cmp.items()
                             if k.startswith("f_") and k.endswith("_rms") and k != "f_L_rms"
                             and not k.startswith("f_L_"))
        per = per_species(c)
        pair = lambda key: int(re.search(r"\[(\d+)\]", key).group(1))
        fitted = "; ".join(("%d: %.2f, at its limit (%.3f)" % (pair(key), v, start)) if limit else
                           ("%d: %.2f [%.2f, %.2f] (%.3f)" % (pair(key), v, lo, hi, start))
                           for key, (v, lo, hi, start, limit) in sorted(fit[1].items()))

        gt_speeds = "; ".join(("%d: %.3g, at its limit" % (pair(key), v)) if limit else
                              ("%d: %.3g [%.3g, %.3g]" % (pair(key), v, lo, hi))
                              for key, (v, lo, hi, start, limit) in sorted(gt[1].items()))

        md.append("| %s (%s)%s | %.3f | %s | %.3f | %s | %s | %s | %s |" % (
            name, what, " (**unfinished run**)" if reference.endswith(".incomplete") else "",
            number(c["f_L_rms"]), per, number(c.get("u_rms", "nan")), fitted,
            per_species(fit[2]) or "-", gt_speeds, per_species(gt[2]) or "-"))
    md += [""] + ["![](validation/species/%s/f_species.png) "
                  "![](validation/species/%s/fit_pairs/f_species.png) "
                  "![](validation/species/%s/gray_thornton/f_species.png)"
                  % (name, name, name) for name, _, _, _, c, _, _ in species if c is not None]
    if any(c is not None for _, _, _, _, c, _, _ in species):
        md += ["", "Left to right: the case as given, every pair's m_N fitted, Gray & Ancey with "
               "every S_ij fitted; each species' share, prediction as a line, DEM with its 95% "
               "interval. Pairs numbered as in the case's `segregation.pairs`; \"at its limit\": "
               "the fit ran into the edge of the parameter's range (S_ij >= 0; m_N > m_L, the rising "
               "species' own mass).", ""]
    else:
        md += [""]
    discussion = os.path.join(ROOT, "docs", "validation_discussion.md")
    if os.path.exists(discussion):
        md += [open(discussion).read().rstrip(), ""]
    with open(os.path.join(out, "validation.md"), "w") as f:
        f.write("\n".join(md) + "\n")
    print("wrote", os.path.join(out, "validation.md"))


if __name__ == "__main__":
    main()
