// Mixtures of three or more species (docs/theory.md, "Mixtures of N species"): the pair exchange
// flux (antisymmetry, its limits, its derivatives); the DAE's Jacobian against differences and
// its invariants; a ternary of sizes 1, 1.5, 2 in equal volumes, transient and steady, with each
// species' mass and sum_n f_n = 1 kept to round-off and every fraction in [0, 1]; the steady
// solution at second order against an independent shooting solution of the steady balance; and
// the reduction to two species.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "../unit/ternary_case_text.hpp"
#include "segrheo/closures/registry.hpp"
#include "segrheo/dae/multicomponent_dae.hpp"
#include "segrheo/dae/multicomponent_solver.hpp"
#include "segrheo/fv/pair_exchange_flux.hpp"
#include "segrheo/io/case_loader.hpp"
#include "segrheo/study/case_runner.hpp"
#include "segrheo/units.hpp"

namespace {

using segrheo::MulticomponentDae;

// The ternary of cases/ternary_equal_volumes.yaml; the large species' density (relative to the
// small's) and extra text replaceable.
std::string ternary_text(double large_density = 1.0, const std::string& solver = "") {
  return segrheo::testing::ternary_case_text(10.88, 2.876, large_density, solver);
}

segrheo::Case ternary(double large_density = 1.0, const std::string& solver = "") {
  return segrheo::load_case_text(ternary_text(large_density, solver), "<ternary>").value;
}

TEST(PairExchangeFlux, SwapsSignWithThePairAndHasItsLimits) {
  segrheo::FaceState face;
  face.dy = 0.25;
  face.diffusivity = 0.03;
  const double pa = 0.3, qa = 0.5, pb = 0.2, qb = 0.6, s = 0.7;
  const double g = segrheo::pair_exchange_flux(pa, qa, pb, qb, s, face);
  // q drifts through p with -s: the same exchange seen from q.
  EXPECT_NEAR(segrheo::pair_exchange_flux(qa, pa, qb, pb, -s, face), -g, 1e-16);
  // No drift: interdiffusion D (f_q df_p/dy - f_p df_q/dy) -> (D/dy)(p_a q_b - p_b q_a).
  EXPECT_NEAR(segrheo::pair_exchange_flux(pa, qa, pb, qb, 0.0, face),
              face.diffusivity / face.dy * (pa * qb - pb * qa), 1e-16);
  // No diffusion: the donor-acceptor product of the cell the grains leave and the one they enter.
  segrheo::FaceState still = face;
  still.diffusivity = 0.0;
  EXPECT_DOUBLE_EQ(segrheo::pair_exchange_flux(pa, qa, pb, qb, s, still), s * pa * qb);
  EXPECT_DOUBLE_EQ(segrheo::pair_exchange_flux(pa, qa, pb, qb, -s, still), -s * pb * qa);
  // Steady when the ratio p/q grows across the face by e^Pe.
  const double pe = s * face.dy / face.diffusivity;
  EXPECT_NEAR(segrheo::pair_exchange_flux(0.2, 0.5, 0.2 * std::exp(pe) * 0.1 / 0.5, 0.1, s, face),
              0.0, 1e-15);
  // The derivatives against central differences.
  const auto d = segrheo::pair_exchange_flux_sensitivity(pa, qa, pb, qb, s, face);
  EXPECT_DOUBLE_EQ(d.flux, g);
  const double e = 1e-6;
  auto at = [&](std::array<double, 5> x) {
    return segrheo::pair_exchange_flux(x[0], x[1], x[2], x[3], x[4], face);
  };
  const std::array<double, 5> x0{pa, qa, pb, qb, s};
  const std::array<double, 5> analytic{d.p_a, d.q_a, d.p_b, d.q_b, d.speed};
  for (std::size_t k = 0; k < 5; ++k) {
    auto up = x0, down = x0;
    up[k] += e;
    down[k] -= e;
    EXPECT_NEAR(analytic[k], (at(up) - at(down)) / (2.0 * e), 1e-8) << k;
  }
}

// Random compositions (every fraction positive, summing to 1 per cell).
std::vector<double> random_state(const MulticomponentDae& dae, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.05, 1.0);
  std::vector<double> y(static_cast<std::size_t>(dae.size()));
  for (int c = 0; c < dae.cells(); ++c) {
    double sum = 0.0;
    for (int n = 0; n < dae.species(); ++n) sum += (y[dae.index(c, n)] = u(rng));
    for (int n = 0; n < dae.species(); ++n) y[dae.index(c, n)] /= sum;
  }
  return y;
}

TEST(MulticomponentDae, JacobianMatchesDifferencesAndKeepsBothInvariants) {
  for (const double density : {1.0, 2.5}) {
    const segrheo::Case scene = ternary(density, "solver: {cells: 12}\n");
    const segrheo::Closures closures = segrheo::build_closures(scene);
    const MulticomponentDae dae(scene, closures,
                                segrheo::Grid(segrheo::Grid::Kind::uniform, 12, 25.0));
    const std::vector<double> y = random_state(dae, 3);
    const int size = dae.size();
    std::vector<double> j(static_cast<std::size_t>(size * size), 0.0);
    dae.rate_jacobian(y.data(), [&](int row, int col, double v) {
      EXPECT_LE(row - col, dae.lower_bandwidth());
      EXPECT_LE(col - row, dae.upper_bandwidth());
      j[static_cast<std::size_t>(row * size + col)] += v;
    });
    double scale = 0.0;
    for (double v : j) scale = std::max(scale, std::abs(v));
    std::vector<double> up(y), down(y), r_up(y.size()), r_down(y.size());
    double worst = 0.0;
    for (int col = 0; col < size; ++col) {
      const double e = 1e-6;
      up[col] += e;
      down[col] -= e;
      ASSERT_TRUE(dae.rate(up.data(), r_up.data()));
      ASSERT_TRUE(dae.rate(down.data(), r_down.data()));
      up[col] = down[col] = y[col];
      for (int row = 0; row < size; ++row)
        worst = std::max(worst, std::abs(j[static_cast<std::size_t>(row * size + col)] -
                                         (r_up[row] - r_down[row]) / (2.0 * e)));
      // The invariants: per cell, the species' rates sum to 0; per species, the mass rate is 0.
      for (int c = 0; c < dae.cells(); ++c) {
        double sum = 0.0;
        for (int n = 0; n < dae.species(); ++n)
          sum += j[static_cast<std::size_t>(dae.index(c, n) * size + col)];
        EXPECT_NEAR(sum, 0.0, 1e-14 * scale);
      }
      for (int n = 0; n < dae.species(); ++n) {
        double mass = 0.0;
        for (int c = 0; c < dae.cells(); ++c)
          mass +=
              dae.grid().widths()[c] * j[static_cast<std::size_t>(dae.index(c, n) * size + col)];
        EXPECT_NEAR(mass, 0.0, 1e-14 * scale * 25.0);
      }
    }
    EXPECT_LT(worst, 1e-5 * scale) << "density " << density;
  }
}

// The pair (L in S) of a binary case: its segregation section's values of the pair model's keys
// that apply (k only with quadratic alpha).
segrheo::SpeciesPair binary_pair(const segrheo::Case& c) {
  const auto* model = segrheo::pair_segregation_fluxes().find(c.segregation.model);
  segrheo::SpeciesPair pair{1, 0, {}};
  const auto& p = c.segregation.parameters;
  for (const auto& spec : model->spec.pair_parameters) {
    if (segrheo::applies(spec, p) && p.reals.contains(spec.key))
      pair.values[spec.key] = p.real(spec.key);
  }
  return pair;
}

// Every shipped binary case of a flux with a pairwise form (any density ratio), and Fig. 2(a)'s
// scene with the Gray & Thornton flux and a constant D, solved as a mixture of two species by the
// multicomponent solver and by the binary steady solver with the same scheme (sg_pair): the same
// discrete problem, so the same profile to round-off.
TEST(Multicomponent, TwoSpeciesReproduceTheBinarySolverOverTheShippedCases) {
  int compared = 0;
  bool gray_thornton_compared = false;
  std::vector<segrheo::Case> cases;
  for (const auto& entry : std::filesystem::directory_iterator(SEGRHEO_SOURCE_DIR "/cases")) {
    if (entry.path().extension() != ".yaml") continue;
    cases.push_back(segrheo::load_case_file(entry.path().string()).value);
  }
  segrheo::Case gray_thornton =
      segrheo::load_case_file(SEGRHEO_SOURCE_DIR "/cases/fig2a_quadratic.yaml").value;
  gray_thornton.segregation = {"gray_thornton", {{{"segregation_speed", 0.02}}, {}}};
  gray_thornton.diffusion = {"constant", {{{"diffusivity", 0.05}}, {}}};
  cases.push_back(gray_thornton);
  for (segrheo::Case& c : cases) {
    if (c.mixture.multicomponent() ||
        segrheo::pair_segregation_fluxes().find(c.segregation.model) == nullptr ||
        (c.segregation.parameters.choices.contains("alpha") &&
         c.segregation.parameters.choice("alpha") == "constant"))
      continue;
    c.solver.method = "steady";
    c.solver.auto_method.clear();
    c.solver.scheme = "sg_pair";
    c.solver.extrapolation = "none";
    c.solver.momentum = "quasi_steady";
    c.solver.grid = "uniform";
    c.solver.cells = 100;
    c.solver.t_end = segrheo::SolverSettings{}.t_end;
    c.initial = {};
    c.output.times.clear();
    const segrheo::SolverResult binary = segrheo::solve_case(c);

    segrheo::Case two = c;
    const double ft = c.mixture.large_fraction;
    two.mixture.species = {{"small", 1.0, 1.0, 1.0 - ft},
                           {"large", c.mixture.size_ratio, c.mixture.density_ratio, ft}};
    two.mixture.pairs = {binary_pair(c)};
    const segrheo::Closures closures = segrheo::build_closures(two);
    const segrheo::SolverResult pairwise = segrheo::solve_multicomponent(two, closures);

    double df = 0.0, du = 0.0;
    for (std::size_t i = 0; i < binary.profile.size(); ++i) {
      df = std::max(df, std::abs(binary.profile.f_L[i] - pairwise.profile.f_L[i]));
      du = std::max(du, std::abs(binary.profile.u[i] - pairwise.profile.u[i]));
    }
    const double u_top = binary.profile.u.back();
    EXPECT_LT(df, 1e-11) << "case " << compared << ", " << c.segregation.model;
    EXPECT_LT(du, 1e-11 * u_top) << "case " << compared << ", " << c.segregation.model;
    if (c.segregation.model == "gray_thornton") gray_thornton_compared = true;
    EXPECT_NEAR(pairwise.profile.species[1].values.front(), binary.profile.f_L.front(), 1e-11);
    ++compared;
  }
  EXPECT_GE(compared, 21);  // the figure cases, literature and calibrated, the density cases
  EXPECT_TRUE(gray_thornton_compared);
}

// The rheology's own mean diameter in I, also for three or more species: with mean_diameter
// sauter, gammadot d_mix / sqrt(P) is the same in every cell for the Sauter mean of the cell's
// fractions (one density, so rho_p is uniform), and not for the volume mean; the N = 2 path with
// it reproduces the binary solver.
TEST(Multicomponent, TheSauterMeanEntersIForThreeSpeciesAndTwo) {
  std::string text = ternary_text(1.0, "solver: {method: steady}\n");
  const std::string rheology_end = "phi_slope: 0.1556}";
  text.replace(text.find(rheology_end), rheology_end.size(),
               "phi_slope: 0.1556, mean_diameter: sauter}");
  const segrheo::SolverResult r =
      segrheo::solve_case(segrheo::load_case_text(text, "<ternary, sauter>").value);
  ASSERT_EQ(r.profile.species.size(), 3U);
  const double d[3] = {1.0, 1.5, 2.0};
  auto invariant = [&](std::size_t i, bool sauter) {
    double mean = 0.0;
    for (std::size_t n = 0; n < 3; ++n) {
      const double f = r.profile.species[n].values[i];
      mean += sauter ? f / d[n] : f * d[n];
    }
    if (sauter) mean = 1.0 / mean;
    return r.profile.gammadot[i] * mean / std::sqrt(r.profile.P[i]);
  };
  double spread_sauter = 0.0, spread_volume = 0.0;
  for (std::size_t i = 0; i < r.profile.size(); ++i) {
    spread_sauter = std::max(spread_sauter, std::abs(invariant(i, true) / invariant(0, true) - 1));
    spread_volume =
        std::max(spread_volume, std::abs(invariant(i, false) / invariant(0, false) - 1));
  }
  EXPECT_LT(spread_sauter, 1e-12);
  EXPECT_GT(spread_volume, 1e-3);  // the layer segregates, so the two means differ in depth

  segrheo::Case c = segrheo::load_case_file(SEGRHEO_SOURCE_DIR "/cases/fig2a_quadratic.yaml").value;
  c.rheology.parameters.choices["mean_diameter"] = "sauter";
  c.solver.method = "steady";
  c.solver.auto_method.clear();
  c.solver.scheme = "sg_pair";
  c.solver.extrapolation = "none";
  c.solver.grid = "uniform";
  c.solver.cells = 100;
  const segrheo::SolverResult binary = segrheo::solve_case(c);
  segrheo::Case two = c;
  const double ft = c.mixture.large_fraction;
  two.mixture.species = {{"small", 1.0, 1.0, 1.0 - ft}, {"large", c.mixture.size_ratio, 1.0, ft}};
  two.mixture.pairs = {binary_pair(c)};
  const segrheo::Closures closures = segrheo::build_closures(two);
  const segrheo::SolverResult pairwise = segrheo::solve_multicomponent(two, closures);
  for (std::size_t i = 0; i < binary.profile.size(); ++i) {
    EXPECT_NEAR(binary.profile.f_L[i], pairwise.profile.f_L[i], 1e-11);
    EXPECT_NEAR(binary.profile.u[i], pairwise.profile.u[i], 1e-11 * binary.profile.u.back());
  }
}

TEST(Multicomponent, TernaryKeepsEveryMassAndTheSumToRoundOffInTimeAndAtSteadyState) {
  for (const double density : {1.0, 3.0}) {
    const segrheo::SolverResult transient =
        segrheo::solve_case(ternary(density, "solver: {method: transient}\n"));
    const segrheo::SolverResult steady =
        segrheo::solve_case(ternary(density, "solver: {method: steady}\n"));
    for (const auto* r : {&transient, &steady}) {
      EXPECT_EQ(r->summary_value("steady"), 1.0);
      EXPECT_LT(r->summary_value("max_mass_error"), 1e-13) << density;
      EXPECT_LT(r->summary_value("max_sum_error"), 1e-13) << density;
      // In [0, 1] to round-off at every recorded time (BDF keeps f >= 0 to its absolute
      // tolerance, 1e-16 by default here), exactly in the final profile.
      EXPECT_GT(r->summary_value("f_min"), -1e-16);
      EXPECT_LT(r->summary_value("f_max"), 1.0 + 1e-15);
      for (const auto& column : r->profile.species)
        for (const double f : column.values) {
          EXPECT_GE(f, 0.0);
          EXPECT_LE(f, 1.0);
        }
      EXPECT_LT(r->summary_value("steady_residual"), 1e-14);
      // Each species' mass is its fraction of the layer, f h (d_S), in the final profile.
      for (std::size_t n = 0; n < 3; ++n) {
        double mass = 0.0;
        for (double f : r->profile.species[n].values) mass += f * 25.0 / 100.0;
        EXPECT_NEAR(mass, (n == 2 ? 0.333333333333334 : 0.333333333333333) * 25.0, 1e-12);
      }
    }
    // Both end on the same discrete steady state (the transient's Newton finish).
    for (std::size_t n = 0; n < 3; ++n)
      for (std::size_t i = 0; i < steady.profile.size(); ++i)
        EXPECT_NEAR(transient.profile.species[n].values[i], steady.profile.species[n].values[i],
                    1e-10);
    // The time series: every species' centre of mass from h/2 at the start.
    ASSERT_GE(transient.series.rows.size(), 10U);
    EXPECT_NEAR(transient.series.rows.front()[1], 12.5, 1e-12);
    if (density == 1.0) {  // of one density, the species stack by size
      EXPECT_LT(steady.summary_value("centre_of_mass_small"),
                steady.summary_value("centre_of_mass_medium"));
      EXPECT_LT(steady.summary_value("centre_of_mass_medium"),
                steady.summary_value("centre_of_mass_large"));
    } else {  // three times as dense, the largest grains sink below the medium ones
      EXPECT_LT(steady.summary_value("centre_of_mass_large"),
                steady.summary_value("centre_of_mass_medium"));
    }
  }
}

// The steady balance J_n = 0 of every species reads f_n' = f_n V_n / D, V_n the species' net drift;
// with s_p ~ gammadot / (tan(theta) P) and D = b d_mix^2 gammadot the shear rate cancels, and in
// sigma = -ln(1 - y/h) (P ~ h - y for one density) the system is autonomous and regular up to the
// surface: d ln f_n / d sigma = W_n(f) = sum_p +-alpha0_p m_i (1 + k_p f_i) f_other /
// (c_p pi d_i tan(theta) phi rho_S b d_mix^2). Shot from the base on the two free base fractions
// so that the masses int f_n dy = h int f_n e^-sigma dsigma come out right (RK4).
struct Shooting {
  struct Pair {
    int i, j;
    double a, k;  // a = alpha0 m_i / (c pi d_i)
  };
  std::vector<double> d;
  std::vector<Pair> pairs;
  double denominator = 1.0;  // tan(theta) phi rho_S b
  double h = 25.0;

  [[nodiscard]] std::vector<double> rhs(const std::vector<double>& f) const {
    double dmix = 0.0, sum = 0.0;
    for (std::size_t n = 0; n < f.size(); ++n) {
      dmix += f[n] * d[n];
      sum += f[n];
    }
    dmix /= sum;
    std::vector<double> w(f.size(), 0.0);
    for (const Pair& p : pairs) {
      const double s = p.a * (1.0 + p.k * f[p.i]) / (denominator * dmix * dmix);
      w[p.i] += s * f[p.j];
      w[p.j] -= s * f[p.i];
    }
    for (std::size_t n = 0; n < f.size(); ++n) w[n] *= f[n];
    return w;
  }
  // f at the heights `ys` (increasing) and the masses, from base fractions f0.
  void integrate(std::vector<double> f, const std::vector<double>& ys,
                 std::vector<std::vector<double>>* at, std::vector<double>& masses) const {
    const double ds = 0.002, s_end = 40.0;
    masses.assign(f.size(), 0.0);
    std::size_t next = 0;
    auto step = [&](std::vector<double>& x, double dt) {
      auto add = [](std::vector<double> a, const std::vector<double>& b, double c) {
        for (std::size_t n = 0; n < a.size(); ++n) a[n] += c * b[n];
        return a;
      };
      const auto k1 = rhs(x), k2 = rhs(add(x, k1, dt / 2)), k3 = rhs(add(x, k2, dt / 2)),
                 k4 = rhs(add(x, k3, dt));
      for (std::size_t n = 0; n < x.size(); ++n)
        x[n] += dt / 6.0 * (k1[n] + 2.0 * k2[n] + 2.0 * k3[n] + k4[n]);
    };
    for (double s = 0.0; s < s_end - 1e-12; s += ds) {
      // Sample points inside this step: a partial step from s.
      while (at != nullptr && next < ys.size() && -std::log(1.0 - ys[next] / h) < s + ds) {
        std::vector<double> x = f;
        const double to = -std::log(1.0 - ys[next] / h);
        if (to > s) step(x, to - s);
        at->push_back(x);
        ++next;
      }
      std::vector<double> x = f;
      step(x, ds);
      // Mass by Simpson on [s, s + ds] with the midpoint from a half step.
      std::vector<double> mid = f;
      step(mid, ds / 2);
      for (std::size_t n = 0; n < f.size(); ++n)
        masses[n] +=
            h * ds / 6.0 *
            (f[n] * std::exp(-s) + 4.0 * mid[n] * std::exp(-s - ds / 2) + x[n] * std::exp(-s - ds));
      f = x;
    }
  }
};

// The layered starts of three species: the species stacked by size in bands of a third of the
// height (their centres at h/6, h/2 and 5h/6), every mass and the sum kept to round-off through
// the sharp start, the snapshots of output.times written with every species' column and each
// species' mass in them, and the same steady state as from the well-mixed start (it depends on
// the masses alone).
TEST(Multicomponent, LayeredTernaryStartsReachTheWellMixedStartsSteadyState) {
  const segrheo::SolverResult mixed =
      segrheo::solve_case(ternary(1.0, "solver: {method: transient}\n"));
  for (const std::string start : {"small_near_base", "large_near_base"}) {
    const segrheo::Case c =
        ternary(1.0, "solver: {method: transient}\ninitial: {composition: " + start +
                         "}\noutput: {times: [0, 50, 400]}\n");
    const segrheo::SolverResult r = segrheo::solve_case(c);
    ASSERT_GE(r.series.rows.size(), 10U);
    const auto& first = r.series.rows.front();  // t, y_cm_small, y_cm_medium, y_cm_large, ...
    const bool small_low = start == "small_near_base";
    EXPECT_NEAR(first[1], small_low ? 25.0 / 6.0 : 125.0 / 6.0, 1e-2) << start;
    EXPECT_NEAR(first[2], 12.5, 1e-2) << start;
    EXPECT_NEAR(first[3], small_low ? 125.0 / 6.0 : 25.0 / 6.0, 1e-2) << start;
    EXPECT_LT(r.summary_value("max_mass_error"), 1e-13) << start;
    EXPECT_LT(r.summary_value("max_sum_error"), 1e-13) << start;
    EXPECT_GT(r.summary_value("f_min"), -1e-15) << start;
    EXPECT_LT(r.summary_value("f_max"), 1.0 + 1e-15) << start;
    EXPECT_EQ(r.summary_value("steady"), 1.0) << start;
    ASSERT_EQ(r.snapshots.size(), 3U) << start;
    for (const auto& snap : r.snapshots) {
      ASSERT_EQ(snap.profile.species.size(), 3U);
      for (std::size_t n = 0; n < 3; ++n) {
        double mass = 0.0;
        for (double f : snap.profile.species[n].values) mass += f * 25.0 / 100.0;
        EXPECT_NEAR(mass, 25.0 / 3.0, 1e-10) << start << " t = " << snap.time;
      }
    }
    // The start is the first snapshot: pure bands away from their edges.
    const auto& bottom = r.snapshots.front().profile.species[small_low ? 0 : 2].values;
    EXPECT_EQ(bottom.front(), 1.0);
    EXPECT_EQ(bottom.back(), 0.0);
    for (std::size_t n = 0; n < 3; ++n)
      for (std::size_t i = 0; i < r.profile.size(); ++i)
        EXPECT_NEAR(r.profile.species[n].values[i], mixed.profile.species[n].values[i], 1e-8)
            << start << " species " << n << " cell " << i;
  }
}

// Newton's method on two unknowns with a forward-difference Jacobian: the base fractions of a
// shooting solution that give two species their masses.
template <class F>
std::array<double, 2> newton_2d(const F& residual_of, std::array<double, 2> z) {
  for (int it = 0; it < 30; ++it) {
    const auto r = residual_of(z);
    if (std::max(std::abs(r[0]), std::abs(r[1])) < 1e-11) break;
    double jac[2][2];
    for (int c = 0; c < 2; ++c) {
      auto zz = z;
      zz[static_cast<std::size_t>(c)] += 1e-7;
      const auto r1 = residual_of(zz);
      jac[0][c] = (r1[0] - r[0]) / 1e-7;
      jac[1][c] = (r1[1] - r[1]) / 1e-7;
    }
    const double det = jac[0][0] * jac[1][1] - jac[0][1] * jac[1][0];
    z[0] -= (jac[1][1] * r[0] - jac[0][1] * r[1]) / det;
    z[1] -= (-jac[1][0] * r[0] + jac[0][0] * r[1]) / det;
  }
  return z;
}

// The largest |f_n - reference_n| over the cells and the three species.
template <class Row>
double max_species_error(const segrheo::SolverResult& r, const std::vector<Row>& reference) {
  double e = 0.0;
  for (std::size_t i = 0; i < r.profile.size(); ++i)
    for (std::size_t n = 0; n < 3; ++n)
      e = std::max(e, std::abs(r.profile.species[n].values[i] - reference[i][n]));
  return e;
}

// Errors at 50, 100, 200, 400 cells falling at second order, the finest below 1e-4.
void expect_second_order(const std::vector<double>& errors) {
  for (std::size_t k = 1; k < errors.size(); ++k) {
    const double order = std::log2(errors[k - 1] / errors[k]);
    EXPECT_GT(order, 1.8) << "cells " << (50 << k) << " error " << errors[k];
    EXPECT_LT(order, 2.3) << "cells " << (50 << k) << " error " << errors[k];
  }
  EXPECT_LT(errors.back(), 1e-4);
}

TEST(Multicomponent, SteadyTernaryConvergesAtSecondOrderToTheShootingSolution) {
  const segrheo::Case base = ternary(1.0, "solver: {method: steady}\n");
  const segrheo::Closures closures = segrheo::build_closures(base);
  const double theta = base.flow.inclination_rad();
  const double i_steady = closures.rheology->inertial_number_at(std::tan(theta));
  const double phi = closures.rheology->packing_fraction(i_steady).value;
  Shooting shot;
  shot.d = {1.0, 1.5, 2.0};
  shot.denominator = std::tan(theta) * phi * segrheo::kParticleDensity * 0.0466;
  // (intruder, bed, m_N in units of the bed grain's mass, k, c)
  const std::array<std::array<double, 5>, 3> pairs{
      {{1, 0, 4.454, 1.5, 3.074}, {2, 0, 10.88, 2.0, 2.765}, {2, 1, 2.876, 1.5, 3.074}}};
  for (const auto& p : pairs) {
    const double di = shot.d[static_cast<std::size_t>(p[0])];
    const double dj = shot.d[static_cast<std::size_t>(p[1])];
    const double mi = di * di * di, mj = dj * dj * dj;
    shot.pairs.push_back({static_cast<int>(p[0]), static_cast<int>(p[1]),
                          (p[2] * mj / mi - 1.0) * mi / (p[4] * std::numbers::pi * di), p[3]});
  }
  const double target = 25.0 / 3.0;
  // Newton on (ln f_small(0), ln f_medium(0)) for the two masses (the third follows).
  auto masses_of = [&](const std::array<double, 2>& x) {
    std::vector<double> f0{std::exp(x[0]), std::exp(x[1]), 1.0 - std::exp(x[0]) - std::exp(x[1])};
    std::vector<double> m;
    shot.integrate(f0, {}, nullptr, m);
    return std::array<double, 2>{m[0] - target, m[1] - target};
  };
  const std::array<double, 2> z = newton_2d(masses_of, {std::log(0.8), std::log(0.18)});
  const auto residual = masses_of(z);
  ASSERT_LT(std::max(std::abs(residual[0]), std::abs(residual[1])), 1e-9);

  std::vector<double> errors;
  for (const int cells : {50, 100, 200, 400}) {
    segrheo::Case c = base;
    c.solver.cells = cells;
    const segrheo::SolverResult r = segrheo::solve_case(c);
    std::vector<std::vector<double>> reference;
    std::vector<double> masses;
    shot.integrate({std::exp(z[0]), std::exp(z[1]), 1.0 - std::exp(z[0]) - std::exp(z[1])},
                   r.profile.y, &reference, masses);
    ASSERT_EQ(reference.size(), r.profile.size());
    errors.push_back(max_species_error(r, reference));
  }
  expect_second_order(errors);
  std::printf("ternary steady vs shooting, max |df| at 50..400 cells: %.3g %.3g %.3g %.3g\n",
              errors[0], errors[1], errors[2], errors[3]);
}

// The multi-component Gray & Thornton flux (Gray & Ancey 2011) with one constant D: the steady
// state has every species' flux zero, f_i' = f_i sum_j S_ij f_j / D (S_ji = -S_ij), integrated here
// by RK4 in y with the base fractions that give each species its mass; the FV steady solution
// converges to it at second order.
TEST(Multicomponent, GrayThorntonTernaryConvergesAtSecondOrderToItsShootingSolution) {
  const std::string text =
      std::string(segrheo::testing::kGrayThorntonTernaryCaseText) + "solver: {method: steady}\n";
  const segrheo::Case base = segrheo::load_case_text(text, "<gray-thornton ternary>").value;
  const double h = 25.0, d = 0.05;
  const double s01 = 0.01, s02 = 0.025, s12 = 0.012;  // S_ij, i the larger
  auto rhs = [&](const std::array<double, 3>& f) {
    return std::array<double, 3>{f[0] * (-s01 * f[1] - s02 * f[2]) / d,
                                 f[1] * (s01 * f[0] - s12 * f[2]) / d,
                                 f[2] * (s02 * f[0] + s12 * f[1]) / d};
  };
  // RK4 from the base; f at the heights ys and each species' integral over the layer.
  auto integrate = [&](std::array<double, 3> f, const std::vector<double>& ys,
                       std::vector<std::array<double, 3>>* at) {
    const int steps = 20000;
    const double dy = h / steps;
    std::array<double, 3> mass{};
    std::size_t next = 0;
    auto step = [&](std::array<double, 3> x, double dt) {
      auto add = [](std::array<double, 3> a, const std::array<double, 3>& b, double c) {
        for (std::size_t n = 0; n < 3; ++n) a[n] += c * b[n];
        return a;
      };
      const auto k1 = rhs(x), k2 = rhs(add(x, k1, dt / 2)), k3 = rhs(add(x, k2, dt / 2)),
                 k4 = rhs(add(x, k3, dt));
      for (std::size_t n = 0; n < 3; ++n)
        x[n] += dt / 6.0 * (k1[n] + 2 * k2[n] + 2 * k3[n] + k4[n]);
      return x;
    };
    for (int k = 0; k < steps; ++k) {
      const double y = k * dy;
      while (at != nullptr && next < ys.size() && ys[next] < y + dy)
        at->push_back(step(f, ys[next] - y)), ++next;
      const auto mid = step(f, dy / 2), end = step(f, dy);
      for (std::size_t n = 0; n < 3; ++n) mass[n] += dy / 6.0 * (f[n] + 4 * mid[n] + end[n]);
      f = end;
    }
    while (at != nullptr && next < ys.size()) at->push_back(f), ++next;
    return mass;
  };
  // Newton on (ln f_medium(0), ln f_large(0)), both small at the base, for their masses.
  const double target = h / 3.0;
  auto base_of = [](const std::array<double, 2>& x) {
    return std::array<double, 3>{1.0 - std::exp(x[0]) - std::exp(x[1]), std::exp(x[0]),
                                 std::exp(x[1])};
  };
  auto masses_of = [&](const std::array<double, 2>& x) {
    const auto m = integrate(base_of(x), {}, nullptr);
    return std::array<double, 2>{m[1] - target, m[2] - target};
  };
  const std::array<double, 2> z = newton_2d(masses_of, {std::log(0.05), std::log(0.001)});
  const auto residual = masses_of(z);
  ASSERT_LT(std::max(std::abs(residual[0]), std::abs(residual[1])), 1e-9);
  const std::array<double, 3> f0 = base_of(z);

  std::vector<double> errors;
  for (const int cells : {50, 100, 200, 400}) {
    segrheo::Case c = base;
    c.solver.cells = cells;
    const segrheo::SolverResult r = segrheo::solve_case(c);
    std::vector<std::array<double, 3>> reference;
    integrate(f0, r.profile.y, &reference);
    ASSERT_EQ(reference.size(), r.profile.size());
    errors.push_back(max_species_error(r, reference));
  }
  expect_second_order(errors);
  std::printf(
      "Gray-Thornton ternary steady vs shooting, max |df| at 50..400 cells: %.3g %.3g %.3g "
      "%.3g\n",
      errors[0], errors[1], errors[2], errors[3]);
}

}  // namespace
