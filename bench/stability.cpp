// Stability study on the Fig. 2(a) case.
//
// (a) Explicit SSP-RK2 (segrheo::run_ssp_rk2, default sg_logmean fluxes, quasi-steady momentum,
//     uniform grid) from the well-mixed start, for cells N and steps dt around the diffusive
//     estimate: each run lasts 200 time units and at least 2000 steps, or until blow-up, and is
//     classified stable (0 <= f <= 1 to 1e-6 at every step), out_of_bounds (f left [0, 1] by more
//     than 1e-6 without blowing up) or unstable (run_ssp_rk2's blew_up: non-finite or |f| > 10).
//     The two transitions are then located by bisection in dt and compared with
//       dt_D  = min dy^2 / (2 D),  dt_A = min dy / |v_L|   (D, v_L of the steady state at the cell
//               centres, from the IDA steady state on the same grid), and
//       dt_eig = the largest dt with |1 + z + z^2/2| <= 1 for z = dt lambda, lambda every nonzero
//               eigenvalue of the Jacobian of f' = -div J(f) (by central differences), at the
//               steady state and at the well-mixed start.
// (b) Every face-flux scheme with IDA from the well-mixed start to the steady state, for N from 8
//     to 400 and nine diffusivity constants b (smaller b: sharper layer, higher cell Peclet
//     number); classified bounded, oscillating (non-monotone steady profile), out_of_bounds,
//     not_steady or ida_failure, with the max cell Peclet number of the steady state.
//
//   bench_stability [--out-dir DIR] [--only explicit|schemes] [--quick]
// --quick: fewer N and b (a smoke test), written by default into a temporary directory.
#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "bench_common.hpp"
#include "segrheo/dae/explicit_stepper.hpp"
#include "segrheo/dae/segregation_dae.hpp"
#include "segrheo/errors.hpp"
#include "segrheo/fv/face_flux.hpp"
#include "segrheo/fv/grid.hpp"
#include "segrheo/study/case_runner.hpp"

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kBoundSlack = 1e-6;  // explicit runs: f outside [-1e-6, 1 + 1e-6] is a failure

// ------------------------------------------------------------------ (a) explicit SSP-RK2
constexpr double kExplicitTime = 200.0;  // sqrt(d_S/g)
constexpr long kExplicitMinSteps = 2000;

enum class ExplicitStatus { stable, out_of_bounds, unstable };

const char* name(ExplicitStatus s) {
  switch (s) {
    case ExplicitStatus::stable:
      return "stable";
    case ExplicitStatus::out_of_bounds:
      return "out_of_bounds";
    case ExplicitStatus::unstable:
      return "unstable";
  }
  return "?";
}

struct ExplicitResult {
  double dt = 0.0;
  long steps_planned = 0;
  segrheo::ExplicitRun run;
  ExplicitStatus status = ExplicitStatus::stable;
};

ExplicitResult run_explicit(const segrheo::SegregationDae& dae, const std::vector<double>& f0,
                            double dt) {
  ExplicitResult r;
  r.dt = dt;
  r.steps_planned =
      std::max(kExplicitMinSteps, static_cast<long>(std::ceil(kExplicitTime / dt - 1e-9)));
  r.run = segrheo::run_ssp_rk2(dae, f0, 0.0, dt, r.steps_planned);
  if (r.run.blew_up)
    r.status = ExplicitStatus::unstable;
  else if (r.run.f_min < -kBoundSlack || r.run.f_max > 1.0 + kBoundSlack)
    r.status = ExplicitStatus::out_of_bounds;
  return r;
}

// Jacobian of f' = R(f) by central differences (one-sided next to f = 0 or 1).
Eigen::MatrixXd jacobian(const segrheo::SegregationDae& dae, const std::vector<double>& f) {
  const int n = static_cast<int>(f.size());
  Eigen::MatrixXd j(n, n);
  for (int k = 0; k < n; ++k) {
    const double h = 1e-7;
    std::vector<double> lo = f, hi = f;
    double span = 2.0 * h;
    const auto uk = static_cast<std::size_t>(k);
    if (f[uk] + h > 1.0) {
      lo[uk] -= 2.0 * h;
    } else if (f[uk] - h < 0.0) {
      hi[uk] += 2.0 * h;
    } else {
      lo[uk] -= h;
      hi[uk] += h;
    }
    const auto r_lo = dae.composition_rate(0.0, lo);
    const auto r_hi = dae.composition_rate(0.0, hi);
    for (int i = 0; i < n; ++i) {
      const auto ui = static_cast<std::size_t>(i);
      j(i, k) = (r_hi[ui] - r_lo[ui]) / span;
    }
  }
  return j;
}

// The largest dt for which every nonzero eigenvalue lambda of J has |R(dt lambda)| <= 1,
// R(z) = 1 + z + z^2/2 (SSP-RK2). Also returns the spectral radius.
struct EigenLimit {
  double dt = kNaN;
  double spectral_radius = kNaN;
  double max_imag_ratio = 0.0;  // max |Im lambda| / |lambda|
};

EigenLimit rk2_eigen_limit(const Eigen::MatrixXd& j) {
  Eigen::EigenSolver<Eigen::MatrixXd> solver(j, false);
  const Eigen::VectorXcd lambda = solver.eigenvalues();
  EigenLimit out;
  double rho = 0.0;
  for (Eigen::Index k = 0; k < lambda.size(); ++k) rho = std::max(rho, std::abs(lambda[k]));
  out.spectral_radius = rho;
  double dt = std::numeric_limits<double>::infinity();
  auto amplification = [](std::complex<double> z) { return std::abs(1.0 + z + 0.5 * z * z); };
  for (Eigen::Index k = 0; k < lambda.size(); ++k) {
    const std::complex<double> l = lambda[k];
    if (std::abs(l) < 1e-9 * rho) continue;  // the conserved mass: lambda = 0
    out.max_imag_ratio = std::max(out.max_imag_ratio, std::abs(l.imag()) / std::abs(l));
    if (std::abs(l.imag()) < 1e-12 * std::abs(l)) {
      dt = std::min(dt, l.real() < 0.0 ? 2.0 / -l.real() : 0.0);
      continue;
    }
    // Along the ray s l: the first s where |R| exceeds 1 (scan, then bisection).
    const double s_scale = 2.0 / std::abs(l);
    double s_ok = 0.0, s_bad = kNaN;
    for (int m = 1; m <= 4000; ++m) {
      const double s = s_scale * m / 1000.0;
      if (amplification(s * l) > 1.0 + 1e-12) {
        s_bad = s;
        break;
      }
      s_ok = s;
    }
    if (std::isnan(s_bad)) continue;
    for (int it = 0; it < 60; ++it) {
      const double s = 0.5 * (s_ok + s_bad);
      (amplification(s * l) > 1.0 + 1e-12 ? s_bad : s_ok) = s;
    }
    dt = std::min(dt, s_ok);
  }
  out.dt = dt;
  return out;
}

// Bisection in dt (geometric) for the transition between dt_lo (status in `good`) and dt_hi (not).
template <typename Good>
double bisect(const segrheo::SegregationDae& dae, const std::vector<double>& f0, double dt_lo,
              double dt_hi, Good good) {
  while (dt_hi / dt_lo > 1.002) {
    const double mid = std::sqrt(dt_lo * dt_hi);
    (good(run_explicit(dae, f0, mid).status) ? dt_lo : dt_hi) = mid;
  }
  return dt_lo;
}

struct ExplicitLimits {
  int cells = 0;
  double dy = 0.0;
  double dt_bounded = kNaN;  // largest dt (bisected) with every run up to it stable
  double dt_blowup = kNaN;   // largest dt (bisected) below which no run blew up
  double dt_d = kNaN, dt_a = kNaN;
  double dt_d_mixed = kNaN, dt_a_mixed = kNaN;
  EigenLimit eig_steady, eig_mixed;
  // SSP-RK2 at 0.9 dt_bounded from the well-mixed start to the IDA steady time t_steady:
  double t_steady = kNaN, rk2_dt = kNaN, rk2_seconds = kNaN, rk2_diff = kNaN;
  long rk2_steps = 0;
  double ida_error = kNaN;  // the IDA steady state's max |f - Eq. 7|
};

void explicit_study(const std::vector<int>& cell_counts, const std::string& header,
                    const std::string& out_dir) {
  std::string scan_csv =
      "# segrheo stability study (a): explicit SSP-RK2 (segrheo::run_ssp_rk2) on the Fig. 2(a) "
      "case (cases/fig2a_quadratic.yaml),\n"
      "# sg_logmean face fluxes, quasi-steady momentum, uniform grid, well-mixed start.\n";
  scan_csv += header;
  scan_csv += "@LOAD_END@";
  scan_csv += bench::format(
      "# each run: %.0f time units (sqrt(d_S/g)) and at least %ld steps, or until blow-up\n"
      "# columns: cells; dy (d_S); dt (sqrt(d_S/g)); dt_over_dt_D (dt / min dy^2/(2D) of the "
      "steady state); steps done;\n"
      "#   t_reached (sqrt(d_S/g)); status: stable (f in [-1e-6, 1 + 1e-6] at every step) | "
      "out_of_bounds (f left it,\n"
      "#   no blow-up) | unstable (non-finite or |f| > 10); f_min, f_max over all steps (1)\n",
      kExplicitTime, kExplicitMinSteps);
  scan_csv += "cells,dy,dt,dt_over_dt_D,steps,t_reached,status,f_min,f_max\n";
  std::vector<ExplicitLimits> limits;

  for (int n : cell_counts) {
    bench::TransientSettings s;
    s.cells = n;
    s.rtol = 1e-8;
    s.steady_tolerance = 1e-10;
    const segrheo::Case c = bench::fig2a_case(s);
    const segrheo::Closures closures = segrheo::build_closures(c);
    const auto scheme = segrheo::make_face_flux_scheme(s.scheme);
    const segrheo::Grid grid(segrheo::Grid::Kind::uniform, n, c.flow.height);
    const segrheo::SegregationDae dae(c, closures, grid, *scheme,
                                      segrheo::SegregationDae::Momentum::quasi_steady);
    const std::vector<double> f0(static_cast<std::size_t>(n), c.mixture.large_fraction);
    const segrheo::SolverResult ida = segrheo::solve_case(c);
    const segrheo::Profile& steady = ida.profile;
    const std::vector<double> y_mixed = dae.initial_state(f0, {});
    const segrheo::Profile mixed = dae.profile(y_mixed.data());

    ExplicitLimits lim;
    lim.cells = n;
    lim.dy = grid.widths()[0];
    auto estimates = [&](const segrheo::Profile& p, double& dt_d, double& dt_a) {
      dt_d = dt_a = std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i < p.size(); ++i) {
        dt_d = std::min(dt_d, lim.dy * lim.dy / (2.0 * p.D[i]));
        if (p.v_L[i] != 0.0) dt_a = std::min(dt_a, lim.dy / std::abs(p.v_L[i]));
      }
    };
    estimates(steady, lim.dt_d, lim.dt_a);
    estimates(mixed, lim.dt_d_mixed, lim.dt_a_mixed);
    lim.eig_steady = rk2_eigen_limit(jacobian(dae, steady.f_L));
    lim.eig_mixed = rk2_eigen_limit(jacobian(dae, f0));

    // Scan dt = dt_D 2^(k/4), k = -8..8; then bisect the first failure of each kind.
    std::vector<ExplicitResult> scan;
    for (int k = -8; k <= 8; ++k) {
      scan.push_back(run_explicit(dae, f0, lim.dt_d * std::pow(2.0, k / 4.0)));
      const ExplicitResult& r = scan.back();
      scan_csv += bench::format("%d,%.9g,%.9g,%.6g,%ld,%.9g,%s,%.9g,%.9g\n", n, lim.dy, r.dt,
                                r.dt / lim.dt_d, r.run.steps, r.run.t, name(r.status), r.run.f_min,
                                r.run.f_max);
    }
    auto transition = [&](auto good) {
      std::size_t k = 0;
      while (k < scan.size() && good(scan[k].status)) ++k;
      if (k == 0) return kNaN;                      // even the smallest dt failed
      if (k == scan.size()) return scan.back().dt;  // none failed: a lower bound
      return bisect(dae, f0, scan[k - 1].dt, scan[k].dt, good);
    };
    lim.dt_bounded = transition([](ExplicitStatus st) { return st == ExplicitStatus::stable; });
    lim.dt_blowup = transition([](ExplicitStatus st) { return st != ExplicitStatus::unstable; });
    // What the explicit method costs to reach the steady state at a safe step.
    lim.t_steady = ida.summary_value("t_final");
    lim.ida_error = bench::summary_or_nan(ida, "max_error_vs_closed_form");
    lim.rk2_dt = 0.9 * lim.dt_bounded;
    lim.rk2_steps = static_cast<long>(std::ceil(lim.t_steady / lim.rk2_dt));
    const double start = bench::now_seconds();
    const segrheo::ExplicitRun to_steady =
        segrheo::run_ssp_rk2(dae, f0, 0.0, lim.rk2_dt, lim.rk2_steps);
    lim.rk2_seconds = bench::now_seconds() - start;
    lim.rk2_diff = 0.0;
    for (std::size_t i = 0; i < to_steady.f.size(); ++i)
      lim.rk2_diff = std::max(lim.rk2_diff, std::abs(to_steady.f[i] - steady.f_L[i]));
    std::printf(
        "explicit N = %3d: dt bounded <= %.4g, no blow-up <= %.4g; dt_D %.4g, dt_A %.4g, "
        "dt_eig steady %.4g, mixed %.4g; to t = %.0f at dt %.4g: %ld steps, %.3f s, "
        "max |f - IDA| %.2e\n",
        n, lim.dt_bounded, lim.dt_blowup, lim.dt_d, lim.dt_a, lim.eig_steady.dt, lim.eig_mixed.dt,
        lim.t_steady, lim.rk2_dt, lim.rk2_steps, lim.rk2_seconds, lim.rk2_diff);
    std::fflush(stdout);
    limits.push_back(lim);
  }
  const std::string load_end = bench::load_average_line("end");
  scan_csv.replace(scan_csv.find("@LOAD_END@"), 10, load_end);
  bench::write_file(out_dir + "/stability_explicit.csv", scan_csv);

  std::string lim_csv =
      "# segrheo stability study (a): observed step limits of explicit SSP-RK2 against estimates "
      "(see stability_explicit.csv)\n";
  lim_csv += header + load_end;
  lim_csv +=
      "# all times in sqrt(d_S/g), dy in d_S. dt_bounded: largest dt (bisected to 0.2%) such that "
      "the run stays in [0, 1] to 1e-6;\n"
      "#   dt_no_blowup: largest dt (bisected) without blow-up; dt_D = min dy^2/(2D), dt_A = min "
      "dy/|v_L| over the cell centres\n"
      "#   of the steady state (IDA, same grid); *_mixed: the same at the well-mixed start; "
      "dt_eig_*: largest dt with\n"
      "#   |1 + z + z^2/2| <= 1 for z = dt lambda, lambda the nonzero eigenvalues of the Jacobian "
      "of f' = -div J(f);\n"
      "#   rho_*: its spectral radius (1/sqrt(d_S/g)); imag_*: max |Im lambda|/|lambda|\n"
      "# t_steady: steady time of the IDA reference run (rtol 1e-8, steady_tolerance 1e-10); "
      "rk2_dt = 0.9 dt_bounded,\n"
      "#   rk2_steps, rk2_seconds (wall time, s): SSP-RK2 from the well-mixed start to t_steady; "
      "rk2_diff: its max |f - f_IDA|\n"
      "#   at the end (1); ida_error: the IDA reference's max |f - Eq. 7| at the cell centres "
      "(1)\n";
  lim_csv +=
      "cells,dy,dt_bounded,dt_no_blowup,dt_D,dt_A,dt_D_mixed,dt_A_mixed,dt_eig_steady,"
      "dt_eig_mixed,rho_steady,rho_mixed,imag_steady,imag_mixed,t_steady,rk2_dt,rk2_steps,"
      "rk2_seconds,rk2_diff,ida_error\n";
  for (const auto& l : limits)
    lim_csv += bench::format(
        "%d,%.9g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.3g,%.3g,%.6g,%.6g,%ld,%.4f,"
        "%.3e,%.3e\n",
        l.cells, l.dy, l.dt_bounded, l.dt_blowup, l.dt_d, l.dt_a, l.dt_d_mixed, l.dt_a_mixed,
        l.eig_steady.dt, l.eig_mixed.dt, l.eig_steady.spectral_radius, l.eig_mixed.spectral_radius,
        l.eig_steady.max_imag_ratio, l.eig_mixed.max_imag_ratio, l.t_steady, l.rk2_dt, l.rk2_steps,
        l.rk2_seconds, l.rk2_diff, l.ida_error);
  bench::write_file(out_dir + "/stability_explicit_limits.csv", lim_csv);
}

// ------------------------------------------------------------------ (b) schemes with IDA
constexpr double kSchemeLowerSlack = 1e-6;
constexpr double kSchemeUpperSlack = 1e-4;  // 100 rtol: IDA may put a near-full cell above 1
constexpr double kMonotoneSlack = 1e-8;

struct PecletNumbers {
  double pe = kNaN;       // max |v_L| dy / D over the interior faces
  double pe_wave = kNaN;  // max |d(f v_L)/df| dy / D: the characteristic speed of the flux
};

// Face values: means of the two cell centres either side.
PecletNumbers peclet(const segrheo::Profile& p, const segrheo::Case& c,
                     const segrheo::Closures& closures) {
  PecletNumbers out{0.0, 0.0};
  const double cos_theta = std::cos(c.flow.inclination_rad());
  std::vector<double> wave(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto v = closures.segregation->velocity(p.f_L[i], {cos_theta, p.eta[i], p.gammadot[i]});
    wave[i] = v.value + p.f_L[i] * v.derivative;
  }
  for (std::size_t j = 1; j < p.size(); ++j) {
    const double dy = p.y[j] - p.y[j - 1];
    const double d = 0.5 * (p.D[j] + p.D[j - 1]);
    out.pe = std::max(out.pe, std::abs(0.5 * (p.v_L[j] + p.v_L[j - 1])) * dy / d);
    out.pe_wave = std::max(out.pe_wave, std::abs(0.5 * (wave[j] + wave[j - 1])) * dy / d);
  }
  return out;
}

// Snapshot times at which the cell Peclet number of the run is sampled (and the final state).
const std::vector<double> kSampleTimes{0.0, 1.0, 3.0, 10.0, 30.0, 100.0, 300.0, 1e3, 3e3, 1e4};

struct SchemeRun {
  std::string status;
  PecletNumbers steady;               // of the final (steady) state
  double pe_run = kNaN;               // max of pe over the sampled times and the final state
  double f_min = kNaN, f_max = kNaN;  // over the run
  double steady_f_min = kNaN, steady_f_max = kNaN;
  bool monotone = false;
  double max_error = kNaN, ida_steps = kNaN, seconds = kNaN;
  std::string message;
};

SchemeRun run_scheme(const segrheo::Case& c) {
  const segrheo::Closures closures = segrheo::build_closures(c);
  SchemeRun out;
  const double start = bench::now_seconds();
  try {
    const segrheo::SolverResult r = segrheo::solve_case(c);
    out.steady = peclet(r.profile, c, closures);
    out.pe_run = out.steady.pe;
    for (const auto& snap : r.snapshots)
      out.pe_run = std::max(out.pe_run, peclet(snap.profile, c, closures).pe);
    out.f_min = r.summary_value("f_min");
    out.f_max = r.summary_value("f_max");
    const auto& f = r.profile.f_L;
    out.steady_f_min = *std::min_element(f.begin(), f.end());
    out.steady_f_max = *std::max_element(f.begin(), f.end());
    out.max_error = bench::summary_or_nan(r, "max_error_vs_closed_form");
    out.ida_steps = r.summary_value("steps");
    out.monotone = true;
    for (std::size_t i = 1; i < f.size(); ++i)
      out.monotone = out.monotone && f[i] >= f[i - 1] - kMonotoneSlack;
    if (r.summary_value("steady") != 1.0)
      out.status = "not_steady";
    else if (out.f_min < -kSchemeLowerSlack || out.f_max > 1.0 + kSchemeUpperSlack)
      out.status = "out_of_bounds";
    else if (!out.monotone)
      out.status = "oscillating";
    else
      out.status = "bounded";
  } catch (const segrheo::SolverError& e) {
    out.status = "ida_failure";
    out.message = e.what();
  }
  out.seconds = bench::now_seconds() - start;
  return out;
}

void scheme_study(const std::vector<int>& cell_counts, const std::vector<double>& bs,
                  const std::string& header, const std::string& out_dir) {
  std::string csv =
      "# segrheo stability study (b): each face-flux scheme with IDA on the Fig. 2(a) case "
      "(cases/fig2a_quadratic.yaml), uniform grid,\n# quasi-steady "
      "momentum, well-mixed start to the detected steady state; diffusion.b varied to move the "
      "cell Peclet number.\n";
  csv += header;
  csv += "@LOAD_END@";
  csv +=
      "# settings: rtol 1e-7, atol 1e-10, steady_tolerance 1e-9 (1/sqrt(d_S/g)), max_steps "
      "200000\n"
      "# Peclet numbers (1), face values as means of the two cell centres either side, over the "
      "interior faces:\n"
      "#   pe: max |v_L| dy / D of this run's steady state; pe_wave: the same with the "
      "characteristic speed |d(f v_L)/df|;\n"
      "#   pe_run: max |v_L| dy / D over the steady state and the states at t = 0, 1, 3, 10, ..., "
      "1e4 (sqrt(d_S/g));\n"
      "#   *_ref: the same from the sg_logmean run of the same (b, cells), the x axis of the map "
      "(a failed run has none)\n"
      "# status: bounded | oscillating (steady f_L decreases somewhere by more than 1e-8) | "
      "out_of_bounds (f_min < -1e-6 or\n"
      "#   f_max > 1 + 1e-4 at any recorded time) | not_steady | ida_failure (SolverError); "
      "checked in that order after\n"
      "#   ida_failure: not_steady, out_of_bounds, oscillating\n"
      "# f_min, f_max: over the run (1); steady_f_min, steady_f_max, monotone: of the final "
      "profile; max_error: max |f_L - Eq. 7|\n"
      "#   at the cell centres (1); ida_steps; seconds: wall time of solve_case (s)\n";
  csv +=
      "scheme,b,cells,dy,pe,pe_wave,pe_run,pe_ref,pe_wave_ref,pe_run_ref,status,f_min,f_max,"
      "steady_f_min,steady_f_max,monotone,max_error,ida_steps,seconds\n";
  const auto& schemes = segrheo::face_flux_scheme_names();
  for (double b : bs)
    for (int n : cell_counts) {
      SchemeRun ref;
      for (const auto& scheme : schemes) {  // sg_logmean first: it sets the *_ref columns
        bench::TransientSettings s;
        s.scheme = scheme;
        s.cells = n;
        s.rtol = 1e-7;
        s.steady_tolerance = 1e-9;
        segrheo::Case c = bench::fig2a_case(s, b);
        c.output.times = kSampleTimes;
        const SchemeRun r = run_scheme(c);
        if (scheme == "sg_logmean") ref = r;
        csv += bench::format(
            "%s,%g,%d,%.9g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%s,%.9g,%.9g,%.9g,%.9g,%d,%.6e,%.0f,"
            "%.4f\n",
            scheme.c_str(), b, n, c.flow.height / n, r.steady.pe, r.steady.pe_wave, r.pe_run,
            ref.steady.pe, ref.steady.pe_wave, ref.pe_run, r.status.c_str(), r.f_min, r.f_max,
            r.steady_f_min, r.steady_f_max, r.monotone ? 1 : 0, r.max_error, r.ida_steps,
            r.seconds);
        std::printf(
            "scheme %-11s b = %-6g N = %3d: Pe steady %7.3f, run %7.3f (ref %7.3f), wave %7.3f: "
            "%-13s f in [%.3g, %.7g] (steady max %.7g), error %.3e, %.3f s\n",
            scheme.c_str(), b, n, r.steady.pe, r.pe_run, ref.pe_run, r.steady.pe_wave,
            r.status.c_str(), r.f_min, r.f_max, r.steady_f_max, r.max_error, r.seconds);
        if (!r.message.empty()) std::printf("    %s\n", r.message.c_str());
        std::fflush(stdout);
      }
    }
  csv.replace(csv.find("@LOAD_END@"), 10, bench::load_average_line("end"));
  bench::write_file(out_dir + "/stability_schemes.csv", csv);
}

int usage(const char* argv0) {
  std::fprintf(stderr, "usage: %s [--out-dir DIR] [--quick] [--only explicit|schemes]\n", argv0);
  return 64;
}

}  // namespace

int main(int argc, char** argv) {
  std::string out_dir;
  bool quick = false;
  std::string only;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--out-dir" && i + 1 < argc)
      out_dir = argv[++i];
    else if (a == "--quick")
      quick = true;
    else if (a == "--only" && i + 1 < argc)
      only = argv[++i];
    else
      return usage(argv[0]);
  }
  if (!only.empty() && only != "explicit" && only != "schemes") return usage(argv[0]);
  if (out_dir.empty())  // a --quick run must not overwrite the committed results
    out_dir = quick ? bench::quick_output_dir() : bench::results_dir();
  const std::string header = bench::provenance_header(argc, argv);
  const double start = bench::now_seconds();
  if (only.empty() || only == "explicit")
    explicit_study(quick ? std::vector<int>{25, 100} : std::vector<int>{10, 25, 50, 100, 200, 400},
                   header, out_dir);
  if (only.empty() || only == "schemes")
    scheme_study(
        quick ? std::vector<int>{8, 25, 100} : std::vector<int>{8, 12, 16, 25, 50, 100, 200, 400},
        quick ? std::vector<double>{0.042}
              : std::vector<double>{0.336, 0.168, 0.14, 0.12, 0.1, 0.084, 0.042, 0.021, 0.0105},
        header, out_dir);
  std::printf("total wall time %.1f s\n", bench::now_seconds() - start);
  return 0;
}
