#include "segrheo/study/case_parameters.hpp"

#include <stdexcept>

#include "segrheo/closures/registry.hpp"
#include "segrheo/format.hpp"

namespace segrheo {
namespace {

// C is Case or const Case; the pointer is as const as the case.
template <class C>
auto field(C& c, const std::string& key) -> decltype(&c.flow.height) {
  if (key == "flow.inclination_deg") return &c.flow.inclination_deg;
  if (key == "flow.height") return &c.flow.height;
  if (key == "flow.base_slip") return &c.flow.base_slip;
  if (key == "mixture.size_ratio") return &c.mixture.size_ratio;
  if (key == "mixture.large_fraction") return &c.mixture.large_fraction;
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

template <class Interface>
void check_closure(const ClosureRegistry<Interface>& registry, const char* section,
                   const ClosureChoice& choice, const CaseContext& context) {
  const auto* entry = registry.find(choice.model);
  if (entry == nullptr) return;  // the solver reports unknown models
  const auto fail = [&](const std::string& key, const std::string& what) {
    throw std::invalid_argument(std::string(section) + "." + key + " " + what);
  };
  for (const auto& spec : entry->spec.parameters) {
    const auto it = choice.parameters.reals.find(spec.key);
    if (spec.kind != ParameterSpec::Kind::real || it == choice.parameters.reals.end()) continue;
    const double v = it->second;
    if (spec.lower && (spec.lower->strict ? !(v > spec.lower->limit) : !(v >= spec.lower->limit))) {
      fail(spec.key, "= " + fmt_g(v) + " must be " + (spec.lower->strict ? "> " : ">= ") +
                         fmt_g(spec.lower->limit));
    }
    if (spec.upper && (spec.upper->strict ? !(v < spec.upper->limit) : !(v <= spec.upper->limit))) {
      fail(spec.key, "= " + fmt_g(v) + " must be " + (spec.upper->strict ? "< " : "<= ") +
                         fmt_g(spec.upper->limit));
    }
  }
  if (entry->spec.check) {
    for (const auto& problem : entry->spec.check(choice.parameters, context)) {
      throw std::invalid_argument(std::string(section) + "." + problem.key + ": " +
                                  problem.message);
    }
  }
}

}  // namespace

void check_case_parameters(const Case& c) {
  if (!(c.flow.height > 0.0)) throw std::invalid_argument("flow.height must be > 0");
  if (!(c.mixture.large_fraction > 0.0 && c.mixture.large_fraction < 1.0)) {
    throw std::invalid_argument("mixture.large_fraction must lie in (0, 1)");
  }
  if (!(c.mixture.size_ratio >= 1.0))
    throw std::invalid_argument("mixture.size_ratio must be >= 1");
  const CaseContext context = c.context();
  check_closure(segregation_fluxes(), "segregation", c.segregation, context);
  check_closure(diffusivities(), "diffusion", c.diffusion, context);
  check_closure(rheologies(), "rheology", c.rheology, context);
}

std::vector<std::string> case_parameter_keys(const Case& c) {
  std::vector<std::string> keys = {"flow.inclination_deg", "flow.height", "flow.base_slip",
                                   "mixture.size_ratio", "mixture.large_fraction"};
  const std::pair<const char*, const ClosureChoice*> closures[] = {
      {"segregation", &c.segregation}, {"diffusion", &c.diffusion}, {"rheology", &c.rheology}};
  for (const auto& [section, closure] : closures) {
    for (const auto& [name, value] : closure->parameters.reals) {
      keys.push_back(std::string(section) + "." + name);
    }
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
