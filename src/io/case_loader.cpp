#include "segrheo/io/case_loader.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <set>

#include "segrheo/analytic/closed_forms.hpp"
#include "segrheo/analytic/solver_choice.hpp"
#include "segrheo/closures/registry.hpp"
#include "segrheo/errors.hpp"
#include "segrheo/format.hpp"
#include "segrheo/fv/face_flux.hpp"
#include "segrheo/io/case_overrides.hpp"
#include "segrheo/io/case_paths.hpp"
#include "segrheo/io/species_reader.hpp"
#include "segrheo/io/text_file.hpp"
#include "segrheo/io/yaml_reader.hpp"
#include "segrheo/model/case_validation.hpp"

namespace segrheo {

namespace {

// The methods a solver key is used by, as bits.
constexpr unsigned kClosedForm = 1, kSteady = 2, kTransient = 4, kAuto = 8;

unsigned method_bit(const std::string& method) {
  if (method == "closed_form") return kClosedForm;
  if (method == "steady") return kSteady;
  if (method == "transient") return kTransient;
  return kAuto;
}

std::string method_names(unsigned methods) {
  std::vector<std::string> names;
  if (methods & kClosedForm) names.push_back("closed_form");
  if (methods & kSteady) names.push_back("steady");
  if (methods & kTransient) names.push_back("transient");
  std::string out;
  for (std::size_t k = 0; k < names.size(); ++k)
    out += (k == 0 ? "" : (k + 1 == names.size() ? " or " : ", ")) + names[k];
  return out;
}

using Reader = YamlSectionReader;

// segregation.pairs of a mixture of three or more species: one entry {intruder, bed, and the pair
// model's pair_parameters} per pair of species, the intruder the larger (or equal) one
// (docs/case-format.md). The names are resolved here and each parameter read by its spec
// (required, default, only_with the section's choices); the values' rules (every pair once,
// ranges, the model's check) are validate_case's.
void read_species_pairs(Reader& rd, const YAML::Node& sec, const ClosureSpec& spec,
                        const ParameterSet& section, Mixture& m) {
  std::vector<const ParameterSpec*> used;
  std::string keys = "intruder, bed";
  for (const ParameterSpec& p : spec.pair_parameters)
    if (p.kind == ParameterSpec::Kind::real && applies(p, section)) {
      used.push_back(&p);
      keys += ", " + p.key;
    }
  const YAML::Node list = sec["pairs"];
  if (!list.IsDefined() || list.IsNull()) {
    rd.issue("segregation.pairs", line_of(sec),
             "missing required key: a mixture of " + std::to_string(m.species.size()) +
                 " species needs one entry per pair of species with " + keys +
                 " (segregation.model " + spec.name + ")");
    return;
  }
  if (!list.IsSequence()) {
    rd.issue("segregation.pairs", line_of(list), "must be a list of pairs of species");
    return;
  }
  auto index_of = [&](const std::string& name) -> std::optional<std::size_t> {
    for (std::size_t i = 0; i < m.species.size(); ++i)
      if (m.species[i].name == name) return i;
    return std::nullopt;
  };
  std::vector<std::string> names;
  for (const Species& sp : m.species) names.push_back(sp.name);
  for (std::size_t k = 0; k < list.size(); ++k) {
    const YAML::Node item = list[k];
    const std::string prefix = "segregation.pairs[" + std::to_string(k) + "]";
    if (!item.IsMap()) {
      rd.issue(prefix, line_of(item), "must be a mapping with " + keys);
      continue;
    }
    const int l = line_of(item);
    const auto intruder = rd.choice(item, prefix, "intruder", names, true, l);
    const auto bed = rd.choice(item, prefix, "bed", names, true, l);
    SpeciesPair pair;
    bool ok = intruder && bed;
    std::vector<std::string> known{"intruder", "bed"};
    for (const ParameterSpec* p : used) {
      known.push_back(p->key);
      const bool optional = !p->required || p->default_real;
      const auto v = rd.real(item, prefix, p->key, !optional, l);
      if (v)
        pair.values[p->key] = *v;
      else if (item[p->key].IsDefined() && !item[p->key].IsNull())
        ok = false;  // reported
      else if (p->default_real)
        pair.values[p->key] = *p->default_real;
      else if (p->required)
        ok = false;  // reported
    }
    rd.unknown_keys(item, prefix, known);
    if (!ok) continue;
    pair.larger = *index_of(*intruder);
    pair.smaller = *index_of(*bed);
    m.pairs.push_back(std::move(pair));
  }
}

// What a calibration file written by `segrheo calibrate` (calibration.yaml) provides for one
// closure section: its `provides.<section>` map of parameter values, and the size ratio it was
// measured at.
struct CalibrationValues {
  std::map<std::string, double> reals;
  std::optional<double> size_ratio;
  std::string path;
};

// Reads `calibration: FILE` of section `name`, FILE relative to the case file's directory.
std::optional<CalibrationValues> read_calibration(Reader& rd, const YAML::Node& sec,
                                                  const std::string& name) {
  const auto file = rd.text(sec, name, "calibration", false, line_of(sec));
  if (!file) return std::nullopt;
  const std::string key = name + ".calibration";
  const int line = line_of(sec["calibration"]);
  const std::filesystem::path path = case_relative_path(rd.file(), *file);
  CalibrationValues out;
  out.path = path.string();
  std::string text;
  try {
    text = read_case_file(out.path);  // a regular file only: /dev/zero would never end
  } catch (const ConfigError&) {
    rd.issue(key, line,
             "cannot open the calibration file '" + out.path + "' (" + kCasePathRule + ")");
    return std::nullopt;
  }
  try {
    const YAML::Node doc = load_single_document(text, out.path);
    const YAML::Node& root = doc;
    const YAML::Node provides = root.IsMap() ? root["provides"] : YAML::Node();
    if (!provides.IsDefined() || !provides.IsMap() || !provides[name].IsDefined() ||
        !provides[name].IsMap()) {
      rd.issue(key, line,
               "'" + out.path + "' has no 'provides: " + name +
                   ":' map (is it a calibration file written by segrheo calibrate?)");
      return std::nullopt;
    }
    for (const auto& kv : provides[name]) {
      out.reals[kv.first.as<std::string>()] = kv.second.as<double>();
    }
    const YAML::Node conditions = root["conditions"];
    if (conditions.IsMap() && conditions["size_ratio"].IsDefined()) {
      out.size_ratio = conditions["size_ratio"].as<double>();
    }
  } catch (const ConfigError& e) {
    rd.issue(key, line, "calibration file: " + std::string(e.what()));
    return std::nullopt;
  } catch (const std::exception& e) {
    rd.issue(key, line, "calibration file '" + out.path + "': " + e.what());
    return std::nullopt;
  }
  return out;
}

// What another reader takes from a closure section: the closure's parameters given per species
// pair instead (segregation.pairs) and the section's keys that hold them.
struct ReadElsewhere {
  std::set<std::string> parameters;  // the section's parameters read elsewhere
  std::vector<std::string> section_keys;
  std::string where;  // where they are read, for the message when the section gives one
};

// Reads a closure section: `model` (a registry name) and the chosen closure's parameters; with
// `calibration: FILE`, parameters the section does not give come from FILE (read_calibration),
// and `calibrated_size_ratio` is set to the size ratio FILE was measured at.
template <class Interface>
std::optional<ClosureChoice> read_closure(
    Reader& rd, const YAML::Node& root, const std::string& name,
    const ClosureRegistry<Interface>& registry, const std::string& default_model,
    std::vector<std::string>& warnings, std::map<std::string, std::string>& calibrated_from,
    const std::set<std::string>& overridden, std::optional<double>* calibrated_size_ratio = nullptr,
    const ReadElsewhere& elsewhere = {}) {
  const YAML::Node sec = rd.section(root, name, true);
  if (!sec) return std::nullopt;
  const int sec_line = line_of(sec);
  const auto calibration = read_calibration(rd, sec, name);
  if (calibration && calibrated_size_ratio) *calibrated_size_ratio = calibration->size_ratio;
  auto model = rd.choice(sec, name, "model", registry.names(), false, sec_line);
  if (!model) {
    if (sec["model"].IsDefined() && !sec["model"].IsNull()) return std::nullopt;  // reported
    model = default_model;
  }
  const ClosureEntry<Interface>* entry = registry.find(*model);
  ClosureChoice choice{*model, {}};
  std::vector<std::string> known{"model"};
  bool ok = true;
  if (sec["calibration"].IsDefined() && !calibration) ok = false;  // reported
  // Choices first, so that "only_with" conditions can be evaluated for the reals.
  for (const auto& p : entry->spec.parameters) {
    known.push_back(p.key);
    if (p.kind != ParameterSpec::Kind::choice) continue;
    auto v = rd.choice(sec, name, p.key, p.allowed, p.required, sec_line);
    if (v)
      choice.parameters.choices[p.key] = *v;
    else if (!p.required && !(sec[p.key].IsDefined() && !sec[p.key].IsNull()))
      choice.parameters.choices[p.key] = p.default_choice;
    else
      ok = false;
  }
  for (const auto& p : entry->spec.parameters) {
    if (p.kind != ParameterSpec::Kind::real) continue;
    const bool used = applies(p, choice.parameters);
    const bool given = sec[p.key].IsDefined() && !sec[p.key].IsNull();
    if (elsewhere.parameters.contains(p.key)) {
      if (given && used) {
        rd.issue(name + "." + p.key, line_of(sec[p.key]), "is given " + elsewhere.where);
        ok = false;
      } else if (given) {
        warnings.push_back(rd.file() + ":" + std::to_string(line_of(sec[p.key])) + ": '" + name +
                           "." + p.key + "' is ignored: it is used only with " + join(p.only_with));
      } else if (used && calibration && calibration->reals.count(p.key) != 0) {
        warnings.push_back(rd.file() + ":" + std::to_string(line_of(sec["calibration"])) +
                           ": the calibration file's " + name + "." + p.key +
                           " is not used: it is given " + elsewhere.where);
      }
      continue;
    }
    if (!used) {
      if (given)
        warnings.push_back(rd.file() + ":" + std::to_string(line_of(sec[p.key])) + ": '" + name +
                           "." + p.key + "' is ignored: it is used only with " + join(p.only_with));
      continue;
    }
    // A value set on the command line replaces the calibration file's.
    const bool calibrated = calibration && calibration->reals.count(p.key) != 0 &&
                            overridden.count(name + "." + p.key) == 0;
    if (calibrated && given) {
      rd.issue(
          name + "." + p.key, line_of(sec[p.key]),
          "given here and by the calibration file '" + calibration->path + "'; remove one of them");
      ok = false;
      continue;
    }
    auto v = calibrated ? std::optional<double>(calibration->reals.at(p.key))
                        : rd.real(sec, name, p.key, p.required && !p.default_real, sec_line);
    if (!v) {
      if (given || (p.required && !p.default_real)) {
        ok = false;
        continue;
      }
      v = p.default_real;
    }
    if (calibrated) calibrated_from[name + "." + p.key] = calibration->path;
    choice.parameters.reals[p.key] = *v;  // its range: validate_case
  }
  known.push_back("calibration");
  known.insert(known.end(), elsewhere.section_keys.begin(), elsewhere.section_keys.end());
  rd.unknown_keys(sec, name, known);
  if (!ok) return std::nullopt;
  return choice;
}

// The line a problem of validate_case is reported at: its key's, else its section's; a value
// that came from a calibration file points at the section's `calibration:` line.
int problem_line(const YAML::Node& root, const std::string& dotted,
                 const std::map<std::string, std::string>& calibrated_from, int item = -1,
                 const std::string& item_key = "") {
  const auto dot = dotted.find('.');
  const YAML::Node sec = root[dotted.substr(0, dot)];
  if (!sec.IsDefined() || !sec.IsMap()) return line_of(root);
  if (dot == std::string::npos) return line_of(sec);
  const YAML::Node node = sec[dotted.substr(dot + 1)];
  if (node.IsDefined() && node.IsSequence() && item >= 0 &&
      static_cast<std::size_t>(item) < node.size()) {
    // The item's key where the problem names one (segregation.pairs[1].k), else the item.
    const YAML::Node entry = node[static_cast<std::size_t>(item)];
    if (!item_key.empty() && entry.IsMap() && entry[item_key].IsDefined())
      return line_of(entry[item_key]);
    return line_of(entry);
  }
  if (node.IsDefined() && !node.IsNull()) return line_of(node);
  if (calibrated_from.count(dotted) != 0 && sec["calibration"].IsDefined())
    return line_of(sec["calibration"]);
  return line_of(sec);
}

// Reports validate_case's problems at their lines, leaving out those that rest on a value the
// reader already refused (the case holds a default there, not what the user wrote).
void report_validation(Reader& rd, const YAML::Node& root, const Case& c,
                       const std::map<std::string, std::string>& calibrated_from,
                       std::vector<std::string>& warnings) {
  std::set<std::string> failed_keys, failed_sections;
  for (const auto& issue : rd.issues()) {
    failed_keys.insert(issue.key);
    failed_sections.insert(issue.key.substr(0, issue.key.find('.')));
  }
  const auto rests_on_refused = [&](const CaseProblem& p) {
    if (failed_keys.count(p.key) != 0 || (!p.line_at.empty() && failed_keys.count(p.line_at)))
      return true;
    for (const auto& s : p.involves)
      if (failed_sections.count(s) != 0) return true;
    return false;
  };
  const CaseValidation v = validate_case(c);
  // closed_form needs a pair of closures that has one: the solvers' registry says which.
  if (c.solver.method == "closed_form" && !c.mixture.multicomponent() &&
      c.mixture.density_ratio == 1.0 && find_closed_form(c) == nullptr &&
      failed_sections.count("segregation") == 0 && failed_sections.count("diffusion") == 0)
    rd.issue("solver.method", problem_line(root, "solver.method", calibrated_from),
             "closed_form: segregation.model " + c.segregation.model + " with diffusion.model " +
                 c.diffusion.model + " has no closed form (these pairs have one: " +
                 closed_form_pairs() + "); use steady, transient or auto");
  for (const auto& p : v.errors) {
    if (rests_on_refused(p)) continue;
    const auto from = calibrated_from.find(p.key);
    const auto item_key = p.key.rfind("].");
    rd.issue(
        p.key,
        problem_line(root, p.line_at.empty() ? p.key : p.line_at, calibrated_from, p.item,
                     item_key == std::string::npos ? "" : p.key.substr(item_key + 2)),
        p.message + (from == calibrated_from.end()
                         ? ""
                         : "; the value comes from the calibration file '" + from->second + "'"));
  }
  for (const auto& p : v.warnings) {
    if (rests_on_refused(p)) continue;
    warnings.push_back(rd.file() + ":" +
                       std::to_string(problem_line(root, p.key, calibrated_from)) + ": " +
                       p.message);
  }
}

// The sweep: section (for `segrheo sweep`): `over`, a map of case keys to a list of values or
// "LOW:HIGH:N", and `zip`. Whether the values suit the keys is decided point by point.
void read_sweep(Reader& rd, const YAML::Node& root, Case& c) {
  const YAML::Node sec = rd.section(root, "sweep", false);
  if (!sec) return;
  const int l = line_of(sec);
  SweepPlan plan;
  if (auto z = rd.boolean(sec, "sweep", "zip")) plan.zip = *z;
  const YAML::Node over = sec["over"];
  if (!over.IsDefined() || over.IsNull()) {
    rd.issue("sweep.over", l,
             "missing required key: the swept keys and their values, e.g. over: "
             "{mixture.large_fraction: [0.2, 0.5, 0.8]}");
  } else if (!over.IsMap()) {
    rd.issue("sweep.over", line_of(over),
             "must be a mapping of case keys to lists of values (or LOW:HIGH:N)");
  } else {
    for (const auto& kv : over) {
      const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : std::string("?");
      const std::string dotted = "sweep.over." + key;
      try {
        if (kv.second.IsScalar()) {
          plan.axes.push_back(parse_sweep_axis(key + "=" + kv.second.Scalar()));
          continue;
        }
        if (!kv.second.IsSequence() || kv.second.size() == 0) {
          rd.issue(dotted, line_of(kv.first),
                   "must be a list of values, e.g. [0.2, 0.5], or LOW:HIGH:N");
          continue;
        }
        SweepAxis axis{parse_case_override(key + "=x").key, {}};
        for (const auto& item : kv.second) {
          YAML::Emitter e;
          e << YAML::Flow << item;  // a list value (output.times) as --set takes it
          axis.values.push_back(item.IsScalar() ? item.Scalar() : std::string(e.c_str()));
        }
        plan.axes.push_back(std::move(axis));
      } catch (const std::invalid_argument& e) {
        rd.issue(dotted, line_of(kv.first), e.what());
      }
    }
  }
  rd.unknown_keys(sec, "sweep", {"over", "zip"});
  if (plan.axes.empty()) return;
  try {
    (void)sweep_points(plan);
    c.sweep = std::move(plan);
  } catch (const std::invalid_argument& e) {
    rd.issue("sweep", l, e.what());
  }
}

LoadedCase parse(const std::string& text, const std::string& source,
                 const CaseOverrides& overrides) {
  Reader rd(source);
  YAML::Node loaded = load_single_document(text, source);
  apply_case_overrides(loaded, overrides, source);
  std::set<std::string> overridden;
  for (const auto& o : overrides) overridden.insert(o.key);
  // Read through a const node: yaml-cpp's non-const operator[] may add keys.
  const YAML::Node& root = loaded;
  if (!root.IsMap()) {
    throw ConfigError({{source, "", line_of(root),
                        "a case file must be a YAML mapping with sections mixture, flow, "
                        "segregation, diffusion, rheology, solver, output"}});
  }

  // Reading only: types, names, unknown keys and calibration files. The rules the values must
  // meet are validate_case's (model/case_validation), reported at the end.
  LoadedCase out;
  Case& c = out.value;
  c.source = source;
  for (const auto& o : overrides) c.overrides.push_back(o.text());
  rd.unknown_keys(root, "",
                  {"description", "mixture", "flow", "segregation", "diffusion", "rheology",
                   "solver", "initial", "output", "sweep"});
  if (root["description"].IsDefined() && !root["description"].IsScalar() &&
      !root["description"].IsNull())
    rd.issue("description", line_of(root["description"]), "must be a string");

  // mixture
  bool ratio_read = false;
  if (const YAML::Node sec = rd.section(root, "mixture", true); sec && sec["species"]) {
    for (const char* key : {"size_ratio", "large_fraction", "density_ratio"})
      if (sec[key])
        rd.issue(std::string("mixture.") + key, line_of(sec[key]),
                 "give the mixture either as species (mixture.species with mixture.fractions) "
                 "or by the binary keys size_ratio, large_fraction, density_ratio, not both");
    read_species(rd, sec, c.mixture);
    ratio_read = true;
    rd.unknown_keys(sec, "mixture",
                    {"species", "fractions", "size_ratio", "large_fraction", "density_ratio"});
  } else if (sec) {
    const int l = line_of(sec);
    auto r = rd.real(sec, "mixture", "size_ratio", true, l);
    auto ft = rd.real(sec, "mixture", "large_fraction", true, l);
    auto rho = rd.real(sec, "mixture", "density_ratio", false, l);
    if (r) c.mixture.size_ratio = *r;
    if (ft) c.mixture.large_fraction = *ft;
    if (rho) c.mixture.density_ratio = *rho;
    ratio_read = r.has_value();
    rd.unknown_keys(sec, "mixture", {"size_ratio", "large_fraction", "density_ratio"});
  }

  // flow
  if (const YAML::Node sec = rd.section(root, "flow", true)) {
    const int l = line_of(sec);
    auto th = rd.real(sec, "flow", "inclination_deg", true, l);
    auto h = rd.real(sec, "flow", "height", true, l);
    auto slip = rd.real(sec, "flow", "base_slip", false, l);
    if (th) c.flow.inclination_deg = *th;
    if (h) c.flow.height = *h;
    if (slip) c.flow.base_slip = *slip;
    rd.unknown_keys(sec, "flow", {"inclination_deg", "height", "base_slip"});
  }

  std::optional<double> calibrated_ratio;
  std::map<std::string, std::string> calibrated_from;  // dotted key -> calibration file
  // Three or more species: the pair model of segregation.model (the binary model's section keys)
  // takes some parameters per pair; those it requires are read there, not in the section.
  const bool multicomponent = c.mixture.multicomponent();
  const ClosureEntry<PairSegregation>* pair_model = nullptr;
  ReadElsewhere per_pair;
  if (multicomponent) {
    std::string name = "force_based";
    const YAML::Node sec = root["segregation"];
    if (sec.IsDefined() && sec.IsMap()) {
      const YAML::Node model = sec["model"];
      if (model.IsDefined() && model.IsScalar()) name = model.Scalar();
    }
    pair_model = pair_segregation_fluxes().find(name);
    per_pair.section_keys = {"pairs"};
    per_pair.where = "per pair of species in segregation.pairs with " +
                     std::to_string(c.mixture.species.size()) + " species";
    if (pair_model != nullptr)
      for (const ParameterSpec& p : pair_model->spec.pair_parameters)
        if (p.required || p.default_real) per_pair.parameters.insert(p.key);
  }
  auto seg = read_closure(rd, root, "segregation", segregation_fluxes(), "force_based",
                          out.warnings, calibrated_from, overridden, &calibrated_ratio, per_pair);
  if (seg && pair_model != nullptr)
    read_species_pairs(rd, root["segregation"], pair_model->spec, seg->parameters, c.mixture);
  if (seg && calibrated_ratio && ratio_read && !multicomponent &&
      std::abs(*calibrated_ratio - c.mixture.size_ratio) > 1e-9 * c.mixture.size_ratio) {
    rd.issue("segregation.calibration", line_of(root["segregation"]["calibration"]),
             "the calibration file was measured at size ratio " + fmt_g(*calibrated_ratio) +
                 ", the mixture has size_ratio " + fmt_g(c.mixture.size_ratio));
  }
  auto dif = read_closure(rd, root, "diffusion", diffusivities(), "shear_scaled", out.warnings,
                          calibrated_from, overridden);
  auto rhe = read_closure(rd, root, "rheology", rheologies(), "mu_I", out.warnings, calibrated_from,
                          overridden);
  if (seg) c.segregation = *seg;
  if (dif) c.diffusion = *dif;
  if (rhe) c.rheology = *rhe;

  // solver
  // Keys used by which methods; a key the method does not use is reported as ignored, not
  // refused. Under auto the method is known only once the whole case is read (solver_choice.hpp),
  // so its keys are read for every method and the warnings wait until then.
  struct GivenKey {
    std::string key;
    int line;
    unsigned methods;
  };
  std::vector<GivenKey> given_solver_keys;
  // A species all but absent from a layer (fractions of 1e-30 near the surface) is kept >= 0 by
  // the scheme in exact time, and by BDF to its absolute tolerance: for three or more species
  // that tolerance defaults to round-off (docs/theory.md, "Mixtures of N species").
  if (multicomponent) c.solver.atol = kMulticomponentAbsoluteTolerance;
  if (const YAML::Node sec = rd.section(root, "solver", false)) {
    const int l = line_of(sec);
    if (auto m = rd.choice(sec, "solver", "method", {"auto", "closed_form", "steady", "transient"},
                           false, l))
      c.solver.method = *m;
    const unsigned method = method_bit(c.solver.method);
    auto used = [&](const std::string& key, unsigned methods) {
      const YAML::Node node = sec[key];
      if (!node.IsDefined() || node.IsNull()) return false;
      if (method == kAuto) {
        given_solver_keys.push_back({key, line_of(node), methods});
        return true;
      }
      if ((methods & method) == 0) {
        out.warnings.push_back(
            rd.file() + ":" + std::to_string(line_of(node)) + ": 'solver." + key +
            "' is ignored: it is used only with solver.method: " + method_names(methods));
        return false;
      }
      return true;
    };
    // An int setting: values beyond its range are refused here, before they are narrowed.
    auto integer_in = [&](const std::string& key, IntegerRange range, unsigned methods) {
      std::optional<long> v;
      if (!used(key, methods)) return v;
      v = rd.integer(sec, "solver", key);
      if (v && (*v < range.low || *v > range.high)) {
        rd.issue("solver." + key, line_of(sec[key]),
                 key + " = " + std::to_string(*v) + " must lie in [" + std::to_string(range.low) +
                     ", " + std::to_string(range.high) + "]");
        v.reset();
      }
      return v;
    };
    auto real = [&](const std::string& key, unsigned methods) {
      std::optional<double> v;
      if (used(key, methods)) v = rd.real(sec, "solver", key, false, l);
      return v;
    };
    auto choice = [&](const std::string& key, const std::vector<std::string>& allowed,
                      unsigned methods) {
      std::optional<std::string> v;
      if (used(key, methods)) v = rd.choice(sec, "solver", key, allowed, false, l);
      return v;
    };
    auto boolean = [&](const std::string& key, unsigned methods) {
      std::optional<bool> v;
      if (used(key, methods)) v = rd.boolean(sec, "solver", key);
      return v;
    };
    constexpr unsigned kFiniteVolume = kSteady | kTransient;
    if (auto n = integer_in("points", kPointsRange, kClosedForm))
      c.solver.points = static_cast<int>(*n);
    if (auto n = integer_in("cells", kCellsRange, kFiniteVolume))
      c.solver.cells = static_cast<int>(*n);
    if (auto n = integer_in("max_steps", kMaxStepsRange, kTransient)) c.solver.max_steps = *n;
    if (auto g = choice("grid", {"uniform", "clustered"}, kFiniteVolume)) c.solver.grid = *g;
    if (auto v = choice("scheme", face_flux_scheme_names(), kFiniteVolume)) c.solver.scheme = *v;
    if (auto v = choice("extrapolation", {"none", "richardson"}, kSteady))
      c.solver.extrapolation = *v;
    if (auto v = choice("momentum", {"quasi_steady", "inertial"}, kTransient))
      c.solver.momentum = *v;
    if (auto v = choice("integrator", {"auto", "rodas3", "ida"}, kTransient))
      c.solver.integrator = *v;
    if (auto v = real("stretching", kFiniteVolume)) c.solver.stretching = *v;
    // Three or more species reach the steady state by time stepping under either method.
    const unsigned time_stepping = multicomponent ? kFiniteVolume : kTransient;
    if (auto v = real("rtol", time_stepping)) c.solver.rtol = *v;
    if (auto v = real("atol", time_stepping)) c.solver.atol = *v;
    if (auto v = real("t_end", time_stepping)) c.solver.t_end = *v;
    if (auto v = real("steady_tolerance", time_stepping)) c.solver.steady_tolerance = *v;
    if (auto v = real("regularization", kTransient)) c.solver.regularization = *v;
    if (auto v = boolean("dilatancy", kTransient)) c.solver.dilatancy = *v;
    if (auto v = boolean("newton_finish", kTransient)) c.solver.newton_finish = *v;
    rd.unknown_keys(sec, "solver",
                    {"method", "points", "cells", "grid", "stretching", "scheme", "extrapolation",
                     "momentum", "integrator", "rtol", "atol", "t_end", "steady_tolerance",
                     "regularization", "max_steps", "dilatancy", "newton_finish"});
    const bool maybe_transient = (method & (kTransient | kAuto)) != 0;
    if (maybe_transient && c.solver.dilatancy && c.solver.momentum != "inertial") {
      out.warnings.push_back(rd.file() + ":" + std::to_string(line_of(sec["dilatancy"])) +
                             ": 'solver.dilatancy' has no effect with quasi_steady momentum: I, "
                             "hence phi(I), is uniform there");
      c.solver.dilatancy = false;
    }
    if ((method & (kFiniteVolume | kAuto)) != 0 && c.solver.grid != "clustered" &&
        sec["stretching"].IsDefined())
      out.warnings.push_back(rd.file() + ":" + std::to_string(line_of(sec["stretching"])) +
                             ": 'solver.stretching' is ignored: it is used only with grid: "
                             "clustered");
  }
  const bool transient =
      c.solver.method == "transient" || c.solver.method == "auto";  // auto: perhaps
  int initial_line = 0;

  // initial (transient only)
  if (const YAML::Node sec = rd.section(root, "initial", false)) {
    const int l = line_of(sec);
    initial_line = l;
    if (!transient)
      out.warnings.push_back(rd.file() + ":" + std::to_string(l) +
                             ": section 'initial' is ignored: it is used only with "
                             "solver.method: transient");
    if (auto v =
            rd.choice(sec, "initial", "composition",
                      {"well_mixed", "small_near_base", "large_near_base", "from_file"}, false, l))
      c.initial.composition = *v;
    if (auto v = rd.choice(sec, "initial", "velocity", {"rest", "steady", "from_file"}, false, l))
      c.initial.velocity = *v;
    if (auto v = rd.text(sec, "initial", "file", false, l)) {
      const std::filesystem::path file = case_relative_path(source, *v);
      std::error_code ec;
      const auto absolute = std::filesystem::absolute(file, ec);
      c.initial.file = (ec ? file : absolute).lexically_normal().string();
      if (transient && !std::filesystem::is_regular_file(c.initial.file, ec))
        rd.issue("initial.file", line_of(sec["file"]),
                 "no such file: " + c.initial.file + " (" + kCasePathRule + ")");
    }
    if (transient && c.initial.velocity != "rest" && c.solver.momentum != "inertial" &&
        sec["velocity"].IsDefined())
      out.warnings.push_back(rd.file() + ":" + std::to_string(line_of(sec["velocity"])) +
                             ": 'initial.velocity' is ignored: quasi_steady momentum has no "
                             "velocity state");
    rd.unknown_keys(sec, "initial", {"composition", "velocity", "file"});
  }

  // output
  if (const YAML::Node sec = rd.section(root, "output", false)) {
    const int l = line_of(sec);
    if (auto d = rd.text(sec, "output", "directory", false, l))
      c.output.directory = d->empty() ? *d : case_relative_path(source, *d);
    if (auto p = rd.boolean(sec, "output", "plot")) c.output.plot = *p;
    if (auto m = rd.boolean(sec, "output", "spacetime")) {
      c.output.spacetime = *m;
      if (!transient)
        out.warnings.push_back(rd.file() + ":" + std::to_string(line_of(sec["spacetime"])) +
                               ": 'output.spacetime' is ignored: it is used only with "
                               "solver.method: transient");
    }
    const YAML::Node times = sec["times"];
    if (times.IsDefined() && !times.IsNull()) {
      if (!transient)
        out.warnings.push_back(rd.file() + ":" + std::to_string(line_of(times)) +
                               ": 'output.times' is ignored: it is used only with "
                               "solver.method: transient");
      if (!times.IsSequence()) {
        rd.issue("output.times", line_of(times),
                 "must be a list of times, e.g. [0, 100, 1000] (in sqrt(d_S/g))");
      } else {
        // An item that is not a number is kept as NaN, so that validate_case reports it by its
        // place in the list.
        for (std::size_t k = 0; k < times.size(); ++k) {
          double t = 0.0;
          const YAML::Node item = times[k];
          if (!item.IsScalar() || !YAML::convert<double>::decode(item, t))
            t = std::numeric_limits<double>::quiet_NaN();
          c.output.times.push_back(t);
        }
      }
    }
    rd.unknown_keys(sec, "output", {"directory", "plot", "spacetime", "times"});
  }

  if (c.solver.method == "auto") {
    const SolverChoice choice = choose_solver(c);
    c.solver.method = choice.method;
    c.solver.auto_method = choice.method;
    c.solver.method_reason = "auto: " + choice.reason;
    const unsigned method = method_bit(choice.method);
    const std::string chose =
        " is ignored: solver.method auto chose " + choice.method + " (" + choice.reason + ")";
    for (const GivenKey& k : given_solver_keys)
      if ((k.methods & method) == 0)
        out.warnings.push_back(rd.file() + ":" + std::to_string(k.line) + ": 'solver." + k.key +
                               "'" + chose);
    if (initial_line > 0 && choice.method != "transient")
      out.warnings.push_back(rd.file() + ":" + std::to_string(initial_line) +
                             ": section 'initial'" + chose);
  }
  read_sweep(rd, root, c);
  report_validation(rd, root, c, calibrated_from, out.warnings);
  if (!rd.issues().empty()) throw ConfigError(attribute_to_overrides(rd.issues(), overrides));
  out.warnings = attribute_warnings_to_overrides(std::move(out.warnings), source, overrides);
  return out;
}

// With a mixture of three or more species, the segregation section holds its pairs too.
void emit_closure(YAML::Emitter& e, const std::string& name, const ClosureChoice& choice,
                  const Mixture* pairs_of = nullptr) {
  e << YAML::Key << name << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "model" << YAML::Value << choice.model;
  for (const auto& [k, v] : choice.parameters.choices) e << YAML::Key << k << YAML::Value << v;
  for (const auto& [k, v] : choice.parameters.reals)
    e << YAML::Key << k << YAML::Value << round_trip_text(v);
  if (pairs_of != nullptr && pairs_of->multicomponent()) {
    e << YAML::Key << "pairs" << YAML::Value << YAML::BeginSeq;
    // Each pair's keys in the order of its model's spec, as a user writes them.
    const auto* model = pair_segregation_fluxes().find(choice.model);
    for (const SpeciesPair& p : pairs_of->pairs) {
      e << YAML::Flow << YAML::BeginMap << YAML::Key << "intruder" << YAML::Value
        << pairs_of->species[p.larger].name << YAML::Key << "bed" << YAML::Value
        << pairs_of->species[p.smaller].name;
      if (model != nullptr)
        for (const ParameterSpec& spec : model->spec.pair_parameters)
          if (const auto it = p.values.find(spec.key); it != p.values.end())
            e << YAML::Key << it->first << YAML::Value << round_trip_text(it->second);
      e << YAML::EndMap;
    }
    e << YAML::EndSeq;
  }
  e << YAML::EndMap;
}

}  // namespace

LoadedCase load_case_text(const std::string& text, const std::string& source,
                          const CaseOverrides& overrides) {
  try {
    return parse(text, source, overrides);
  } catch (const ConfigError&) {
    throw;
  } catch (const std::exception& e) {
    // Anything yaml-cpp or a closure throws on odd input becomes a located ConfigError.
    throw ConfigError({{source, "", 0, std::string("cannot read case: ") + e.what()}});
  }
}

LoadedCase load_case_file(const std::string& path, const CaseOverrides& overrides) {
  return load_case_text(read_case_file(path), path, overrides);
}

std::string resolved_case_yaml(const Case& c, const std::optional<std::string>& directory_as) {
  YAML::Emitter e;
  e << YAML::BeginMap;
  e << YAML::Key << "mixture" << YAML::Value << YAML::BeginMap;
  if (c.mixture.multicomponent()) {
    e << YAML::Key << "species" << YAML::Value << YAML::BeginSeq;
    for (const Species& sp : c.mixture.species)
      e << YAML::Flow << YAML::BeginMap << YAML::Key << "name" << YAML::Value << sp.name
        << YAML::Key << "diameter" << YAML::Value << round_trip_text(sp.diameter) << YAML::Key
        << "density" << YAML::Value << round_trip_text(sp.density) << YAML::EndMap;
    e << YAML::EndSeq;
    e << YAML::Key << "fractions" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (const Species& sp : c.mixture.species) e << round_trip_text(sp.fraction);
    e << YAML::EndSeq;
  } else if (!c.mixture.names.empty()) {
    // The species form, in units of S.
    e << YAML::Key << "species" << YAML::Value << YAML::BeginSeq;
    e << YAML::Flow << YAML::BeginMap << YAML::Key << "name" << YAML::Value
      << c.mixture.small_name() << YAML::Key << "diameter" << YAML::Value << 1 << YAML::EndMap;
    e << YAML::Flow << YAML::BeginMap << YAML::Key << "name" << YAML::Value
      << c.mixture.large_name() << YAML::Key << "diameter" << YAML::Value
      << round_trip_text(c.mixture.size_ratio) << YAML::Key << "density" << YAML::Value
      << round_trip_text(c.mixture.density_ratio) << YAML::EndMap;
    e << YAML::EndSeq;
    e << YAML::Key << "fractions" << YAML::Value << YAML::Flow << YAML::BeginSeq
      << round_trip_text(1.0 - c.mixture.large_fraction)
      << round_trip_text(c.mixture.large_fraction) << YAML::EndSeq;
  } else {
    e << YAML::Key << "size_ratio" << YAML::Value << round_trip_text(c.mixture.size_ratio);
    e << YAML::Key << "large_fraction" << YAML::Value << round_trip_text(c.mixture.large_fraction);
    if (c.mixture.density_ratio != 1.0)  // the default, left out as the file did
      e << YAML::Key << "density_ratio" << YAML::Value << round_trip_text(c.mixture.density_ratio);
  }
  e << YAML::EndMap;
  e << YAML::Key << "flow" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "inclination_deg" << YAML::Value << round_trip_text(c.flow.inclination_deg);
  e << YAML::Key << "height" << YAML::Value << round_trip_text(c.flow.height);
  e << YAML::Key << "base_slip" << YAML::Value << round_trip_text(c.flow.base_slip);
  e << YAML::EndMap;
  emit_closure(e, "segregation", c.segregation, &c.mixture);
  emit_closure(e, "diffusion", c.diffusion);
  emit_closure(e, "rheology", c.rheology);
  e << YAML::Key << "solver" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "method" << YAML::Value << c.solver.method;
  if (c.solver.method == "closed_form") {
    e << YAML::Key << "points" << YAML::Value << c.solver.points;
  } else {
    e << YAML::Key << "cells" << YAML::Value << c.solver.cells;
    e << YAML::Key << "grid" << YAML::Value << c.solver.grid;
    if (c.solver.grid == "clustered")
      e << YAML::Key << "stretching" << YAML::Value << round_trip_text(c.solver.stretching);
    e << YAML::Key << "scheme" << YAML::Value << c.solver.scheme;
  }
  if (c.solver.method == "steady")
    e << YAML::Key << "extrapolation" << YAML::Value << c.solver.extrapolation;
  if (c.solver.method == "transient") {
    e << YAML::Key << "momentum" << YAML::Value << c.solver.momentum;
    e << YAML::Key << "integrator" << YAML::Value << c.solver.integrator;
    if (c.solver.momentum == "quasi_steady")
      e << YAML::Key << "newton_finish" << YAML::Value << c.solver.newton_finish;
    e << YAML::Key << "rtol" << YAML::Value << round_trip_text(c.solver.rtol);
    e << YAML::Key << "atol" << YAML::Value << round_trip_text(c.solver.atol);
    e << YAML::Key << "t_end" << YAML::Value << round_trip_text(c.solver.t_end);
    e << YAML::Key << "steady_tolerance" << YAML::Value
      << round_trip_text(c.solver.steady_tolerance);
    if (c.solver.momentum == "inertial") {
      e << YAML::Key << "regularization" << YAML::Value << round_trip_text(c.solver.regularization);
      e << YAML::Key << "dilatancy" << YAML::Value << c.solver.dilatancy;
    }
    e << YAML::Key << "max_steps" << YAML::Value << c.solver.max_steps;
  }
  e << YAML::EndMap;
  if (c.solver.method == "transient") {
    e << YAML::Key << "initial" << YAML::Value << YAML::BeginMap;
    e << YAML::Key << "composition" << YAML::Value << c.initial.composition;
    if (c.solver.momentum == "inertial")
      e << YAML::Key << "velocity" << YAML::Value << c.initial.velocity;
    if (!c.initial.file.empty())
      e << YAML::Key << "file" << YAML::Value << YAML::DoubleQuoted << c.initial.file;
    e << YAML::EndMap;
  }
  e << YAML::Key << "output" << YAML::Value << YAML::BeginMap;
  // Absolute, so that the resolved case names the same directory wherever it is read from.
  std::error_code ec;
  const auto directory = std::filesystem::absolute(c.output.directory, ec);
  e << YAML::Key << "directory" << YAML::Value << YAML::DoubleQuoted
    << (directory_as ? *directory_as
        : ec         ? c.output.directory
                     : directory.lexically_normal().string());
  e << YAML::Key << "plot" << YAML::Value << c.output.plot;
  if (c.solver.method == "transient")
    e << YAML::Key << "spacetime" << YAML::Value << c.output.spacetime;
  if (c.solver.method == "transient" && !c.output.times.empty()) {
    e << YAML::Key << "times" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (double t : c.output.times) e << round_trip_text(t);
    e << YAML::EndSeq;
  }
  e << YAML::EndMap;
  e << YAML::EndMap;
  std::string settings;
  for (const auto& o : c.overrides) settings += " --set " + o;
  return std::string("# Resolved from ") + c.source + (settings.empty() ? "" : " with" + settings) +
         ": every default filled in.\n" + e.c_str() + "\n";
}

std::string nearest_key(const std::string& word, const std::vector<std::string>& candidates) {
  // Levenshtein distance, case-insensitive.
  auto lower = [](std::string s) {
    for (auto& ch : s) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    return s;
  };
  const std::string a = lower(word);
  std::string best;
  std::size_t best_d = std::string::npos;
  for (const auto& cand : candidates) {
    const std::string b = lower(cand);
    std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
      cur[0] = i;
      for (std::size_t j = 1; j <= b.size(); ++j)
        cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] != b[j - 1])});
      std::swap(prev, cur);
    }
    if (prev[b.size()] < best_d) {
      best_d = prev[b.size()];
      best = cand;
    }
  }
  const std::size_t allowed = std::max<std::size_t>(2, a.size() / 3);
  return best_d <= allowed ? best : std::string();
}

}  // namespace segrheo
