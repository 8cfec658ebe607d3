#include "segrheo/analytic/closed_form_solver.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include "segrheo/analytic/steady_concentration.hpp"
#include "segrheo/analytic/steady_velocity.hpp"
#include "segrheo/closures/force_based_flux.hpp"
#include "segrheo/closures/shear_scaled_diffusivity.hpp"
#include "segrheo/errors.hpp"
#include "segrheo/format.hpp"
#include "segrheo/units.hpp"

namespace segrheo {

namespace {

struct ClosedFormParts {
  const ForceBasedFlux* flux;
  const ShearScaledDiffusivity* diffusion;
};

ClosedFormParts closed_form_parts(const Closures& closures) {
  const auto* flux = dynamic_cast<const ForceBasedFlux*>(closures.segregation.get());
  const auto* diffusion = dynamic_cast<const ShearScaledDiffusivity*>(closures.diffusion.get());
  if (flux == nullptr || diffusion == nullptr)
    throw SolverError(
        "closed_form needs segregation.model: force_based and diffusion.model: shear_scaled");
  return {flux, diffusion};
}

double steady_inertial_number(const Case& c, const Rheology& rheology) {
  return rheology.inertial_number_at(std::tan(c.flow.inclination_rad()));
}

}  // namespace

double segregation_number(const Case& c, const Closures& closures) {
  const auto parts = closed_form_parts(closures);
  const double phi =
      closures.rheology->packing_fraction(steady_inertial_number(c, *closures.rheology)).value;
  const double theta = c.flow.inclination_rad();
  return parts.flux->alpha().alpha0() /
         (std::tan(theta) * 6.0 * parts.diffusion->b() * parts.flux->drag_coefficient() * phi);
}

SolverResult solve_closed_form(const Case& c, const Closures& closures) {
  const auto parts = closed_form_parts(closures);
  const Rheology& rheology = *closures.rheology;
  const double theta = c.flow.inclination_rad();
  const double h = c.flow.height;
  const double r = c.mixture.size_ratio;
  const double inertial = steady_inertial_number(c, rheology);
  const double phi = rheology.packing_fraction(inertial).value;
  const double a_param = segregation_number(c, closures);
  const AlphaProfile& alpha = parts.flux->alpha();

  const SteadyConcentration conc(alpha.kind(), alpha.k(), r, a_param, c.mixture.large_fraction);
  const SteadyVelocity vel(inertial, phi, std::cos(theta), h, c.flow.base_slip);

  const auto n = static_cast<std::size_t>(c.solver.points);
  SolverResult out;
  Profile& p = out.profile;
  p.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    p.y[i] = h * static_cast<double>(i) / static_cast<double>(n - 1);
    p.f_L[i] = conc.fraction_at(p.y[i] / h).f;
  }
  p.y[n - 1] = h;
  auto diameter = [&](double y) {
    return rheology.inertial_diameter(conc.fraction_at(y / h).f, r).value;
  };
  p.u = vel.velocity(p.y, diameter);

  const double rho = phi * kParticleDensity;
  for (std::size_t i = 0; i < n; ++i) {
    const double depth = h - p.y[i];
    const double f = p.f_L[i];
    p.phi[i] = phi;
    p.I[i] = inertial;
    p.P[i] = rho * std::cos(theta) * depth;
    p.tau[i] = rho * std::sin(theta) * depth;
    p.gammadot[i] = vel.shear_rate(p.y[i], rheology.inertial_diameter(f, r).value);
    p.D[i] = closures.diffusion->diffusivity(f, p.gammadot[i]).value;
    if (depth > 0.0) {
      p.eta[i] = p.tau[i] / p.gammadot[i];
      p.v_L[i] =
          closures.segregation->velocity(f, {std::cos(theta), p.eta[i], p.gammadot[i]}).value;
    } else {
      // At the free surface P, tau, gammadot and eta vanish together; v_L = alpha/eta is 0/0 and
      // is not evaluated there (the flux is zero on the surface face).
      p.eta[i] = 0.0;
      p.v_L[i] = std::numeric_limits<double>::quiet_NaN();
    }
  }

  const double u_surface = p.u[n - 1];
  // Depth-averaged velocity, from the same quadrature on a fine grid.
  double flux = 0.0;
  for (std::size_t i = 1; i < n; ++i) flux += 0.5 * (p.u[i] + p.u[i - 1]) * (p.y[i] - p.y[i - 1]);
  out.summary = {
      {"f_0L", conc.base_fraction(), "1", "large fraction at the base, f_L(0)"},
      {"A", a_param, "1", "segregation number alpha0 cot(theta)/(6 b c phi), Eq. 7"},
      {"alpha0", alpha.alpha0(), "1", "m_N/m_L - 1"},
      {"I", inertial, "1", "inertial number from mu(I) = tan(theta)"},
      {"phi", phi, "1", "packing fraction phi(I)"},
      {"mean_f_L", conc.mean_fraction(), "1", "depth average of f_L (mass-balance check)"},
      {"surface_velocity", u_surface, "sqrt(g d_S)", "u(h)"},
      {"mean_velocity", flux / h, "sqrt(g d_S)", "depth-averaged u (trapezoid on the output grid)"},
      {"large_centre_of_mass", conc.large_centre_of_mass() * h, "d_S",
       "height of the centre of mass of the large grains"},
  };
  if (alpha.kind() == AlphaProfile::Kind::constant) {
    const double y1 = conc.height_fraction(1.0) * h;
    if (y1 < h)
      out.notes.push_back("constant alpha: f_L reaches 1 at y = " + fmt_g(y1) +
                          " d_S; above it the layer is pure large grains (f_L = 1)");
  }
  return out;
}

}  // namespace segrheo
