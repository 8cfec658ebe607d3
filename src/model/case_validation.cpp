#include "segrheo/model/case_validation.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "segrheo/closures/registry.hpp"
#include "segrheo/format.hpp"
#include "segrheo/fv/face_flux.hpp"

namespace segrheo {

namespace {

// CaseProblem has optional trailing members; this keeps the checks below short.
void add(std::vector<CaseProblem>& to, std::string key, std::string message,
         std::vector<std::string> involves = {}, std::string line_at = "", int item = -1) {
  to.push_back({std::move(key), std::move(message), std::move(involves), std::move(line_at), item});
}

std::string bound_text(const ParameterSpec& spec) {
  std::string lo, hi;
  if (spec.lower) lo = (spec.lower->strict ? "> " : ">= ") + fmt_g(spec.lower->limit);
  if (spec.upper) hi = (spec.upper->strict ? "< " : "<= ") + fmt_g(spec.upper->limit);
  if (!lo.empty() && !hi.empty()) return lo + " and " + hi;
  return lo + hi;
}

bool within(double v, const ParameterSpec& spec) {
  if (spec.lower && (spec.lower->strict ? !(v > spec.lower->limit) : !(v >= spec.lower->limit)))
    return false;
  if (spec.upper && (spec.upper->strict ? !(v < spec.upper->limit) : !(v <= spec.upper->limit)))
    return false;
  return true;
}

bool one_of(const std::string& v, const std::vector<std::string>& allowed) {
  for (const auto& a : allowed)
    if (a == v) return true;
  return false;
}

std::string listed(const std::vector<std::string>& allowed) {
  std::string out;
  for (const auto& a : allowed) out += (out.empty() ? "" : ", ") + a;
  return out;
}

// The ranges of a closure's parameters (its spec) and its own cross-parameter check.
template <class Interface>
void check_closure(const ClosureRegistry<Interface>& registry, const std::string& section,
                   const ClosureChoice& choice, const CaseContext& context, bool cross,
                   CaseValidation& out) {
  const auto* entry = registry.find(choice.model);
  if (entry == nullptr) return;
  bool in_range = true;
  for (const auto& spec : entry->spec.parameters) {
    if (spec.kind != ParameterSpec::Kind::real) continue;
    const auto it = choice.parameters.reals.find(spec.key);
    if (it == choice.parameters.reals.end() || within(it->second, spec)) continue;
    in_range = false;
    add(out.errors, section + "." + spec.key,
        spec.key + " = " + fmt_g(it->second) + " is not allowed; need " + bound_text(spec) +
            (spec.description.empty() ? "" : " (" + spec.description + ")"),
        {});
  }
  // The cross-parameter checks assume each parameter in its range.
  if (!cross || !in_range || !entry->spec.check) return;
  for (const auto& p : entry->spec.check(choice.parameters, context))
    add(out.errors, section + "." + p.key, p.message, {"mixture", "flow"});
}

void check_scene(const Case& c, CaseValidation& out) {
  const double r = c.mixture.size_ratio, ft = c.mixture.large_fraction;
  if (!(r >= 1.0))
    add(out.errors, "mixture.size_ratio",
        "r = d_L/d_S = " + fmt_g(r) + " must be >= 1 (the large grains are species L)", {});
  if (!(ft > 0.0 && ft < 1.0))
    add(out.errors, "mixture.large_fraction",
        "f_T = " + fmt_g(ft) + " must lie strictly between 0 and 1", {});
  const double rho = c.mixture.density_ratio;
  if (!(rho >= 0.01 && rho <= 100.0))
    add(out.errors, "mixture.density_ratio",
        "R = rho_L/rho_S = " + fmt_g(rho) +
            " must lie in [0.01, 100] (the particle densities of real grains differ by far less)",
        {});
  const double th = c.flow.inclination_deg, h = c.flow.height;
  if (!(th > 0.0 && th < 90.0))
    add(out.errors, "flow.inclination_deg",
        "theta = " + fmt_g(th) + " deg must lie strictly between 0 and 90", {});
  if (!(h > 0.0)) {
    add(out.errors, "flow.height", "h = " + fmt_g(h) + " must be > 0 (in d_S)", {});
  } else if (!(h <= 1e4)) {
    // Far beyond any chute; at 1e300 the pressure and the velocity overflow to inf.
    add(out.errors, "flow.height",
        "h = " + fmt_g(h) +
            " d_S is beyond the model's range (at most 1e4 d_S: a granular layer thousands of "
            "grains deep is no longer a chute flow of grains this size)",
        {});
  } else if (r >= 1.0 && h < 4.0 * r) {
    // A continuum of grains needs a layer many grains deep; below a few large diameters the
    // profiles are made of one or two grains.
    add(out.errors, "flow.height",
        "h = " + fmt_g(h) + " d_S is below four large diameters (4 r = " + fmt_g(4.0 * r) +
            " d_S): too thin a layer for a continuum "
            "description",
        {"mixture"});
  }
  if (!(c.flow.base_slip >= 0.0))
    add(out.errors, "flow.base_slip",
        "u(0) = " + fmt_g(c.flow.base_slip) + " must be >= 0 (in sqrt(g d_S))", {});
}

// Equal grains cannot segregate by size; a force-based flux with m_N != 1 would still move them
// (with a density difference they do segregate, and m_N = 1 is the neutral mass of r = 1).
void check_equal_sizes(const Case& c, CaseValidation& out) {
  if (c.mixture.size_ratio != 1.0 || c.mixture.density_ratio != 1.0) return;
  const auto it = c.segregation.parameters.reals.find("neutral_mass");
  if (it == c.segregation.parameters.reals.end() || std::abs(it->second - 1.0) < 1e-12) return;
  add(out.warnings, "mixture.size_ratio",
      "size_ratio = 1 (equal grains) with segregation.neutral_mass = " + fmt_g(it->second) +
          ": alpha0 = m_N/r^3 - 1 = " + fmt_g(it->second - 1.0) +
          " still segregates the species, although grains of one size and density cannot "
          "segregate by size; is the scene meant?",
      {"segregation"});
}

// The literature's size fluxes have no density in them: with a density difference only the
// pressure, I and the velocity would see it, which a user comparing densities should know.
void check_density_in_flux(const Case& c, CaseValidation& out) {
  if (c.mixture.density_ratio == 1.0 || c.segregation.model == "force_based") return;
  add(out.warnings, "mixture.density_ratio",
      "density_ratio = " + fmt_g(c.mixture.density_ratio) + " with segregation.model " +
          c.segregation.model +
          ", whose segregation velocity does not depend on the densities: the density "
          "difference enters the pressure, I and the velocity only (force_based carries it in "
          "m_L = R r^3)",
      {"segregation"});
}

// Steady flow down the incline needs mu_s < tan(theta) < mu_2 (the mu(I) law's range), and a
// packing fraction in (0, 1] at the steady I.
void check_incline(const Case& c, CaseValidation& out) {
  if (!(c.flow.inclination_deg > 0.0 && c.flow.inclination_deg < 90.0)) return;
  const auto* entry = rheologies().find(c.rheology.model);
  if (entry == nullptr) return;
  for (const auto& spec : entry->spec.parameters) {  // the law needs its parameters in range
    if (spec.kind != ParameterSpec::Kind::real) continue;
    const auto it = c.rheology.parameters.reals.find(spec.key);
    if (it == c.rheology.parameters.reals.end() || !within(it->second, spec)) return;
  }
  if (entry->spec.check && !entry->spec.check(c.rheology.parameters, c.context()).empty()) return;
  const auto rheology = entry->make(c.rheology.parameters, c.context());
  const double tan_theta = std::tan(c.flow.inclination_rad());
  const double mu_s = rheology->static_friction();
  const double mu_2 = rheology->limiting_friction();
  const std::string range = "steady flow needs tan(theta) in (mu_s, mu_2) = (" + fmt_g(mu_s) +
                            ", " + fmt_g(mu_2) + "), i.e. theta in (" +
                            fmt_g(std::atan(mu_s) * 180.0 / std::numbers::pi, 5) + ", " +
                            fmt_g(std::atan(mu_2) * 180.0 / std::numbers::pi, 5) + ") deg";
  if (!(tan_theta > mu_s)) {
    add(out.errors, "flow.inclination_deg",
        "no flow: tan(theta) = " + fmt_g(tan_theta) + " <= mu_s; " + range, {"rheology"});
  } else if (!(tan_theta < mu_2)) {
    add(out.errors, "flow.inclination_deg",
        "accelerating flow: tan(theta) = " + fmt_g(tan_theta) + " >= mu_2; " + range, {"rheology"});
  } else {
    const double i_steady = rheology->inertial_number_at(tan_theta);
    const double phi = rheology->packing_fraction(i_steady).value;
    if (!(phi > 0.0 && phi <= 1.0))
      add(out.errors, "rheology.phi_slope",
          "phi = phi_max - a I = " + fmt_g(phi) + " at the steady I = " + fmt_g(i_steady) +
              " must lie in (0, 1]",
          {"flow"});
  }
}

void check_solver(const Case& c, CaseValidation& out) {
  const SolverSettings& s = c.solver;
  const bool transient = s.method == "transient";
  const bool steady = s.method == "steady";
  if (!(s.method == "closed_form" || steady || transient || s.method == "auto")) {
    add(out.errors, "solver.method",
        "'" + s.method + "' is not a method; use auto, closed_form, steady or transient", {});
    return;
  }
  const auto integer = [&](const char* key, long v, IntegerRange range) {
    if (v < range.low || v > range.high)
      add(out.errors, std::string("solver.") + key,
          std::string(key) + " = " + std::to_string(v) + " must lie in [" +
              std::to_string(range.low) + ", " + std::to_string(range.high) + "]",
          {});
  };
  const auto positive = [&](const char* key, double v) {
    if (!(v > 0.0))
      add(out.errors, std::string("solver.") + key,
          std::string(key) + " = " + fmt_g(v) + " must be > 0", {});
  };
  const auto named = [&](const char* key, const std::string& v,
                         const std::vector<std::string>& allowed) {
    if (!one_of(v, allowed))
      add(out.errors, std::string("solver.") + key,
          std::string(key) + " = '" + v + "' is not one of " + listed(allowed), {});
  };
  if (s.method == "closed_form") integer("points", s.points, kPointsRange);
  if (steady || transient) {
    integer("cells", s.cells, kCellsRange);
    named("grid", s.grid, {"uniform", "clustered"});
    named("scheme", s.scheme, face_flux_scheme_names());
    positive("stretching", s.stretching);
  }
  if (steady) {
    named("extrapolation", s.extrapolation, {"none", "richardson"});
    if (s.extrapolation == "richardson" && s.grid != "uniform")
      add(out.errors, "solver.extrapolation",
          "richardson combines the grids N and 3N at the coarse cell centres, which coincide "
          "only on a uniform grid; use grid: uniform",
          {"solver"});
    if (s.extrapolation == "richardson" && 3L * s.cells > kCellsRange.high)
      add(out.errors, "solver.extrapolation",
          "richardson solves on 3 x cells = " + std::to_string(3L * s.cells) +
              " cells, above the limit " + std::to_string(kCellsRange.high),
          {"solver"});
  }
  if (transient) {
    integer("max_steps", s.max_steps, kMaxStepsRange);
    named("momentum", s.momentum, {"quasi_steady", "inertial"});
    named("integrator", s.integrator, {"auto", "rodas3", "ida"});
    if (s.integrator == "rodas3" && s.momentum == "inertial")
      add(out.errors, "solver.integrator",
          "rodas3 integrates the quasi-steady ODE in f; inertial momentum is a DAE: use ida or "
          "auto",
          {"solver"});
    positive("rtol", s.rtol);
    positive("atol", s.atol);
    positive("t_end", s.t_end);
    positive("steady_tolerance", s.steady_tolerance);
    positive("regularization", s.regularization);
  }
  if ((transient || steady) && s.scheme == "sg_pair" && !c.mixture.multicomponent()) {
    // The pair flux carries the small species' fraction 1 - f as the acceptor itself.
    const auto* entry = segregation_fluxes().find(c.segregation.model);
    bool acceptor_is_small_fraction = entry != nullptr;
    if (entry != nullptr) {
      try {
        const auto flux = entry->make(c.segregation.parameters, c.context());
        for (const double f : {0.0, 0.25, 0.5, 0.75, 1.0})
          if (std::abs(flux->mobility(f).acceptor.value - (1.0 - f)) > 1e-14)
            acceptor_is_small_fraction = false;
      } catch (const std::exception&) {
        acceptor_is_small_fraction = true;  // the closure's own problems are reported elsewhere
      }
    }
    if (!acceptor_is_small_fraction)
      add(out.errors, "solver.scheme",
          "sg_pair needs a segregation flux whose acceptor factor is 1 - f (force_based with "
          "alpha: linear or quadratic); segregation.model " +
              c.segregation.model + " has another",
          {"segregation"});
  }
  if ((transient || steady) && c.segregation.model == "force_based" &&
      c.segregation.parameters.choices.contains("alpha") &&
      c.segregation.parameters.choice("alpha") == "constant") {
    add(out.errors, "segregation.alpha",
        "constant alpha gives a flux f alpha0 that does not vanish at f = 1, so no "
        "finite-volume scheme can keep f <= 1; solver.method: " +
            s.method +
            " needs alpha: linear or quadratic (closed_form handles constant alpha, capped at f = "
            "1)",
        {"solver"});
  }
  if (c.mixture.density_ratio != 1.0) {
    // The pressure is summed from the surface through a composition-dependent bulk density,
    // which the closed forms do not carry.
    if (s.method == "closed_form")
      add(out.errors, "solver.method",
          "closed_form (Eq. 7 and the others) assumes a pressure linear in depth, i.e. equal "
          "densities; with "
          "mixture.density_ratio = " +
              fmt_g(c.mixture.density_ratio) + " use steady, transient or auto",
          {"mixture"});
  }
  // Which pairs of closures have a closed form is the solvers' registry
  // (analytic/closed_forms.hpp): the case loader asks it.
}

// A mixture of three or more species runs the multicomponent solver (docs/theory.md, "Mixtures of
// N species"): a segregation model with a pairwise form, quasi-steady momentum, IDA; every pair
// of species given once, the intruder the larger one, with its model's pair parameters.
void check_multicomponent(const Case& c, CaseValidation& out) {
  const Mixture& m = c.mixture;
  if (!m.multicomponent()) return;
  const std::string n = std::to_string(m.species.size()) + " species";
  if (pair_segregation_fluxes().find(c.segregation.model) == nullptr) {
    std::string pairwise;
    for (const auto& name : pair_segregation_fluxes().names())
      pairwise += (pairwise.empty() ? "" : " or ") + name;
    add(out.errors, "segregation.model",
        "a mixture of " + n +
            " takes a segregation model with a pairwise form (segregation.model: " + pairwise +
            "); '" + c.segregation.model + "' is a binary model",
        {"mixture"});
  }
  const SolverSettings& s = c.solver;
  if (s.method == "closed_form")
    add(out.errors, "solver.method",
        "the closed forms are binary; a mixture of " + n + " takes steady, transient or auto",
        {"mixture"});
  if (s.method == "steady" && s.extrapolation != "none")
    add(out.errors, "solver.extrapolation",
        "richardson is binary only; a mixture of " + n + " takes extrapolation: none", {"mixture"});
  if (s.momentum != "quasi_steady")
    add(out.errors, "solver.momentum",
        "a mixture of " + n + " takes momentum: quasi_steady (inertial momentum is binary only)",
        {"mixture"});
  if (s.integrator == "rodas3")
    add(out.errors, "solver.integrator",
        "a mixture of " + n + " is integrated by ida (or auto); rodas3 is binary only",
        {"mixture"});
  if (c.initial.composition == "from_file")
    add(out.errors, "initial.composition",
        "a mixture of " + n +
            " starts well_mixed, small_near_base or large_near_base (from_file is binary only)",
        {"mixture"});
  if (s.scheme != "sg_logmean")
    add(out.warnings, "solver.scheme",
        "ignored: a mixture of " + n +
            " takes the pairwise exponential-fitting scheme (docs/theory.md, \"Mixtures of N "
            "species\")",
        {"mixture"});

  const std::size_t count = m.species.size();
  std::vector<int> seen(count * count, -1);
  const auto* model = pair_segregation_fluxes().find(c.segregation.model);
  for (std::size_t k = 0; k < m.pairs.size(); ++k) {
    const SpeciesPair& p = m.pairs[k];
    const int item = static_cast<int>(k);
    const Species& a = m.species[p.larger];
    const Species& b = m.species[p.smaller];
    const std::string what = "pair " + a.name + " in " + b.name;
    if (p.larger == p.smaller) {
      add(out.errors, "segregation.pairs", what + ": the intruder and the bed must differ", {}, "",
          item);
      continue;
    }
    int& first = seen[std::min(p.larger, p.smaller) * count + std::max(p.larger, p.smaller)];
    if (first >= 0) {
      add(out.errors, "segregation.pairs",
          what + " is given twice (also as item " + std::to_string(first + 1) + ")", {}, "", item);
      continue;
    }
    first = item;
    if (a.diameter < b.diameter)
      add(out.errors, "segregation.pairs",
          what + ": the intruder must be the larger species (diameter " + fmt_g(a.diameter) +
              " < " + fmt_g(b.diameter) + " d_S); give it as intruder: " + b.name +
              ", bed: " + a.name,
          {"mixture"}, "", item);
    if (model == nullptr) continue;  // reported above
    // The pair's parameters there and in their ranges (a fit or a sweep may set them), then the
    // binary model's own check on the pair seen as a binary mixture: its bed as S, its intruder
    // as L (two species of one size and density are the same grains: nothing to check).
    bool in_range = true;
    for (const ParameterSpec& spec : model->spec.pair_parameters) {
      const auto it = p.values.find(spec.key);
      if (it == p.values.end()) {
        if (spec.required && !spec.default_real && applies(spec, c.segregation.parameters)) {
          in_range = false;
          add(out.errors, "segregation.pairs[" + std::to_string(k) + "]." + spec.key,
              what + ": missing " + spec.key + " (" + spec.description + ")", {},
              "segregation.pairs", item);
        }
        continue;
      }
      if (within(it->second, spec)) continue;
      in_range = false;
      add(out.errors, "segregation.pairs[" + std::to_string(k) + "]." + spec.key,
          what + ": " + spec.key + " = " + fmt_g(it->second) + " is not allowed; need " +
              bound_text(spec),
          {}, "segregation.pairs", item);
    }
    if (!in_range || !model->spec.check) continue;
    if (a.diameter == b.diameter && a.density == b.density) continue;
    ParameterSet merged = c.segregation.parameters;
    for (const auto& [key, value] : p.values) merged.reals[key] = value;
    const CaseContext pair_context{
        Composition::binary(a.diameter / b.diameter, 0.5, a.density / b.density),
        c.flow.inclination_rad()};
    for (const ParameterProblem& problem : model->spec.check(merged, pair_context))
      add(out.errors, "segregation.pairs", what + ": " + problem.message, {"mixture"}, "", item);
  }
  if (model == nullptr) return;  // a binary model: its pairs are not read
  for (std::size_t i = 0; i < count; ++i)
    for (std::size_t j = i + 1; j < count; ++j)
      if (seen[i * count + j] < 0)
        add(out.errors, "segregation.pairs",
            "no entry for the pair of " + m.species[i].name + " and " + m.species[j].name +
                ": a mixture of " + n + " needs all " + std::to_string(count * (count - 1) / 2) +
                " pairs",
            {"mixture"});
}

void check_initial_and_output(const Case& c, CaseValidation& out) {
  if (c.solver.method == "transient") {
    if ((c.initial.composition == "from_file" || c.initial.velocity == "from_file") &&
        c.initial.file.empty())
      add(out.errors, "initial.file",
          "missing: initial.composition or velocity 'from_file' needs a CSV "
          "file with columns y, f_L (and u)",
          {}, c.initial.composition == "from_file" ? "initial.composition" : "initial.velocity");
  }
  if (c.output.directory.empty()) add(out.errors, "output.directory", "must not be empty", {});
  for (std::size_t k = 0; k < c.output.times.size(); ++k) {
    const double t = c.output.times[k];
    if (!(std::isfinite(t) && t >= 0.0))
      add(out.errors, "output.times",
          "item " + std::to_string(k + 1) + " must be a time >= 0 (in sqrt(d_S/g))", {}, "",
          static_cast<int>(k));
    else if (c.solver.method == "transient" && t > c.solver.t_end)
      add(out.warnings, "output.times",
          "output time " + fmt_g(t) + " is after solver.t_end = " + fmt_g(c.solver.t_end) +
              " and will not be written",
          {"solver"});
  }
}

}  // namespace

CaseValidation validate_case(const Case& c) {
  CaseValidation out;
  check_scene(c, out);
  const CaseContext context = c.context();
  // The segregation closures' checks read r (alpha0 = m_N/r^3 - 1).
  const bool mixture_ok = c.mixture.size_ratio >= 1.0;
  check_closure(segregation_fluxes(), "segregation", c.segregation, context, mixture_ok, out);
  check_closure(diffusivities(), "diffusion", c.diffusion, context, true, out);
  check_closure(rheologies(), "rheology", c.rheology, context, true, out);
  check_equal_sizes(c, out);
  check_density_in_flux(c, out);
  check_incline(c, out);
  check_solver(c, out);
  check_initial_and_output(c, out);
  check_multicomponent(c, out);
  return out;
}

}  // namespace segrheo
