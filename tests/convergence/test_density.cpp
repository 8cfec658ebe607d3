// Grains that differ in density as well as size (mixture.density_ratio R = rho_L / rho_S): the
// pressure is summed from the surface through rho_p(f) = rho_S (1 + (R - 1) f), so each face
// flux depends on every cell above it (docs/design-composition.md, "Density differences").
// Checked here: the O(N) solve of the tridiagonal-plus-upper Jacobian against a dense solve; the
// exact Jacobian against difference quotients for every closure; the steady solver at second order
// against an independent shooting solution of the steady balance in (logit f, P, u); the transient
// integrators (mass to round-off, RODAS3 against IDA, the steady state reached); R -> 1 continuous
// with the equal-density code; and the physics: heavy grains of one size sink, light ones rise, and
// a large species whose mass R r^3 equals the neutral mass m_N(r) does not segregate, the sign of
// the segregation changing across that balance.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "../unit/closure_examples.hpp"
#include "../unit/fig2a_case_text.hpp"
#include "segrheo/closures/registry.hpp"
#include "segrheo/dae/rate_jacobian.hpp"
#include "segrheo/dae/segregation_dae.hpp"
#include "segrheo/dae/transient_solver.hpp"
#include "segrheo/fv/face_flux.hpp"
#include "segrheo/io/case_loader.hpp"
#include "segrheo/study/case_runner.hpp"

namespace {

using segrheo::RateJacobian;
using segrheo::SegregationDae;

std::string round_trip(double v) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

// The Fig. 2(a) scene with a density ratio and, optionally, other replacements of its text.
segrheo::Case scene(double density_ratio, const std::string& extra = "",
                    const std::string& mixture = "size_ratio: 1.5, large_fraction: 0.5",
                    const std::string& neutral_mass = "4.85") {
  std::string text = segrheo::testing::kFig2aCaseText;
  auto replace = [&](const std::string& from, const std::string& to) {
    text.replace(text.find(from), from.size(), to);
  };
  replace("mixture: {size_ratio: 1.5, large_fraction: 0.5}",
          "mixture: {" + mixture + ", density_ratio: " + round_trip(density_ratio) + "}");
  replace("neutral_mass: 4.85", "neutral_mass: " + neutral_mass);
  return segrheo::load_case_text(text + extra, "<density>").value;
}

std::vector<std::vector<double>> dense(const RateJacobian& j) {
  const std::size_t n = j.diagonal.size();
  std::vector<std::vector<double>> m(n, std::vector<double>(n, 0.0));
  for (std::size_t i = 0; i < n; ++i) {
    m[i][i] = j.diagonal[i];
    if (i > 0) m[i][i - 1] = j.lower[i];
    if (i + 1 < n) m[i][i + 1] = j.upper[i];
    if (j.has_upper_part())
      for (std::size_t k = i + 1; k < n; ++k) m[i][k] += j.row[i] * j.column[k];
  }
  return m;
}

TEST(RateJacobian, ShiftedFactorSolvesTheTridiagonalPlusUpperSystem) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const bool upper_part : {false, true}) {
    const std::size_t n = 17;
    RateJacobian j;
    j.reset(n, upper_part);
    for (std::size_t i = 0; i < n; ++i) {
      j.lower[i] = u(rng);
      j.upper[i] = u(rng);
      j.diagonal[i] = -4.0 + u(rng);
      if (upper_part) {
        j.row[i] = 0.5 * u(rng);
        j.column[i] = 0.5 * u(rng);
      }
    }
    const double shift = 1.3;
    const segrheo::ShiftedJacobianFactor factor(shift, j);
    std::vector<double> b(n), x(n);
    for (auto& v : b) v = u(rng);
    x = b;
    factor.solve(x);
    const auto m = dense(j);
    double worst = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      double row = shift * x[i];
      for (std::size_t k = 0; k < n; ++k) row -= m[i][k] * x[k];
      worst = std::max(worst, std::abs(row - b[i]));
    }
    std::printf("  %s: max |(s I - J) x - b| = %.1e\n",
                upper_part ? "with upper part" : "tridiagonal", worst);
    EXPECT_LT(worst, 1e-13);
  }
}

// The rate's Jacobian, exact, against central differences of the rate (Richardson-extrapolated),
// for every segregation flux x diffusivity x mean diameter, R = 0.5 and 2: the whole dense matrix,
// so nothing outside the tridiagonal-plus-upper pattern is missed.
TEST(DensityJacobian, ExactAgainstDifferenceQuotientsForEveryClosure) {
  double worst_all = 0.0;
  for (const double ratio : {0.5, 2.0}) {
    segrheo::Case c = scene(ratio);
    c.solver.cells = 14;
    const segrheo::CaseContext context = c.context();
    for (const auto& seg : segrheo::segregation_fluxes().entries()) {
      for (const auto& diff : segrheo::diffusivities().entries()) {
        for (const std::string mean : {"volume", "sauter"}) {
          for (const std::string grid : {"uniform", "clustered"}) {
            c.solver.grid = grid;
            segrheo::Closures closures;
            closures.segregation =
                seg.make(segrheo::testing::example_parameters(seg.spec, "quadratic"), context);
            closures.diffusion =
                diff.make(segrheo::testing::example_parameters(diff.spec), context);
            const auto& rheo = *segrheo::rheologies().find("mu_I");
            closures.rheology =
                rheo.make(segrheo::testing::example_parameters(rheo.spec, mean), context);
            const auto scheme = segrheo::make_face_flux_scheme(c.solver.scheme);
            const segrheo::Grid g(segrheo::Grid::parse(grid), c.solver.cells, c.flow.height,
                                  c.solver.stretching);
            const SegregationDae dae(c, closures, g, *scheme,
                                     SegregationDae::Momentum::quasi_steady);
            ASSERT_TRUE(dae.variable_density());
            const int n = g.cells();
            std::vector<double> f(static_cast<std::size_t>(n));
            for (int i = 0; i < n; ++i)
              f[static_cast<std::size_t>(i)] =
                  0.02 + 0.96 / (1.0 + std::exp(-8.0 * ((i + 0.5) / n - 0.55)));
            std::vector<double> rate;
            RateJacobian j;
            dae.rate_and_jacobian(0.0, f.data(), rate, j);
            const auto exact = dense(j);
            auto central = [&](std::size_t col, double h) {
              std::vector<double> y = f;
              y[col] = f[col] + h;
              const auto plus = dae.composition_rate(0.0, y);
              y[col] = f[col] - h;
              const auto minus = dae.composition_rate(0.0, y);
              std::vector<double> d(plus.size());
              for (std::size_t i = 0; i < d.size(); ++i) d[i] = (plus[i] - minus[i]) / (2.0 * h);
              return d;
            };
            double scale = 0.0, worst = 0.0;
            std::vector<std::vector<double>> fd(static_cast<std::size_t>(n));
            for (std::size_t col = 0; col < f.size(); ++col) {
              const double h = 1e-3 * std::min(f[col], 1.0 - f[col]);
              const auto coarse = central(col, h), fine = central(col, 0.5 * h);
              fd[col].resize(f.size());
              for (std::size_t i = 0; i < f.size(); ++i) {
                fd[col][i] = (4.0 * fine[i] - coarse[i]) / 3.0;
                scale = std::max(scale, std::abs(fd[col][i]));
              }
            }
            for (std::size_t i = 0; i < f.size(); ++i)
              for (std::size_t col = 0; col < f.size(); ++col)
                worst = std::max(worst, std::abs(exact[i][col] - fd[col][i]) / scale);
            EXPECT_LT(worst, 1e-7) << "R = " << ratio << " " << seg.spec.name << " "
                                   << diff.spec.name << " " << mean << " " << grid;
            worst_all = std::max(worst_all, worst);
          }
        }
      }
    }
  }
  std::printf(
      "  every flux x diffusivity x mean x grid, R = 0.5 and 2: max deviation %.1e of the "
      "largest entry\n",
      worst_all);
}

double logistic(double z) { return 1.0 / (1.0 + std::exp(-z)); }

// The steady balance of the force-based flux with D = b d_mix^2 gammadot, integrated
// independently of the finite volumes: with zero net flux the logit z = ln(f / (1 - f)) obeys
//   z_y = v_L / ((1 - f) D) = alpha0 (1 + k f) R r^2 cos(theta) / (c pi b d_mix^2 tan(theta) P)
// (gammadot cancels between eta = tau / gammadot and D), P_y = -phi rho_S (1 + (R - 1) f) g cos,
// and the quasi-steady velocity u_y = I sqrt(P / rho_p(f)) / d_mix. P(0) is the whole weight,
// phi rho_S g cos(theta) h (1 + (R - 1) f_T); z(0) is shot until P(h) = 0, i.e. the mass is f_T h.
class ShootingReference {
 public:
  ShootingReference(double density_ratio, double size_ratio, double neutral_mass)
      : ratio_(density_ratio),
        r_(size_ratio),
        alpha0_(neutral_mass / (density_ratio * r_ * r_ * r_) - 1.0) {
    double lo = -60.0, hi = 60.0;
    for (int it = 0; it < 70; ++it) {
      const double mid = 0.5 * (lo + hi);
      // P(h) > 0: the layer weighs too little, i.e. too few large grains if they are the heavier.
      ((integrate(mid) > 0.0) == (ratio_ < 1.0) ? hi : lo) = mid;
    }
    (void)integrate(0.5 * (lo + hi));
  }
  // f and u at y, linear between the fine nodes (whose spacing is far below the grids').
  [[nodiscard]] double f(double y) const { return interpolate(f_, y); }
  [[nodiscard]] double u(double y) const { return interpolate(u_, y); }

 private:
  static constexpr int kSteps = 50000;
  static constexpr double kH = 25.0, kT = 0.5, kK = 1.5, kC = 3.0, kB = 0.042;
  [[nodiscard]] double interpolate(const std::vector<double>& v, double y) const {
    const double dy = kH / kSteps;
    const int i = std::min(kSteps - 1, static_cast<int>(y / dy));
    const double s = (y - i * dy) / dy;
    return (1.0 - s) * v[static_cast<std::size_t>(i)] + s * v[static_cast<std::size_t>(i + 1)];
  }
  // RK4 in (z, P, u); returns P(h).
  double integrate(double z0) {
    const double theta = 25.0 * std::numbers::pi / 180.0;
    const double tan_t = std::tan(theta), cos_t = std::cos(theta);
    const double i_s = 0.279 * (tan_t - 0.382) / (0.643 - tan_t);
    const double phi = 0.6 - 0.31 * i_s;
    const double rho_s = 6.0 / std::numbers::pi;
    struct State {
      double z, p, u;
    };
    auto rate = [&](const State& s) {
      const double f = logistic(s.z);
      const double d = 1.0 + (r_ - 1.0) * f;
      const double rho = rho_s * (1.0 + (ratio_ - 1.0) * f);
      const double p = std::max(s.p, 1e-300);
      return State{alpha0_ * (1.0 + kK * f) * ratio_ * r_ * r_ * cos_t /
                       (kC * std::numbers::pi * kB * d * d * tan_t * p),
                   -phi * rho * cos_t, i_s * std::sqrt(p / rho) / d};
    };
    const double dy = kH / kSteps;
    State s{z0, phi * rho_s * cos_t * kH * (1.0 + (ratio_ - 1.0) * kT), 0.0};
    f_.assign(kSteps + 1, 0.0);
    u_.assign(kSteps + 1, 0.0);
    f_[0] = logistic(s.z);
    for (int i = 0; i < kSteps; ++i) {
      auto add = [](const State& a, const State& b, double w) {
        return State{a.z + w * b.z, a.p + w * b.p, a.u + w * b.u};
      };
      const State k1 = rate(s), k2 = rate(add(s, k1, 0.5 * dy)), k3 = rate(add(s, k2, 0.5 * dy)),
                  k4 = rate(add(s, k3, dy));
      s = State{s.z + dy / 6.0 * (k1.z + 2 * k2.z + 2 * k3.z + k4.z),
                s.p + dy / 6.0 * (k1.p + 2 * k2.p + 2 * k3.p + k4.p),
                s.u + dy / 6.0 * (k1.u + 2 * k2.u + 2 * k3.u + k4.u)};
      f_[static_cast<std::size_t>(i + 1)] = logistic(s.z);
      u_[static_cast<std::size_t>(i + 1)] = s.u;
      if (s.p < 0.0) return s.p;  // the grains' weight ran out below the surface
    }
    return s.p;
  }

  double ratio_, r_, alpha0_;
  std::vector<double> f_, u_;
};

TEST(DensitySteady, ConvergesAtSecondOrderToTheShootingSolution) {
  for (const double ratio : {0.7, 1.25}) {
    const ShootingReference exact(ratio, 1.5, 4.85);
    const segrheo::Case c = scene(ratio);
    EXPECT_EQ(c.solver.method, "steady") << c.solver.method_reason;
    std::vector<double> ef, eu;
    for (int n : {100, 200, 400, 800}) {
      segrheo::Case run = c;
      run.solver.cells = n;
      const auto r = segrheo::solve_case(run);
      double worst_f = 0.0, worst_u = 0.0;
      for (std::size_t i = 0; i < r.profile.size(); ++i) {
        worst_f = std::max(worst_f, std::abs(r.profile.f_L[i] - exact.f(r.profile.y[i])));
        worst_u = std::max(worst_u, std::abs(r.profile.u[i] - exact.u(r.profile.y[i])));
      }
      ef.push_back(worst_f);
      eu.push_back(worst_u);
      EXPECT_LT(r.summary_value("steady_residual"), 1e-12);
      EXPECT_LT(std::abs(r.summary_value("mass_error")), 1e-12);
    }
    const double order_f = std::log2(ef[2] / ef[3]), order_u = std::log2(eu[2] / eu[3]);
    std::printf(
        "  R = %.2f: N = 100..800 max |f - f_exact| %.2e %.2e %.2e %.2e (order %.2f), "
        "max |u - u_exact| %.2e .. %.2e (order %.2f)\n",
        ratio, ef[0], ef[1], ef[2], ef[3], order_f, eu[0], eu[3], order_u);
    EXPECT_NEAR(order_f, 2.0, 0.25);
    EXPECT_GT(order_u, 1.75);
    EXPECT_LT(ef[3], 1e-4);
  }
}

TEST(DensityTransient, ConservesMassAndReachesTheSteadyStateWithEitherIntegrator) {
  const std::string transient =
      "solver: {method: transient, cells: 60, rtol: 1e-6, newton_finish: false}\n"
      "output: {times: [200]}\n";
  segrheo::Case rodas = scene(2.0, transient);
  rodas.solver.integrator = "rodas3";
  segrheo::Case ida = rodas;
  ida.solver.integrator = "ida";
  const auto a = segrheo::solve_case(rodas);
  const auto b = segrheo::solve_case(ida);
  segrheo::Case steady_case = scene(2.0, "solver: {method: steady, cells: 60}\n");
  const auto s = segrheo::solve_case(steady_case);
  ASSERT_EQ(a.snapshots.size(), 1U);
  ASSERT_EQ(b.snapshots.size(), 1U);
  double snapshot = 0.0, to_steady = 0.0;
  for (std::size_t i = 0; i < a.profile.size(); ++i) {
    snapshot =
        std::max(snapshot, std::abs(a.snapshots[0].profile.f_L[i] - b.snapshots[0].profile.f_L[i]));
    to_steady = std::max(to_steady, std::abs(a.profile.f_L[i] - s.profile.f_L[i]));
  }
  std::printf(
      "  R = 2, 60 cells: max mass error RODAS3 %.1e, IDA %.1e; |RODAS3 - IDA| at t = 200 "
      "%.1e; RODAS3 at its end against the steady solver %.1e\n",
      a.summary_value("max_mass_error"), b.summary_value("max_mass_error"), snapshot, to_steady);
  EXPECT_LT(a.summary_value("max_mass_error"), 1e-12);
  EXPECT_LT(b.summary_value("max_mass_error"), 1e-10);
  EXPECT_LT(snapshot, 1e-4);
  EXPECT_EQ(a.summary_value("steady"), 1.0);
  EXPECT_LT(to_steady, 1e-5);
}

// Inertial momentum with a density difference (IDA with difference quotients: each face's P sums
// the cells above, or P is an unknown per cell with dilatancy): from rest on the steady
// composition of R = 2, the flow relaxes to the quasi-steady velocity and pressure of the
// composition it has at the end (which the transport has moved a little meanwhile). Without
// dilatancy P is the same sum; with it, P comes from phi(I) cell by cell, whose I sees the density
// jump across a cell at second order in the grid.
struct InertialDeviation {
  double u = 0.0, p = 0.0, mass = 0.0;
};

InertialDeviation inertial_against_quasi_steady(int cells, bool dilatant) {
  const segrheo::Case steady_case =
      scene(2.0, "solver: {method: steady, cells: " + std::to_string(cells) + "}\n");
  const auto steady = segrheo::solve_case(steady_case);
  segrheo::Case c = steady_case;
  c.solver.method = "transient";
  c.solver.momentum = "inertial";
  c.solver.dilatancy = dilatant;
  c.solver.rtol = 1e-8;
  c.solver.atol = 1e-10;
  c.solver.t_end = 2000.0;  // as for equal densities (tests/convergence/test_transient.cpp)
  c.initial.composition = "from_file";
  const auto closures = segrheo::build_closures(c);
  const segrheo::InitialProfile from{steady.profile.y, steady.profile.f_L, {}};
  const auto r = segrheo::solve_transient(c, closures, from);
  const auto& p = r.profile;
  const auto scheme = segrheo::make_face_flux_scheme(c.solver.scheme);
  const segrheo::Grid grid(segrheo::Grid::parse(c.solver.grid), c.solver.cells, c.flow.height,
                           c.solver.stretching);
  const SegregationDae quasi(c, closures, grid, *scheme, SegregationDae::Momentum::quasi_steady);
  const segrheo::Profile q = quasi.profile(p.f_L.data());
  InertialDeviation d;
  for (std::size_t i = 0; i < p.size(); ++i) {
    d.u = std::max(d.u, std::abs(p.u[i] - q.u[i]) / q.u.back());
    d.p = std::max(d.p, std::abs(p.P[i] - q.P[i]) / q.P[0]);
  }
  d.mass = r.summary_value("max_mass_error");
  std::printf(
      "  R = 2, inertial%s from rest, %d cells, t = %g: max |u - u_qs| / u_top %.1e, max "
      "|P - P_qs| / P(0) %.1e; mass error %.1e\n",
      dilatant ? " + dilatancy" : "", cells, r.summary_value("t_final"), d.u, d.p, d.mass);
  return d;
}

TEST(DensityInertial, RelaxesFromRestToTheQuasiSteadyFlowOfItsComposition) {
  const InertialDeviation plain = inertial_against_quasi_steady(100, false);
  EXPECT_LT(plain.u, 1e-4);
  EXPECT_LT(plain.p, 1e-14);
  EXPECT_LT(plain.mass, 1e-12);
  const InertialDeviation coarse = inertial_against_quasi_steady(100, true);
  const InertialDeviation fine = inertial_against_quasi_steady(200, true);
  EXPECT_GT(std::log2(coarse.p / fine.p), 1.8);
  EXPECT_GT(std::log2(coarse.u / fine.u), 1.8);
  EXPECT_LT(fine.p, 2e-5);
  EXPECT_LT(fine.u, 3e-4);
  EXPECT_LT(fine.mass, 1e-12);
}

TEST(DensityRatio, OneIsContinuousWithTheEqualDensityCode) {
  // R = 1 + 1e-9 runs the summed-pressure path; R = 1 the precomputed one.
  const auto equal = segrheo::solve_case(scene(1.0, "solver: {method: steady}\n"));
  const auto near = segrheo::solve_case(scene(1.0 + 1e-9, "solver: {method: steady}\n"));
  double worst_f = 0.0, worst_u = 0.0;
  for (std::size_t i = 0; i < equal.profile.size(); ++i) {
    worst_f = std::max(worst_f, std::abs(equal.profile.f_L[i] - near.profile.f_L[i]));
    worst_u = std::max(worst_u, std::abs(equal.profile.u[i] - near.profile.u[i]));
  }
  std::printf("  R = 1 + 1e-9 against R = 1: max |df| %.1e, max |du| %.1e\n", worst_f, worst_u);
  EXPECT_LT(worst_f, 1e-7);
  EXPECT_LT(worst_u, 1e-6);
}

double centre_of_mass_offset(const segrheo::Case& c) {
  const auto r = segrheo::solve_case(c);
  return r.summary_value("large_centre_of_mass") - 0.5 * c.flow.height;
}

TEST(DensityRatio, HeavyGrainsOfOneSizeSinkAndLightOnesRise) {
  const std::string mix = "size_ratio: 1, large_fraction: 0.5";
  const double heavy = centre_of_mass_offset(scene(2.0, "", mix, "1"));
  const double light = centre_of_mass_offset(scene(0.5, "", mix, "1"));
  std::printf("  r = 1: centre of mass of species L minus h/2: R = 2 %+.3f, R = 0.5 %+.3f d_S\n",
              heavy, light);
  EXPECT_LT(heavy, -1.0);
  EXPECT_GT(light, 1.0);
  // Grains of one size and one density: nothing to segregate, and m_N = 1 is refused as such.
  EXPECT_THROW((void)scene(1.0, "", mix, "1"), std::exception);
}

TEST(DensityRatio, SizeAndDensityBalanceWhereTheMassEqualsTheNeutralMass) {
  // r = 1.5, m_N = 4.85: R r^3 = m_N at R = 4.85 / 3.375 = 1.437.
  const double balance = 4.85 / 3.375;
  std::vector<double> offsets;
  for (const double ratio : {1.0, 1.3, balance, 1.6, 2.0})
    offsets.push_back(centre_of_mass_offset(scene(ratio)));
  std::printf(
      "  r = 1.5, m_N = 4.85: centre of mass minus h/2 at R = 1, 1.3, %.4f, 1.6, 2: %+.3f "
      "%+.3f %+.1e %+.3f %+.3f d_S\n",
      balance, offsets[0], offsets[1], offsets[2], offsets[3], offsets[4]);
  EXPECT_GT(offsets[0], offsets[1]);
  EXPECT_GT(offsets[1], 0.1);
  EXPECT_LT(std::abs(offsets[2]), 1e-8);
  EXPECT_LT(offsets[3], -0.1);
  EXPECT_GT(offsets[3], offsets[4]);
}

}  // namespace
