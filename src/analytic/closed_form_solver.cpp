#include "segrheo/analytic/closed_form_solver.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include "segrheo/analytic/closed_forms.hpp"
#include "segrheo/analytic/steady_concentration.hpp"
#include "segrheo/analytic/steady_velocity.hpp"
#include "segrheo/errors.hpp"
#include "segrheo/format.hpp"
#include "segrheo/units.hpp"

namespace segrheo {

namespace {

const ClosedForm& closed_form_of(const Case& c) {
  const ClosedForm* form = find_closed_form(c);
  if (form == nullptr)
    throw SolverError("closed_form: there is no closed form for segregation.model " +
                      c.segregation.model + " with diffusion.model " + c.diffusion.model +
                      " (there is for " + closed_form_pairs() + "); use solver.method: transient");
  return *form;
}

double steady_inertial_number(const Case& c, const Rheology& rheology) {
  return rheology.inertial_number_at(std::tan(c.flow.inclination_rad()));
}

}  // namespace

double segregation_number(const Case& c, const Closures& closures) {
  const double phi =
      closures.rheology->packing_fraction(steady_inertial_number(c, *closures.rheology)).value;
  return closed_form_of(c).segregation_number(c, phi);
}

SolverResult solve_closed_form(const Case& c, const Closures& closures) {
  const ClosedForm& form = closed_form_of(c);
  const Rheology& rheology = *closures.rheology;
  const double theta = c.flow.inclination_rad();
  const double h = c.flow.height;
  const double r = c.mixture.size_ratio;
  const double inertial = steady_inertial_number(c, rheology);
  const double phi = rheology.packing_fraction(inertial).value;
  const double a_param = form.segregation_number(c, phi);
  const SteadyConcentration conc = form.concentration(c, a_param, c.mixture.large_fraction);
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
      {"I", inertial, "1", "inertial number from mu(I) = tan(theta)"},
      {"phi", phi, "1", "packing fraction phi(I)"},
      {"mean_f_L", conc.mean_fraction(), "1", "depth average of f_L (mass-balance check)"},
      {"surface_velocity", u_surface, "sqrt(g d_S)", "u(h)"},
      {"mean_velocity", flux / h, "sqrt(g d_S)", "depth-averaged u (trapezoid on the output grid)"},
      {"large_centre_of_mass", conc.large_centre_of_mass() * h, "d_S",
       "height of the centre of mass of the large grains"},
  };
  // After A, the form's own parameters (alpha0), in the order the summary has always had.
  const auto extra = form.parameters(c);
  out.summary.insert(out.summary.begin() + 2, extra.begin(), extra.end());
  // Constant alpha reaches f_L = 1 below the surface.
  const double y1 = conc.height_fraction(1.0) * h;
  if (y1 < h)
    out.notes.push_back("f_L reaches 1 at y = " + fmt_g(y1) +
                        " d_S (constant alpha); above it the layer is pure large grains (f_L = 1)");
  return out;
}

}  // namespace segrheo
