#!/usr/bin/python3
"""The paper's Fig. 2(a) from Python: the prediction of cases/fig2a_quadratic.yaml (the
project's own calibration, no fitting) against the DEM mixture reference, f_L(y) and u(y).

    PYTHONPATH=build/python /usr/bin/python3 docs/python_example.py [--out FILE.png]

Needs the module (built with pybind11-dev) and Debian's python3-numpy and python3-matplotlib.
Units: y in d_S, u in sqrt(g d_S), f_L dimensionless.
"""
import argparse
import os

import matplotlib

matplotlib.use(os.environ.get("MPLBACKEND", "Agg"))
import matplotlib.pyplot as plt  # noqa: E402

import segrheo  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--out", default=os.path.join(ROOT, "docs", "python_example.png"))
args = parser.parse_args()

case = segrheo.load_case(os.path.join(ROOT, "cases", "fig2a_quadratic.yaml"))
prediction = segrheo.solve(case)
p = prediction["profile"]

# The DEM reference, averaged once steady, with its standard errors (as `segrheo compare`).
reference = os.path.join(ROOT, "validation_data", "dem_mixture_fig2a", "run")
comparison = segrheo.compare(case, reference)
bins = comparison["bins"]

# The same scene with the paper's k and a 20% larger m_N, to show what with_values() does.
heavier = segrheo.solve(case.with_values(
    {"segregation.neutral_mass": 1.2 * case.value("segregation.neutral_mass")}))

fig, (ax_f, ax_u) = plt.subplots(1, 2, figsize=(9, 5), sharey=True)
ax_f.errorbar(bins["f_L_ref"], bins["y"], xerr=1.96 * bins["f_L_se"], fmt="o", ms=3,
              label="DEM mixture (95%)")
ax_f.plot(p["f_L"], p["y"], lw=2,
          label="theory, no fit (rms %.3f)" % comparison["f_L"]["rms"])
ax_f.plot(heavier["profile"]["f_L"], heavier["profile"]["y"], "--", lw=1.5,
          label="theory, m_N x 1.2")
ax_f.set_xlabel("f_L (large-grain volume fraction)")
ax_f.set_ylabel("y / d_S")
ax_f.set_xlim(0, 1)
ax_f.legend(loc="upper left", fontsize=8)
ax_u.errorbar(bins["u_ref"], bins["y"], xerr=1.96 * bins["u_se"], fmt="o", ms=3,
              label="DEM mixture (95%)")
ax_u.plot(p["u"], p["y"], lw=2, label="theory (rms %.2f)" % comparison["u"]["rms"])
ax_u.set_xlabel("u / sqrt(g d_S)")
ax_u.legend(loc="upper left", fontsize=8)
fig.suptitle("Fig. 2(a): r = 1.5, f_T = 0.5, 25 deg (segrheo %s)" % segrheo.__version__)
fig.tight_layout()
fig.savefig(args.out, dpi=110)
print("f_0L = %.4f, f_L rms %.4f against the DEM; wrote %s"
      % (prediction["summary"]["f_0L"], comparison["f_L"]["rms"], args.out))
