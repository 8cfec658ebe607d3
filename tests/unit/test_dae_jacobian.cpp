// The transient solver's Jacobians: the exact tridiagonal Jacobian of the quasi-steady system,
// for every closure of the registry and every face-flux scheme, against central differences of
// the residual; and the declared bandwidths of every momentum mode against the band that the
// residual's difference quotients actually fill.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "closure_examples.hpp"
#include "fig2a_case_text.hpp"
#include "segrheo/closures/registry.hpp"
#include "segrheo/dae/segregation_dae.hpp"
#include "segrheo/fv/face_flux.hpp"
#include "segrheo/io/case_loader.hpp"

namespace {

using segrheo::SegregationDae;
using segrheo::testing::example_parameters;

const char* const kFig2a = segrheo::testing::kFig2aCaseText;

segrheo::Case fig2a(int cells) {
  segrheo::Case c = segrheo::load_case_text(kFig2a, "<fig2a>").value;
  c.solver.cells = cells;
  return c;
}

// A state with every regime a run meets: f near 0 at the base, near 1 at the surface (1 - f
// below the acceptor softening there), and a steep layer between.
std::vector<double> test_composition(int n) {
  std::vector<double> f(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const double x = (i + 0.5) / n;
    f[static_cast<std::size_t>(i)] = 1e-3 + (1.0 - 1.001e-3) / (1.0 + std::exp(-12.0 * (x - 0.6)));
  }
  f.back() = 1.0 - 3e-7;
  return f;
}

// d r_i / d y_j by central differences (y' held), Richardson-extrapolated from steps h and h/2
// (error O(h^4)); a fraction's step is a small part of its distance to 0 and to 1, so that the
// differences stay inside the smooth region of the acceptor's softening. Dense.
std::vector<std::vector<double>> difference_jacobian(const SegregationDae& dae,
                                                     std::vector<double> y,
                                                     const std::vector<double>& yp,
                                                     const std::vector<bool>& fraction,
                                                     double other_step = 1e-5) {
  const auto m = static_cast<std::size_t>(dae.size());
  std::vector<std::vector<double>> jac(m, std::vector<double>(m, 0.0));
  std::vector<double> r_plus(m), r_minus(m);
  auto central = [&](std::size_t j, double h, std::vector<double>& out) {
    const double y0 = y[j];
    y[j] = y0 + h;
    (void)dae.residual(0.0, y.data(), yp.data(), r_plus.data());
    y[j] = y0 - h;
    (void)dae.residual(0.0, y.data(), yp.data(), r_minus.data());
    y[j] = y0;
    for (std::size_t i = 0; i < m; ++i) out[i] = (r_plus[i] - r_minus[i]) / (2.0 * h);
  };
  std::vector<double> coarse(m), fine(m);
  for (std::size_t j = 0; j < m; ++j) {
    const double v = y[j];
    const double h = fraction[j] ? 1e-3 * std::min({1.0, std::abs(v), std::abs(1.0 - v)})
                                 : other_step * std::max(1.0, std::abs(v));
    central(j, h, coarse);
    central(j, 0.5 * h, fine);
    for (std::size_t i = 0; i < m; ++i) jac[i][j] = (4.0 * fine[i] - coarse[i]) / 3.0;
  }
  return jac;
}

std::vector<bool> fraction_components(const SegregationDae& dae) {
  std::vector<bool> out(static_cast<std::size_t>(dae.size()), false);
  for (int i = 0; i < dae.grid().cells(); ++i) out[static_cast<std::size_t>(dae.f_index(i))] = true;
  return out;
}

void expect_exact_jacobian(const segrheo::Case& c, const segrheo::Closures& closures,
                           const std::string& scheme_name, const std::string& what) {
  const auto scheme = segrheo::make_face_flux_scheme(scheme_name);
  const segrheo::Grid grid(segrheo::Grid::parse(c.solver.grid), c.solver.cells, c.flow.height,
                           c.solver.stretching);
  const SegregationDae dae(c, closures, grid, *scheme, SegregationDae::Momentum::quasi_steady);
  ASSERT_TRUE(dae.has_exact_jacobian());
  const int n = grid.cells();
  const std::vector<double> f = test_composition(n);
  const std::vector<double> yp(f.size(), 0.0);
  const double cj = 0.7;
  std::vector<double> lower, diagonal, upper;
  dae.jacobian(cj, f.data(), lower, diagonal, upper);
  const auto fd = difference_jacobian(dae, f, yp, fraction_components(dae));
  double worst = 0.0;
  for (int i = 0; i < n; ++i) {
    const auto u = static_cast<std::size_t>(i);
    double scale = 0.0;
    for (double v : fd[u]) scale = std::max(scale, std::abs(v));
    auto check = [&](int j, double exact) {
      const double expected = fd[u][static_cast<std::size_t>(j)] + (j == i ? cj : 0.0);
      const double err = std::abs(exact - expected) / (scale + cj);
      worst = std::max(worst, err);
      EXPECT_LT(err, 1e-6) << what << ": row " << i << ", column " << j << ": exact " << exact
                           << ", differences " << expected;
    };
    check(i, diagonal[u]);
    if (i > 0) check(i - 1, lower[u]);
    if (i + 1 < n) check(i + 1, upper[u]);
    for (int j = 0; j < n; ++j) {  // nothing outside the three diagonals
      if (std::abs(j - i) > 1) {
        EXPECT_EQ(fd[u][static_cast<std::size_t>(j)], 0.0) << what;
      }
    }
  }
  std::printf("  %-52s max relative deviation %.1e\n", what.c_str(), worst);
}

TEST(ExactJacobian, EveryClosureAndSchemeAgainstDifferenceQuotients) {
  segrheo::Case c = fig2a(24);
  const segrheo::CaseContext context = c.context();
  for (const auto& seg : segrheo::segregation_fluxes().entries()) {
    for (const std::string alpha : {"constant", "linear", "quadratic"}) {
      for (const auto& diff : segrheo::diffusivities().entries()) {
        for (const auto& rheo : segrheo::rheologies().entries()) {
          for (const std::string mean : {"volume", "sauter"}) {
            for (const std::string grid : {"uniform", "clustered"}) {
              for (const std::string& scheme : segrheo::face_flux_scheme_names()) {
                c.solver.grid = grid;
                segrheo::Closures closures;
                closures.segregation = seg.make(example_parameters(seg.spec, alpha), context);
                closures.diffusion = diff.make(example_parameters(diff.spec), context);
                closures.rheology = rheo.make(example_parameters(rheo.spec, mean), context);
                expect_exact_jacobian(c, closures, scheme,
                                      seg.spec.name + "/" + alpha + " " + diff.spec.name + " " +
                                          rheo.spec.name + "/" + mean + " " + grid + " " + scheme);
              }
            }
          }
        }
      }
    }
  }
}

// Inertial momentum, without and with dilatancy: the exact band Jacobian against the
// differences, every closure and scheme; the flow sheared (near the quasi-steady profile,
// perturbed) and, in one state, at rest in a layer, where the regularised viscosity matters.
// With dilatancy the pressure is an unknown (its hydrostatic guess, perturbed) and phi follows I.
TEST(ExactJacobian, InertialMomentumAgainstDifferenceQuotients) {
  for (const bool dilatant : {false, true}) {
    segrheo::Case c = fig2a(16);
    c.solver.dilatancy = dilatant;
    const segrheo::CaseContext context = c.context();
    for (const auto& seg : segrheo::segregation_fluxes().entries()) {
      for (const std::string alpha : {"linear", "quadratic"}) {
        for (const std::string mean : {"volume", "sauter"}) {
          for (const std::string& scheme_name : segrheo::face_flux_scheme_names()) {
            for (const bool at_rest : {false, true}) {
              for (const auto& diff : segrheo::diffusivities().entries()) {
                segrheo::Closures closures;
                closures.segregation = seg.make(example_parameters(seg.spec, alpha), context);
                const auto& rheo = segrheo::rheologies().entries().front();
                closures.diffusion = diff.make(example_parameters(diff.spec), context);
                closures.rheology = rheo.make(example_parameters(rheo.spec, mean), context);
                const auto scheme = segrheo::make_face_flux_scheme(scheme_name);
                const segrheo::Grid grid(segrheo::Grid::Kind::uniform, c.solver.cells,
                                         c.flow.height);
                const SegregationDae dae(c, closures, grid, *scheme,
                                         SegregationDae::Momentum::inertial);
                ASSERT_TRUE(dae.has_exact_band_jacobian());
                const std::vector<double> f = test_composition(grid.cells());
                std::vector<double> u = dae.quasi_steady_velocity(f);
                for (std::size_t i = 0; i < u.size(); ++i)
                  u[i] *= 1.0 + 0.05 * std::sin(1.0 + static_cast<double>(i));
                if (at_rest)  // the base cells at rest: zero shear between them
                  u[0] = u[1] = u[2] = 0.0;
                std::vector<double> y = dae.initial_state(f, u);
                if (dilatant)  // off the hydrostatic guess, so that every pressure term counts
                  for (int i = 0; i < grid.cells(); ++i)
                    y[static_cast<std::size_t>(dae.p_index(i))] *= 1.0 + 0.03 * std::cos(2.0 * i);
                const auto m = static_cast<std::size_t>(dae.size());
                std::vector<std::vector<double>> exact(m, std::vector<double>(m, 0.0));
                const double cj = 0.7;
                dae.band_jacobian(cj, y.data(), [&](int row, int column, double v) {
                  exact[static_cast<std::size_t>(row)][static_cast<std::size_t>(column)] += v;
                });
                // At rest the stress varies on the scale of gammadot_r = 1e-5: steps far below it.
                const auto fd =
                    difference_jacobian(dae, y, std::vector<double>(m, 0.0),
                                        fraction_components(dae), at_rest ? 1e-8 : 1e-5);
                const std::string what = std::string(dilatant ? "dilatant " : "") + seg.spec.name +
                                         "/" + alpha + " " + diff.spec.name + " mu_I/" + mean +
                                         " " + scheme_name + (at_rest ? " (base at rest)" : "");
                const std::vector<double> differential = dae.differential_ids();  // 0: P rows
                double worst = 0.0;
                for (std::size_t i = 0; i < m; ++i) {
                  double scale = cj;
                  for (double v : fd[i]) scale = std::max(scale, std::abs(v));
                  for (std::size_t j = 0; j < m; ++j) {
                    const double expected = fd[i][j] + (i == j ? cj * differential[i] : 0.0);
                    const double err = std::abs(exact[i][j] - expected) / scale;
                    worst = std::max(worst, err);
                    EXPECT_LT(err, 1e-6) << what << ": row " << i << ", column " << j << ": exact "
                                         << exact[i][j] << ", differences " << expected;
                  }
                }
                std::printf("  inertial %-44s max relative deviation %.1e\n", what.c_str(), worst);
              }
            }
          }
        }
      }
    }
  }
}

// The band the residual fills: max i - j and j - i over the entries of dF/dy and dF/dy' that are
// not zero (away from the boundary cells, where the stencil is shorter).
TEST(DeclaredBandwidth, EqualsTheBandTheResidualFills) {
  struct Mode {
    const char* name;
    SegregationDae::Momentum momentum;
    bool dilatancy;
    double density_ratio = 1.0;
  };
  // With a density difference (R = 2) each face's pressure sums the cells above it, except with
  // dilatancy, where P is an unknown per cell.
  for (const Mode mode :
       {Mode{"quasi_steady", SegregationDae::Momentum::quasi_steady, false},
        Mode{"inertial", SegregationDae::Momentum::inertial, false},
        Mode{"inertial + dilatancy", SegregationDae::Momentum::inertial, true},
        Mode{"quasi_steady, R = 2", SegregationDae::Momentum::quasi_steady, false, 2.0},
        Mode{"inertial, R = 2", SegregationDae::Momentum::inertial, false, 2.0},
        Mode{"inertial + dilatancy, R = 2", SegregationDae::Momentum::inertial, true, 2.0}}) {
    segrheo::Case c = fig2a(12);
    c.solver.dilatancy = mode.dilatancy;
    c.mixture.density_ratio = mode.density_ratio;
    const segrheo::Closures closures = segrheo::build_closures(c);
    const auto scheme = segrheo::make_face_flux_scheme("sg_logmean");
    const segrheo::Grid grid(segrheo::Grid::Kind::uniform, c.solver.cells, c.flow.height);
    const SegregationDae dae(c, closures, grid, *scheme, mode.momentum);
    const std::vector<double> f = test_composition(grid.cells());
    std::vector<double> u;
    if (mode.momentum == SegregationDae::Momentum::inertial) {
      u = dae.quasi_steady_velocity(f);
      for (std::size_t i = 0; i < u.size(); ++i)
        u[i] *= 1.0 + 0.05 * std::sin(1.0 + static_cast<double>(i));
    }
    std::vector<double> y = dae.initial_state(f, u);
    if (mode.dilatancy)
      for (int i = 0; i < grid.cells(); ++i) y[dae.p_index(i)] *= 1.0 + 0.01 * std::cos(1.0 + i);
    const std::vector<double> yp(y.size(), 0.0);
    const auto jac = difference_jacobian(dae, y, yp, fraction_components(dae));
    int lower = 0, upper = 0;
    for (std::size_t i = 0; i < jac.size(); ++i)
      for (std::size_t j = 0; j < jac.size(); ++j) {
        if (jac[i][j] == 0.0) continue;
        const int d = static_cast<int>(j) - static_cast<int>(i);
        upper = std::max(upper, d);
        lower = std::max(lower, -d);
      }
    std::printf("  %-22s filled band %d below, %d above (declared %d, %d)\n", mode.name, lower,
                upper, dae.lower_bandwidth(), dae.upper_bandwidth());
    EXPECT_EQ(lower, dae.lower_bandwidth()) << mode.name;
    EXPECT_EQ(upper, dae.upper_bandwidth()) << mode.name;
  }
}

}  // namespace
