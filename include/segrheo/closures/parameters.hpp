// Typed parameters of a closure, and the specification a closure publishes for them.
// The case loader validates a YAML section against a ClosureSpec and hands the closure a
// ParameterSet; closures never see YAML (the numerical core is free of I/O).
#pragma once

#include <cstddef>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "segrheo/closures/composition.hpp"

namespace segrheo {

struct ParameterSet {
  std::map<std::string, double> reals;
  std::map<std::string, std::string> choices;

  [[nodiscard]] double real(const std::string& key) const;  // throws std::out_of_range
  [[nodiscard]] const std::string& choice(const std::string& key) const;
  [[nodiscard]] bool has(const std::string& key) const;
};

// A bound on a real parameter: value > limit (strict) or value >= limit.
struct Bound {
  double limit = 0.0;
  bool strict = true;
};

struct ParameterSpec {
  enum class Kind { real, choice };
  std::string key;  // key inside the closure's section, e.g. "neutral_mass"
  Kind kind = Kind::real;
  bool required = true;
  std::optional<double> default_real;  // used when not required
  std::vector<std::string> allowed;    // for choices
  std::string default_choice;          // for choices that are not required
  std::optional<Bound> lower;          // for reals
  std::optional<Bound> upper;          // for reals
  std::vector<std::string> only_with;  // "alpha=quadratic": parameter used only then
  std::string unit;                    // e.g. "m_S", "d_S", "1"
  std::string description;
};

// Builders for the two kinds (aggregate initialisation of the spec is too easy to get wrong).
ParameterSpec real_parameter(std::string key, std::string unit, std::string description,
                             std::optional<Bound> lower = std::nullopt,
                             std::optional<Bound> upper = std::nullopt);
ParameterSpec choice_parameter(std::string key, std::vector<std::string> allowed,
                               std::string default_choice, std::string description);
// Does `spec` apply with the choices of `set` (its only_with conditions, e.g. "alpha=quadratic")?
[[nodiscard]] bool applies(const ParameterSpec& spec, const ParameterSet& set);

// One entry of segregation.pairs, for a mixture of three or more species: the larger species
// (the intruder) and the smaller (the bed), and the pair's own parameters, the keys of the pair
// model's ClosureSpec::pair_parameters that apply (given, or their defaults), in their units
// (docs/theory.md, "Mixtures of N species"; docs/case-format.md).
struct SpeciesPair {
  std::size_t larger = 0, smaller = 0;  // indices into Mixture::species (the composition's order)
  std::map<std::string, double> values;
  // The pair's value of `key`, or `fallback` where the pair does not give it.
  [[nodiscard]] double value(const std::string& key, double fallback) const {
    const auto it = values.find(key);
    return it == values.end() ? fallback : it->second;
  }
};

// What a closure (its construction and its cross-parameter check) takes from the rest of the
// case: the whole composition, the incline and, for three or more species, the pairs' entries of
// segregation.pairs.
struct CaseContext {
  Composition composition;
  double inclination_rad = 0.0;  // theta
  std::vector<SpeciesPair> pairs{};
  // r = d_L/d_S and R = rho_L/rho_S (so that m_L = R r^3 m_S) of the binary view.
  [[nodiscard]] double size_ratio() const { return composition.size_ratio(); }
  [[nodiscard]] double density_ratio() const { return composition.density_ratio(); }
};

struct ParameterProblem {
  std::string key;  // key inside the section
  std::string message;
};

struct ClosureSpec {
  std::string name;     // the name the case file uses, e.g. "force_based"
  std::string summary;  // one line, with the source of the formula
  std::vector<ParameterSpec> parameters;
  // A segregation model of three or more species (closures/pair_segregation.hpp): the keys each
  // entry of segregation.pairs takes besides intruder and bed, with the same rules as
  // `parameters` (required, default, bounds, only_with the section's choices). A key of
  // `parameters` of the same name that a pair must have where it applies (required or
  // defaulted) is read per pair only (in the section: an error where it applies, ignored with a
  // warning where not); an optional one (no default) is the section's, and a pair that gives it
  // overrides it for that pair.
  std::vector<ParameterSpec> pair_parameters;
  // Checks that need several parameters or the rest of the case (e.g. alpha(f) >= 0 on [0, 1]).
  std::function<std::vector<ParameterProblem>(const ParameterSet&, const CaseContext&)> check;
};

// Value and first derivative, returned together so the analytic Jacobian can use them.
struct ValueDerivative {
  double value = 0.0;
  double derivative = 0.0;
};

}  // namespace segrheo
