#include "segrheo/dae/multicomponent_solver.hpp"

#include <Eigen/Sparse>
#include <Eigen/SparseLU>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "segrheo/dae/ida_stepper.hpp"
#include "segrheo/errors.hpp"
#include "segrheo/format.hpp"

namespace segrheo {

namespace {

double max_abs(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

// The steady equations: for every species but the last, the rate of every cell but the top one
// (whose rate follows from the others: the species' mass is conserved) and, in the top cell's
// row, the species' mass; for the last species, sum_n f_n = 1 in every cell.
struct SteadyEquations {
  const MulticomponentDae& dae;
  const std::vector<double>& masses;
  mutable std::vector<double> rate;

  bool residual(const std::vector<double>& y, std::vector<double>& r) const {
    const int n_species = dae.species(), cells = dae.cells();
    rate.resize(y.size());
    if (!dae.rate(y.data(), rate.data())) return false;
    r.assign(y.size(), 0.0);
    const double h = dae.grid().height();
    for (int n = 0; n + 1 < n_species; ++n) {
      for (int c = 0; c + 1 < cells; ++c) r[dae.index(c, n)] = rate[dae.index(c, n)];
      r[dae.index(cells - 1, n)] = (dae.mass(y.data(), n) - masses[n]) / h;
    }
    for (int c = 0; c < cells; ++c) {
      double sum = -1.0;
      for (int n = 0; n < n_species; ++n) sum += y[dae.index(c, n)];
      r[dae.index(c, n_species - 1)] = sum;
    }
    return true;
  }

  // dr/dy: the rate rows from the DAE's Jacobian, the mass and sum rows exactly.
  [[nodiscard]] Eigen::SparseMatrix<double> jacobian(const std::vector<double>& y) const {
    const int size = dae.size(), n_species = dae.species(), cells = dae.cells();
    std::vector<Eigen::Triplet<double>> entries;
    dae.rate_jacobian(y.data(), [&](int row, int column, double value) {
      const int cell = row / n_species, n = row % n_species;
      if (n != n_species - 1 && cell != cells - 1) entries.emplace_back(row, column, value);
    });
    const double h = dae.grid().height();
    for (int n = 0; n + 1 < n_species; ++n)
      for (int c = 0; c < cells; ++c)
        entries.emplace_back(dae.index(cells - 1, n), dae.index(c, n), dae.grid().widths()[c] / h);
    for (int c = 0; c < cells; ++c)
      for (int n = 0; n < n_species; ++n)
        entries.emplace_back(dae.index(c, n_species - 1), dae.index(c, n), 1.0);
    Eigen::SparseMatrix<double> j(size, size);
    j.setFromTriplets(entries.begin(), entries.end());  // sums the parts of an entry
    return j;
  }
};

}  // namespace

MulticomponentNewton multicomponent_steady_state(const MulticomponentDae& dae,
                                                 std::vector<double> y,
                                                 const std::vector<double>& masses) {
  const SteadyEquations eq{dae, masses, {}};
  MulticomponentNewton out;
  std::vector<double> r, trial, r_trial;
  if (!eq.residual(y, r)) {
    out.failure = "non-finite rate at the start";
    return out;
  }
  double norm = max_abs(r);
  constexpr int kMaxIterations = 30;
  for (int it = 0; it < kMaxIterations; ++it) {
    if (norm < 1e-14) break;
    const Eigen::SparseMatrix<double> j = eq.jacobian(y);
    Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
    lu.compute(j);
    if (lu.info() != Eigen::Success) {
      out.failure = "singular Jacobian at iteration " + std::to_string(it + 1);
      return out;
    }
    const Eigen::Map<const Eigen::VectorXd> rhs(r.data(), static_cast<Eigen::Index>(r.size()));
    const Eigen::VectorXd dx = lu.solve(rhs);
    // Fractions stay positive: a component the step would take below a tenth of its value is
    // set to that tenth (in the layers where a species is all but absent, 1e-30 and less, the
    // linearisation overshoots; elsewhere the full step is taken), then halving until the
    // residual falls (Armijo on the max norm).
    double lambda = 1.0;
    bool accepted = false;
    for (int half = 0; half < 30; ++half, lambda *= 0.5) {
      trial = y;
      for (std::size_t k = 0; k < y.size(); ++k)
        trial[k] = std::max(y[k] - lambda * dx[static_cast<Eigen::Index>(k)], 0.1 * y[k]);
      if (eq.residual(trial, r_trial) && max_abs(r_trial) < (1.0 - 1e-4 * lambda) * norm) {
        accepted = true;
        break;
      }
    }
    out.iterations = it + 1;
    if (!accepted) {
      if (norm < 1e-11) break;  // at round-off already
      out.failure = "no decrease of the residual at iteration " + std::to_string(it + 1);
      return out;
    }
    y.swap(trial);
    r.swap(r_trial);
    norm = max_abs(r);
  }
  std::vector<double> rate(y.size());
  (void)dae.rate(y.data(), rate.data());
  out.steady_residual = max_abs(rate);
  out.converged = norm < 1e-11;
  if (!out.converged) out.failure = "residual " + fmt_g(norm) + " after the iterations";
  out.y = std::move(y);
  return out;
}

SolverResult solve_multicomponent(const Case& c, const Closures& closures,
                                  const ProgressFn& progress) {
  const SolverSettings& s = c.solver;
  const Grid grid(Grid::parse(s.grid), s.cells, c.flow.height, s.stretching);
  const MulticomponentDae dae(c, closures, grid);
  const int n_species = dae.species();
  const std::vector<double> y0 = dae.initial_state(c.initial.composition);
  std::vector<double> yp0(y0.size());
  if (!dae.rate(y0.data(), yp0.data())) throw SolverError("non-finite rate at the start");

  IdaSettings settings;
  settings.rtol = s.rtol;
  settings.atol = s.atol;
  settings.lower_bandwidth = dae.lower_bandwidth();
  settings.upper_bandwidth = dae.upper_bandwidth();
  settings.max_steps = s.max_steps;
  settings.t_stop = s.t_end;
  // Every species is carried, so each fraction's own absolute tolerance resolves it near 0 and
  // another's near 1: the plain weights 1 / (rtol |f| + atol), not the binary min(f, 1 - f) ones,
  // which ask for atol at f = 1 (a layered start's pure cells) and so for more than round-off.
  IdaStepper ida(
      [&dae](double, const double* y, const double* yp, double* r) {
        if (!dae.rate(y, r)) return 1;  // recoverable: IDA retries a smaller step
        for (int k = 0; k < dae.size(); ++k) r[k] = yp[k] - r[k];
        return 0;
      },
      y0, yp0, std::vector<double>(y0.size(), 1.0), settings);
  ida.set_band_jacobian(
      [&dae](double, double cj, const double* y, const IdaStepper::BandAdder& add) {
        for (int k = 0; k < dae.size(); ++k) add(k, k, cj);
        dae.rate_jacobian(y, [&add](int row, int column, double v) { add(row, column, -v); });
      });
  ida.set_root(
      [tolerance = s.steady_tolerance, size = dae.size()](double, const double*, const double* yp) {
        double m = 0.0;
        for (int k = 0; k < size; ++k) m = std::max(m, std::abs(yp[k]));
        return m - tolerance;
      });

  SolverResult out;
  std::vector<double> masses(static_cast<std::size_t>(n_species));
  for (int n = 0; n < n_species; ++n) masses[n] = dae.mass(y0.data(), n);
  out.series.columns = {{"t", "sqrt(d_S/g)", "time"}};
  for (const Species& sp : c.mixture.species)
    out.series.columns.push_back({"y_cm_" + sp.name, "d_S", "centre of mass of " + sp.name});
  out.series.columns.push_back(
      {"mass_error", "1", "max over the species of (int f dy - initial) / initial"});
  out.series.columns.push_back({"sum_error", "1", "max over the cells of |sum_n f_n - 1|"});
  out.series.columns.push_back({"rate", "1/sqrt(d_S/g)", "max |df/dt|"});
  out.series.columns.push_back({"steps", "1", "time steps so far"});
  double max_mass_error = 0.0, max_sum_error = 0.0, f_min = 1.0, f_max = 0.0;
  auto record = [&](double t, const std::vector<double>& y, const std::vector<double>& yp,
                    long steps) {
    std::vector<double> row{t};
    double mass_error = 0.0, sum_error = 0.0;
    for (int n = 0; n < n_species; ++n) {
      row.push_back(dae.centre_of_mass(y.data(), n));
      mass_error = std::max(mass_error, std::abs(dae.mass(y.data(), n) - masses[n]) / masses[n]);
    }
    for (int cell = 0; cell < dae.cells(); ++cell) {
      double sum = -1.0;
      for (int n = 0; n < n_species; ++n) {
        const double f = y[dae.index(cell, n)];
        sum += f;
        f_min = std::min(f_min, f);
        f_max = std::max(f_max, f);
      }
      sum_error = std::max(sum_error, std::abs(sum));
    }
    max_mass_error = std::max(max_mass_error, mass_error);
    max_sum_error = std::max(max_sum_error, sum_error);
    row.insert(row.end(), {mass_error, sum_error, max_abs(yp), static_cast<double>(steps)});
    out.series.rows.push_back(std::move(row));
  };
  const auto start = std::chrono::steady_clock::now();
  record(0.0, y0, yp0, 0);
  // output.times: profiles at those times, from IDA's interpolating polynomial of the last step.
  std::vector<double> outputs = c.output.times;
  std::sort(outputs.begin(), outputs.end());
  std::size_t next_output = 0;
  for (; next_output < outputs.size() && outputs[next_output] <= 0.0; ++next_output)
    out.snapshots.push_back({outputs[next_output], dae.profile(y0.data())});
  long steps = 0;
  double t_steady = std::nan("");
  std::string stop_reason;
  for (;;) {
    if (steps >= s.max_steps)
      throw SolverError("stopped after solver.max_steps = " + std::to_string(s.max_steps) +
                        " time steps at t = " + fmt_g(ida.time()) +
                        ": raise solver.max_steps or loosen solver.rtol");
    const IdaStepper::Outcome outcome = ida.step();
    ++steps;
    for (double v : ida.y())
      if (!std::isfinite(v)) throw SolverError("non-finite state at t = " + fmt_g(ida.time()));
    record(ida.time(), ida.y(), ida.yp(), steps);
    for (; next_output < outputs.size() && outputs[next_output] <= ida.time(); ++next_output)
      out.snapshots.push_back(
          {outputs[next_output], dae.profile(ida.interpolate(outputs[next_output]).data())});
    if (progress) progress({ida.time(), s.t_end, steps, max_abs(ida.yp()), s.steady_tolerance});
    if (outcome == IdaStepper::Outcome::root) {
      t_steady = ida.time();
      stop_reason = "steady state at t = " + fmt_g(t_steady) + " (max rate < " +
                    fmt_g(s.steady_tolerance) + ")";
      break;
    }
    if (outcome == IdaStepper::Outcome::stop) {
      stop_reason = "t_end = " + fmt_g(s.t_end) + " reached before steady state (max rate " +
                    fmt_g(max_abs(ida.yp())) + ")";
      break;
    }
  }
  if (next_output < outputs.size())
    out.notes.push_back(
        unreached_outputs_note(outputs.size() - next_output, outputs[next_output], ida.time()));
  const double stepping_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::vector<double> final_state = ida.y();
  const bool steady_method = s.method == "steady";
  std::vector<SummaryItem> finish;
  if (!std::isnan(t_steady) && (steady_method || s.newton_finish)) {
    const MulticomponentNewton newton = multicomponent_steady_state(dae, final_state, masses);
    if (newton.converged) {
      double change = 0.0;
      for (std::size_t k = 0; k < final_state.size(); ++k)
        change = std::max(change, std::abs(newton.y[k] - final_state[k]));
      final_state = newton.y;
      finish = {{"steady_residual", newton.steady_residual, "1/sqrt(d_S/g)",
                 "max |df/dt| of the final profile, after the Newton finish"},
                {"newton_iterations", static_cast<double>(newton.iterations), "1",
                 "Newton iterations on the steady equations"},
                {"newton_change", change, "1", "max |f change| made by the Newton finish"}};
    } else if (steady_method) {
      throw SolverError("the Newton iteration on the steady equations failed (" + newton.failure +
                        "); solver.method: transient gives the time stepping's state");
    } else {
      out.notes.push_back("the Newton finish did not converge (" + newton.failure +
                          "): the final profile is the time stepping's");
    }
  } else if (steady_method) {
    throw SolverError("no steady state by t_end = " + fmt_g(s.t_end) +
                      ": raise solver.t_end or loosen solver.steady_tolerance");
  }
  std::vector<double> final_rate(final_state.size());
  (void)dae.rate(final_state.data(), final_rate.data());
  record(ida.time(), final_state, final_rate, steps);  // after the Newton finish
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  out.profile = dae.profile(final_state.data());
  const IdaStatistics st = ida.statistics();
  out.summary = {
      {"t_final", ida.time(), "sqrt(d_S/g)", "time at which the time stepping stopped"},
      {"steady", std::isnan(t_steady) ? 0.0 : 1.0, "1", "1 if a steady state was detected"},
      {"t_steady", std::isnan(t_steady) ? ida.time() : t_steady, "sqrt(d_S/g)",
       "when max |df/dt| fell below solver.steady_tolerance (t_final if it did not)"},
      {"species", static_cast<double>(n_species), "1", "number of species"},
      {"f_0L", out.profile.f_L.front(), "1", "fraction of the largest species in the base cell"},
  };
  for (int n = 0; n < n_species; ++n) {
    const Species& sp = c.mixture.species[n];
    out.summary.push_back({"centre_of_mass_" + sp.name, dae.centre_of_mass(final_state.data(), n),
                           "d_S", "height of the centre of mass of " + sp.name});
    out.summary.push_back({"f_0_" + sp.name, final_state[dae.index(0, n)], "1",
                           "fraction of " + sp.name + " in the base cell"});
  }
  out.summary.insert(
      out.summary.end(),
      {
          {"I", dae.steady_inertial_number(), "1", "inertial number from mu(I) = tan(theta)"},
          {"phi", dae.packing_fraction(), "1", "packing fraction phi(I) (uniform)"},
          {"surface_velocity", out.profile.u.back(), "sqrt(g d_S)", "u in the top cell"},
          {"max_mass_error", max_mass_error, "1",
           "max over species and recorded times of the relative change of int f dy"},
          {"max_sum_error", max_sum_error, "1", "max |sum_n f_n - 1| over cells and times"},
          {"f_min", f_min, "1", "smallest fraction of any species at any recorded time"},
          {"f_max", f_max, "1", "largest fraction of any species at any recorded time"},
          {"steps", static_cast<double>(st.steps), "1", "time steps (IDA's internal steps)"},
          {"ida_residual_evaluations", static_cast<double>(st.residual_evaluations), "1", "IDA"},
          {"stepping_seconds", stepping_seconds, "s", "wall time of the time stepping"},
          {"solve_seconds", seconds, "s", "wall time of the time stepping and the Newton finish"},
      });
  out.summary.insert(out.summary.end(), finish.begin(), finish.end());
  out.notes.push_back(stop_reason);
  if (c.initial.composition == "large_near_base")
    out.notes.push_back(
        "large_near_base is Rayleigh-Taylor unstable in DEM (the large layers overturn); a 1D "
        "model can only show its slow 1D rearrangement");
  out.notes.push_back(
      "mixture of " + std::to_string(n_species) + " species: the pairwise " + c.segregation.model +
      " flux (docs/theory.md, \"Mixtures of N species\"), time stepping by IDA (BDF)" +
      (steady_method ? ", then Newton on the steady equations" : ""));
  return out;
}

}  // namespace segrheo
