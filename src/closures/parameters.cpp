#include "segrheo/closures/parameters.hpp"

#include <stdexcept>

namespace segrheo {

double ParameterSet::real(const std::string& key) const {
  auto it = reals.find(key);
  if (it == reals.end()) throw std::out_of_range("parameter '" + key + "' is not set");
  return it->second;
}

const std::string& ParameterSet::choice(const std::string& key) const {
  auto it = choices.find(key);
  if (it == choices.end()) throw std::out_of_range("parameter '" + key + "' is not set");
  return it->second;
}

bool ParameterSet::has(const std::string& key) const {
  return reals.contains(key) || choices.contains(key);
}

ParameterSpec real_parameter(std::string key, std::string unit, std::string description,
                             std::optional<Bound> lower, std::optional<Bound> upper) {
  ParameterSpec s;
  s.key = std::move(key);
  s.kind = ParameterSpec::Kind::real;
  s.unit = std::move(unit);
  s.description = std::move(description);
  s.lower = lower;
  s.upper = upper;
  return s;
}

ParameterSpec choice_parameter(std::string key, std::vector<std::string> allowed,
                               std::string default_choice, std::string description) {
  ParameterSpec s;
  s.key = std::move(key);
  s.kind = ParameterSpec::Kind::choice;
  s.required = false;
  s.allowed = std::move(allowed);
  s.default_choice = std::move(default_choice);
  s.description = std::move(description);
  return s;
}

bool applies(const ParameterSpec& spec, const ParameterSet& set) {
  for (const auto& cond : spec.only_with) {
    const auto eq = cond.find('=');
    const auto it = set.choices.find(cond.substr(0, eq));
    if (it == set.choices.end() || it->second != cond.substr(eq + 1)) return false;
  }
  return true;
}

}  // namespace segrheo
