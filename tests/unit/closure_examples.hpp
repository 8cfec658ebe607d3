// Closure parameters for tests that walk the registry: realistic values where the name is known,
// otherwise a value inside the spec's bounds.
#pragma once

#include <map>
#include <string>

#include "segrheo/closures/parameters.hpp"

namespace segrheo::testing {

// choice_override: the value of the spec's choice parameter, where it allows it.
inline ParameterSet example_parameters(const ClosureSpec& spec,
                                       const std::string& choice_override = "") {
  static const std::map<std::string, double> known{
      {"neutral_mass", 4.85}, {"k", 1.5},       {"drag_coefficient", 3.0},
      {"b", 0.042},           {"mu_s", 0.382},  {"mu_2", 0.643},
      {"I_0", 0.279},         {"phi_max", 0.6}, {"phi_slope", 0.31}};
  ParameterSet p;
  for (const ParameterSpec& s : spec.parameters) {
    if (s.kind == ParameterSpec::Kind::choice) {
      p.choices[s.key] = choice_override.empty() ? s.default_choice : choice_override;
      bool allowed = false;
      for (const auto& a : s.allowed) allowed = allowed || a == p.choices[s.key];
      if (!allowed) p.choices[s.key] = s.default_choice;
      continue;
    }
    double v = s.lower ? s.lower->limit + 0.5 : 0.5;
    if (s.upper && v >= s.upper->limit)
      v = 0.5 * ((s.lower ? s.lower->limit : 0.0) + s.upper->limit);
    if (known.contains(s.key)) v = known.at(s.key);
    p.reals[s.key] = v;
  }
  return p;
}

}  // namespace segrheo::testing
