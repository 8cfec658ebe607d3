#include "segrheo/dae/steady_solver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "segrheo/dae/transient_solver.hpp"
#include "segrheo/errors.hpp"
#include "segrheo/format.hpp"
#include "segrheo/fv/face_flux.hpp"

namespace segrheo {

namespace {

// Distance of each face from J = 0 measured in f (J_k over its derivatives) and of the mass
// from M measured in f over the layer: the merit whose decrease the line search asks for.
double merit(const std::vector<SegregationDae::FaceSensitivity>& faces, double mass_error,
             double height) {
  double sum = 0.0;
  for (std::size_t k = 1; k < faces.size(); ++k) {
    const double scale = std::abs(faces[k].below) + std::abs(faces[k].above);
    const double r = scale > 0.0 ? faces[k].flux / scale : faces[k].flux;
    sum += r * r;
  }
  const double m = mass_error / height;
  return std::sqrt(sum + m * m);
}

constexpr double kRoundOff = 4.0 * std::numeric_limits<double>::epsilon();

double mass_of(const std::vector<double>& f, const std::vector<double>& dy) {
  double m = 0.0;
  for (std::size_t i = 0; i < f.size(); ++i) m += f[i] * dy[i];
  return m;
}

double steady_rate(const SegregationDae& dae, const std::vector<double>& f) {
  double r = 0.0;
  for (double v : dae.composition_rate(0.0, f)) r = std::max(r, std::abs(v));
  return r;
}

}  // namespace

NewtonOutcome newton_steady_state(const SegregationDae& dae, std::vector<double> f, double mass,
                                  const NewtonSettings& settings) {
  const int n = dae.grid().cells();
  const auto& dy = dae.grid().widths();
  const double height = dae.grid().height();
  NewtonOutcome out;
  std::vector<SegregationDae::FaceSensitivity> faces;
  const auto cells = static_cast<std::size_t>(n);
  std::vector<double> p(cells), q(cells), r(cells), step(cells), trial(cells);
  dae.face_sensitivities(f.data(), faces);
  double current = merit(faces, mass_of(f, dy) - mass, height);
  auto finish = [&](bool converged, std::string why) {
    out.converged = converged;
    out.failure = std::move(why);
    out.steady_residual = steady_rate(dae, f);
    out.f = std::move(f);
    return out;
  };
  for (out.iterations = 1; out.iterations <= settings.max_iterations; ++out.iterations) {
    // Face rows: below_k step_{k-1} + above_k step_k + coupling_k sum_{j > k} w_j step_j = -J_k
    // (w_j = pressure_weight(j), zero for equal densities). With S = sum_j w_j step_j and the
    // prefix pi_k = sum_{j <= k} w_j step_j, the sum above face k is S - pi_k, so from the base
    // up step_k = p_k + q_k step_0 + r_k S; the mass row sum dy_i step_i = M - mass(f) and S's
    // own definition then give step_0 and S (S = 0 exactly for equal densities).
    p[0] = 0.0;
    q[0] = 1.0;
    r[0] = 0.0;
    const double w0 = dae.pressure_weight(0);
    double pi_p = 0.0, pi_q = w0, pi_r = 0.0;
    for (int k = 1; k < n; ++k) {
      const auto u = static_cast<std::size_t>(k);
      const double a = faces[u].coupling, w = dae.pressure_weight(k);
      const double pivot = faces[u].above - a * w;
      if (!(std::abs(pivot) > 0.0) || !std::isfinite(pivot))
        return finish(false, "the Jacobian is singular at face " + std::to_string(k));
      p[u] = (-faces[u].flux - faces[u].below * p[u - 1] + a * pi_p) / pivot;
      q[u] = (-faces[u].below * q[u - 1] + a * pi_q) / pivot;
      r[u] = (-faces[u].below * r[u - 1] - a + a * pi_r) / pivot;
      pi_p += w * p[u];
      pi_q += w * q[u];
      pi_r += w * r[u];
    }
    double wp = 0.0, wq = 0.0, wr = 0.0;
    for (std::size_t i = 0; i < cells; ++i) {
      wp += dy[i] * p[i];
      wq += dy[i] * q[i];
      wr += dy[i] * r[i];
    }
    // [wq wr; pi_q pi_r - 1] (step_0, S) = (M - mass - wp, -pi_p).
    const double rhs = mass - mass_of(f, dy) - wp;
    const double det = wq * (pi_r - 1.0) - wr * pi_q;
    const double sum = (-wq * pi_p - pi_q * rhs) / det;
    const double step0 = (rhs - wr * sum) / wq;
    if (!std::isfinite(step0) || !std::isfinite(sum))
      return finish(false, "the Newton step is not finite");
    double largest = 1.0;  // the longest step fraction that keeps 0 < f < 1 (with a margin)
    double relative = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      step[i] = p[i] + q[i] * step0 + r[i] * sum;
      if (step[i] < 0.0) largest = std::min(largest, 0.9 * f[i] / -step[i]);
      if (step[i] > 0.0) largest = std::min(largest, 0.9 * (1.0 - f[i]) / step[i]);
      // Relative to the cell's distance from 0 and 1, but never finer than the round-off of f
      // itself (a top cell 1e-7 short of 1 cannot move by 1e-17).
      const double resolvable = std::min(f[i], 1.0 - f[i]) + kRoundOff / settings.relative_update;
      relative = std::max(relative, std::abs(step[i]) / resolvable);
    }
    // Backtracking: the merit must fall (Armijo with a small slope); round-off stagnation at
    // the solution ends the iteration as converged when the step is already tiny.
    double lambda = largest;
    bool accepted = false;
    for (int halving = 0; halving < 40; ++halving, lambda *= 0.5) {
      for (std::size_t i = 0; i < f.size(); ++i) trial[i] = f[i] + lambda * step[i];
      dae.face_sensitivities(trial.data(), faces);
      const double next = merit(faces, mass_of(trial, dy) - mass, height);
      if (std::isfinite(next) && next <= (1.0 - 1e-4 * lambda) * current) {
        current = next;
        accepted = true;
        break;
      }
      if (relative < settings.relative_update) break;  // at round-off: nothing left to gain
    }
    if (!accepted) {
      if (relative < 1e3 * settings.relative_update) return finish(true, "");
      dae.face_sensitivities(f.data(), faces);
      return finish(false, "the line search found no decrease (merit " + fmt_g(current) + ")");
    }
    f.swap(trial);
    if (lambda == 1.0 && relative < settings.relative_update) return finish(true, "");
  }
  return finish(
      false, "no convergence in " + std::to_string(settings.max_iterations) + " Newton iterations");
}

namespace {

// The steady state on one grid, by the first path that finds it.
struct GridSteadyState {
  std::vector<double> f;
  double steady_residual = 0.0;
  int iterations = 0;
  std::string path;
  std::vector<std::string> failures;
};

GridSteadyState steady_on_grid(const Case& c, const SegregationDae& base, const Closures& closures,
                               const ProfileGuess& guess, const std::string& guess_name,
                               bool guess_first, bool pseudo_transient) {
  SegregationDae dae = base;  // its own copy: continuation changes the segregation scale
  const Grid& grid = dae.grid();
  const int n = grid.cells();
  const double f_t = c.mixture.large_fraction;
  const double mass = f_t * c.flow.height;
  GridSteadyState out;

  // Newton from the well-mixed state (13 iterations on Fig. 2(a), cheaper than computing a
  // closed form to start from), or first from `guess` when it is already close (Richardson's
  // fine grid); then from the other.
  auto newton_from = [&](bool from_guess) {
    std::vector<double> f0(static_cast<std::size_t>(n), f_t);
    if (from_guess) {
      for (int i = 0; i < n; ++i)
        f0[static_cast<std::size_t>(i)] = std::clamp(guess(grid.centres()[i]), 1e-300, 1.0 - 1e-12);
    }
    out.path = from_guess ? guess_name : "Newton from the well-mixed state";
    NewtonSettings settings;
    if (!from_guess) settings.max_iterations = 30;
    NewtonOutcome r = newton_steady_state(dae, f0, mass, settings);
    out.iterations += r.iterations;
    return r;
  };
  NewtonOutcome result = newton_from(guess && guess_first);
  if (!result.converged && guess) {
    out.failures.push_back(out.path + ": " + result.failure);
    result = newton_from(!guess_first);
  }
  if (!result.converged) {
    out.failures.push_back(out.path + ": " + result.failure);
    // Continuation: s = 0 is pure diffusion (well mixed); raise s to 1 by steps that Newton
    // takes from the previous solution, shortening a step that fails.
    std::vector<double> f(static_cast<std::size_t>(n), f_t);
    double scale = 0.0, ds = 0.125;
    bool ok = true;
    while (scale < 1.0) {
      const double next = std::min(1.0, scale + ds);
      dae.set_segregation_scale(next);
      NewtonOutcome r = newton_steady_state(dae, f, mass);
      out.iterations += r.iterations;
      if (r.converged) {
        f = r.f;
        scale = next;
        ds *= 2.0;
      } else if ((ds *= 0.25) < 1e-4) {
        ok = false;
        out.failures.push_back("continuation stopped at s = " + fmt_g(scale) + ": " + r.failure);
        break;
      }
    }
    dae.set_segregation_scale(1.0);
    if (ok) {
      result = newton_steady_state(dae, f, mass);
      out.iterations += result.iterations;
      out.path = "continuation in the segregation strength";
      if (!result.converged) out.failures.push_back(out.path + ": " + result.failure);
    }
  }
  if (!result.converged && pseudo_transient) {
    // Pseudo-transient: the physical relaxation from a well-mixed pour, to near steady.
    Case pseudo = c;
    pseudo.solver.method = "transient";
    pseudo.solver.cells = n;
    pseudo.solver.momentum = "quasi_steady";
    pseudo.solver.steady_tolerance = 1e-5;
    pseudo.solver.newton_finish = false;
    pseudo.solver.max_steps = std::min(c.solver.max_steps, 20000L);
    pseudo.initial = InitialSettings{};
    pseudo.output.times.clear();
    try {
      const SolverResult t = solve_transient(pseudo, closures);
      result = newton_steady_state(dae, t.profile.f_L, mass);
      out.iterations += result.iterations;
      out.path = "pseudo-transient (IDA to a rate of 1e-5, then Newton)";
      if (!result.converged) out.failures.push_back(out.path + ": " + result.failure);
    } catch (const SolverError& e) {
      out.failures.push_back(std::string("pseudo-transient: ") + e.what());
    }
  }
  if (!result.converged) {
    std::string why;
    for (const auto& f : out.failures) why += "; " + f;
    throw SolverError("steady: no steady state found on " + std::to_string(n) + " cells" + why +
                      ". Try more cells, the default scheme (sg_logmean), or solver.method: "
                      "transient to watch the run");
  }
  out.f = std::move(result.f);
  out.steady_residual = result.steady_residual;
  return out;
}

// The steady state on `grid`: first of the exact discrete problem (no acceptor softening), and
// if no path finds it, of the time stepping's softened one (its f differs by about
// kAcceptorSoftening: in the top cells, and through the mass everywhere). A layer so sharp that
// 1 - f near the surface falls below what a double holds next to 1 can defeat the exact problem.
GridSteadyState steady_state(const Case& c, const Closures& closures, const Grid& grid,
                             const ProfileGuess& guess, const std::string& guess_name,
                             bool guess_first) {
  const auto exact = make_face_flux_scheme(c.solver.scheme, 0.0);
  const SegregationDae dae(c, closures, grid, *exact, SegregationDae::Momentum::quasi_steady);
  try {
    return steady_on_grid(c, dae, closures, guess, guess_name, guess_first, false);
  } catch (const SolverError& e) {
    const auto softened = make_face_flux_scheme(c.solver.scheme);
    const SegregationDae soft(c, closures, grid, *softened, SegregationDae::Momentum::quasi_steady);
    GridSteadyState out = steady_on_grid(c, soft, closures, guess, guess_name, guess_first, true);
    out.path += ", with the acceptor softened below 1 - f = " + fmt_g(kAcceptorSoftening) +
                " (without it: " + e.what() + ")";
    return out;
  }
}

}  // namespace

SolverResult solve_steady(const Case& c, const Closures& closures, const ProfileGuess& guess) {
  const SolverSettings& s = c.solver;
  if (closures.segregation->mobility(1.0).acceptor.value != 0.0) {
    throw std::invalid_argument(
        "steady: the segregation flux does not vanish at f = 1 (for force_based: alpha "
        "constant), so the finite-volume steady state would leave f <= 1; use alpha: linear or "
        "quadratic, or solver.method: closed_form");
  }
  const auto start = std::chrono::steady_clock::now();
  const auto scheme = make_face_flux_scheme(s.scheme, 0.0);  // for the profile's columns
  const Grid grid(Grid::parse(s.grid), s.cells, c.flow.height, s.stretching);
  const SegregationDae dae(c, closures, grid, *scheme, SegregationDae::Momentum::quasi_steady);
  const double mass = c.mixture.large_fraction * c.flow.height;
  GridSteadyState state =
      steady_state(c, closures, grid, guess, "Newton from the closed form", false);
  std::vector<double> f = state.f;
  double correction = 0.0;
  if (s.extrapolation == "richardson") {
    // The scheme is symmetric on a uniform grid, so its error is even in h: with the grid 3N,
    // whose cell 3i + 1 has the centre of coarse cell i, (9 f_3N - f_N) / 8 cancels the h^2
    // term (docs/theory.md, "Steady problem").
    const Grid fine_grid(Grid::Kind::uniform, 3 * s.cells, c.flow.height);
    const auto& coarse_f = state.f;
    const auto& yc = grid.centres();
    ProfileGuess from_coarse = [&](double y) {  // the coarse solution, linear in y
      const auto it = std::upper_bound(yc.begin(), yc.end(), y);
      if (it == yc.begin()) return coarse_f.front();
      if (it == yc.end()) return coarse_f.back();
      const auto k = static_cast<std::size_t>(it - yc.begin());
      const double t = (y - yc[k - 1]) / (yc[k] - yc[k - 1]);
      return coarse_f[k - 1] + t * (coarse_f[k] - coarse_f[k - 1]);
    };
    const GridSteadyState fine_state =
        steady_state(c, closures, fine_grid, from_coarse, "Newton from the N-cell solution", true);
    state.iterations += fine_state.iterations;
    for (std::size_t i = 0; i < f.size(); ++i) {
      const double extrapolated = (9.0 * fine_state.f[3 * i + 1] - coarse_f[i]) / 8.0;
      f[i] = std::clamp(extrapolated, 0.0, 1.0);
      correction = std::max(correction, std::abs(f[i] - coarse_f[i]));
    }
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  SolverResult out;
  out.profile = dae.profile(f.data());
  out.summary = {
      {"steady", 1.0, "1", "1: the steady state was found"},
      {"f_0L", f.front(), "1", "f_L in the base cell"},
      {"mean_f_L", dae.mass(f.data()) / c.flow.height, "1", "depth average of f_L"},
      {"I", dae.steady_inertial_number(), "1", "inertial number from mu(I) = tan(theta)"},
      {"phi", dae.packing_fraction(), "1", "packing fraction phi(I) (uniform)"},
      {"surface_velocity", dae.surface_velocity(f.data()), "sqrt(g d_S)", "u in the top cell"},
      {"large_centre_of_mass", dae.large_centre_of_mass(f.data()), "d_S",
       "height of the centre of mass of the large grains"},
      {"segregation_intensity", dae.segregation_intensity(f.data()), "1", "Danckwerts intensity"},
      {"mass_error", (dae.mass(f.data()) - mass) / mass, "1",
       s.extrapolation == "richardson"
           ? "(sum f dy - f_T h) / (f_T h) of the extrapolated point values (each grid: round-off)"
           : "(int f dy - f_T h) / (f_T h) of the solution"},
      {"steady_residual", state.steady_residual, "1/sqrt(d_S/g)",
       "max |df/dt| of the N-cell solution (the transient's steady test)"},
      {"newton_iterations", static_cast<double>(state.iterations), "1",
       "Newton iterations, all paths and grids"},
      {"solve_seconds", seconds, "s", "wall time of the steady solve"},
  };
  if (s.extrapolation == "richardson")
    out.summary.push_back({"richardson_correction", correction, "1",
                           "max |f_L(extrapolated) - f_L(N cells)| at the cell centres"});
  out.notes.push_back("steady state by " + state.path);
  for (const auto& why : state.failures) out.notes.push_back("before that, " + why);
  return out;
}

}  // namespace segrheo
