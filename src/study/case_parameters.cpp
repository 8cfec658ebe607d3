#include "segrheo/study/case_parameters.hpp"

#include <stdexcept>
#include <string>

#include "segrheo/model/case_validation.hpp"

namespace segrheo {
namespace {

// A pair's parameter of three or more species, "segregation.pairs[i].neutral_mass" (the loader's
// names): the keys the pair holds (its model's pair parameters that apply: k only with quadratic
// alpha, drag_coefficient where the pair gives its own). C is Case or const Case; the pointer is
// as const as the case.
template <class C>
auto pair_field(C& c, const std::string& key) -> decltype(&c.flow.height) {
  const std::string prefix = "segregation.pairs[";
  if (key.rfind(prefix, 0) != 0) return nullptr;
  const auto close = key.find("].", prefix.size());
  if (close == std::string::npos) return nullptr;
  const std::string index = key.substr(prefix.size(), close - prefix.size());
  if (index.empty() || index.find_first_not_of("0123456789") != std::string::npos ||
      index.size() > 2)
    return nullptr;
  const auto i = static_cast<std::size_t>(std::stoi(index));
  if (i >= c.mixture.pairs.size()) return nullptr;
  auto& pair = c.mixture.pairs[i];
  const auto it = pair.values.find(key.substr(close + 2));
  return it == pair.values.end() ? nullptr : &it->second;
}

template <class C>
auto field(C& c, const std::string& key) -> decltype(&c.flow.height) {
  if (auto* p = pair_field(c, key)) return p;
  if (key == "flow.inclination_deg") return &c.flow.inclination_deg;
  if (key == "flow.height") return &c.flow.height;
  if (key == "flow.base_slip") return &c.flow.base_slip;
  if (key == "mixture.size_ratio") return &c.mixture.size_ratio;
  if (key == "mixture.large_fraction") return &c.mixture.large_fraction;
  if (key == "mixture.density_ratio") return &c.mixture.density_ratio;
  const auto dot = key.find('.');
  if (dot == std::string::npos) return nullptr;
  const std::string section = key.substr(0, dot), name = key.substr(dot + 1);
  auto* closure = section == "segregation" ? &c.segregation
                  : section == "diffusion" ? &c.diffusion
                  : section == "rheology"  ? &c.rheology
                                           : nullptr;
  if (closure == nullptr) return nullptr;
  const auto it = closure->parameters.reals.find(name);
  return it == closure->parameters.reals.end() ? nullptr : &it->second;
}

[[noreturn]] void unknown(const Case& c, const std::string& key) {
  std::string known;
  for (const auto& k : case_parameter_keys(c)) known += (known.empty() ? "" : ", ") + k;
  throw std::invalid_argument("'" + key +
                              "' is not a real parameter of this case; it has: " + known);
}

}  // namespace

void check_case_parameters(const Case& c) {
  const CaseValidation v = validate_case(c);
  if (v.ok()) return;
  std::string what;
  for (const auto& p : v.errors) what += (what.empty() ? "" : "; ") + p.key + ": " + p.message;
  throw std::invalid_argument(what);
}

std::vector<std::string> case_parameter_keys(const Case& c) {
  std::vector<std::string> keys = {"flow.inclination_deg",   "flow.height",
                                   "flow.base_slip",         "mixture.size_ratio",
                                   "mixture.large_fraction", "mixture.density_ratio"};
  const std::pair<const char*, const ClosureChoice*> closures[] = {
      {"segregation", &c.segregation}, {"diffusion", &c.diffusion}, {"rheology", &c.rheology}};
  for (const auto& [section, closure] : closures) {
    for (const auto& [name, value] : closure->parameters.reals) {
      keys.push_back(std::string(section) + "." + name);
    }
  }
  for (std::size_t i = 0; i < c.mixture.pairs.size(); ++i) {
    const std::string pair = "segregation.pairs[" + std::to_string(i) + "].";
    for (const auto& [name, value] : c.mixture.pairs[i].values) keys.push_back(pair + name);
  }
  return keys;
}

double case_parameter(const Case& c, const std::string& key) {
  const double* v = field(c, key);
  if (v == nullptr) unknown(c, key);
  return *v;
}

void set_case_parameter(Case& c, const std::string& key, double value) {
  double* v = field(c, key);
  if (v == nullptr) unknown(c, key);
  *v = value;
}

}  // namespace segrheo
