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
#include <map>
#include <random>
#include <string>
#include <vector>

#include "segrheo/dae/multicomponent_dae.hpp"
#include "segrheo/dae/multicomponent_solver.hpp"
#include "segrheo/fv/pair_exchange_flux.hpp"
#include "segrheo/io/case_loader.hpp"
#include "segrheo/study/case_runner.hpp"
#include "segrheo/units.hpp"

namespace {

using segrheo::MulticomponentDae;

// The ternary of cases/ternary_equal_volumes.yaml with the calibration's values written out; the
// large species' density (relative to the small's) and extra text replaceable.
std::string ternary_text(double large_density = 1.0, const std::string& solver = "") {
  return R"(
mixture:
  species:
    - {name: small, diameter: 1}
    - {name: medium, diameter: 1.5}
    - {name: large, diameter: 2, density: )" +
         std::to_string(large_density) + R"(}
  fractions: [0.333333333333333, 0.333333333333333, 0.333333333333334]
flow: {inclination_deg: 25, height: 25}
segregation:
  model: force_based
  alpha: quadratic
  drag_coefficient: 3.074
  pairs:
    - {intruder: medium, bed: small, neutral_mass: 4.454, k: 1.5}
    - {intruder: large, bed: small, neutral_mass: 10.88, k: 2, drag_coefficient: 2.765}
    - {intruder: large, bed: medium, neutral_mass: 2.876, k: 1.5}
diffusion: {b: 0.0466}
rheology: {mu_s: 0.3715, mu_2: 0.9214, I_0: 0.8466, phi_max: 0.5889, phi_slope: 0.1556}
)" + solver;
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
    const segrheo::Case c = ternary(density, "solver: {cells: 12}\n");
    const segrheo::Closures closures = segrheo::build_closures(c);
    const MulticomponentDae dae(c, closures, segrheo::Grid(segrheo::Grid::Kind::uniform, 12, 25.0));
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

}  // namespace
