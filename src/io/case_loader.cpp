#include "segrheo/io/case_loader.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>

#include "segrheo/closures/registry.hpp"
#include "segrheo/errors.hpp"
#include "segrheo/format.hpp"

namespace segrheo {

namespace {

constexpr double kPi = 3.14159265358979323846;

int line_of(const YAML::Node& node) {
  // yaml-cpp marks are 0-based; a default (null) mark has line -1.
  const YAML::Mark mark = node.Mark();
  return mark.line >= 0 ? mark.line + 1 : 0;
}

std::string join(const std::vector<std::string>& words, const std::string& sep = ", ") {
  std::string out;
  for (const auto& w : words) {
    if (!out.empty()) out += sep;
    out += w;
  }
  return out;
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

// Collects issues for one file and reads typed values from map sections, remembering which keys
// each section used so that the rest can be reported as unknown.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  void issue(const std::string& key, int line, const std::string& message) {
    issues_.push_back({file_, key, line, message});
  }
  [[nodiscard]] const std::vector<ConfigIssue>& issues() const { return issues_; }
  [[nodiscard]] const std::string& file() const { return file_; }

  // A map section at `key` of `parent`; absent -> undefined node (false in a condition); not a
  // map -> issue, undefined node. (A default YAML::Node() is a defined null node, which is true.)
  YAML::Node section(const YAML::Node& parent, const std::string& key, bool required) {
    const YAML::Node node = parent[key];
    if (!node.IsDefined() || node.IsNull()) {
      if (required) issue(key, line_of(parent), "missing required section '" + key + "'");
      return YAML::Node(YAML::NodeType::Undefined);
    }
    if (!node.IsMap()) {
      issue(key, line_of(node), "must be a mapping of keys to values");
      return YAML::Node(YAML::NodeType::Undefined);
    }
    return node;
  }

  std::optional<double> real(const YAML::Node& sec, const std::string& prefix,
                             const std::string& key, bool required, int section_line) {
    const YAML::Node node = present(sec, key);
    const std::string dotted = prefix + "." + key;
    if (!node) {
      if (required) issue(dotted, section_line, "missing required key");
      return std::nullopt;
    }
    if (!node.IsScalar()) {
      issue(dotted, line_of(node), "must be a number");
      return std::nullopt;
    }
    double v = 0.0;
    const std::string text = node.Scalar();
    if (!YAML::convert<double>::decode(node, v) || text.empty()) {
      issue(dotted, line_of(node), "must be a number, got '" + text + "'");
      return std::nullopt;
    }
    if (!std::isfinite(v)) {
      issue(dotted, line_of(node), "must be a finite number, got '" + text + "'");
      return std::nullopt;
    }
    return v;
  }

  std::optional<std::string> text(const YAML::Node& sec, const std::string& prefix,
                                  const std::string& key, bool required, int section_line) {
    const YAML::Node node = present(sec, key);
    const std::string dotted = prefix + "." + key;
    if (!node) {
      if (required) issue(dotted, section_line, "missing required key");
      return std::nullopt;
    }
    if (!node.IsScalar()) {
      issue(dotted, line_of(node), "must be a single value (a string)");
      return std::nullopt;
    }
    return node.Scalar();
  }

  std::optional<std::string> choice(const YAML::Node& sec, const std::string& prefix,
                                    const std::string& key, const std::vector<std::string>& allowed,
                                    bool required, int section_line) {
    auto value = text(sec, prefix, key, required, section_line);
    if (!value) return std::nullopt;
    if (std::find(allowed.begin(), allowed.end(), *value) == allowed.end()) {
      std::string msg = "'" + *value + "' is not allowed; allowed: " + join(allowed);
      const std::string near = nearest_key(*value, allowed);
      if (!near.empty()) msg += " (did you mean '" + near + "'?)";
      issue(prefix + "." + key, line_of(sec[key]), msg);
      return std::nullopt;
    }
    return value;
  }

  std::optional<bool> boolean(const YAML::Node& sec, const std::string& prefix,
                              const std::string& key) {
    const YAML::Node node = present(sec, key);
    if (!node) return std::nullopt;
    bool v = false;
    if (!node.IsScalar() || !YAML::convert<bool>::decode(node, v)) {
      issue(prefix + "." + key, line_of(node), "must be true or false");
      return std::nullopt;
    }
    return v;
  }

  std::optional<long> integer(const YAML::Node& sec, const std::string& prefix,
                              const std::string& key) {
    const YAML::Node node = present(sec, key);
    if (!node) return std::nullopt;
    long v = 0;
    const std::string s = node.IsScalar() ? node.Scalar() : std::string();
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (!node.IsScalar() || ec != std::errc() || end != s.data() + s.size() || s.empty()) {
      issue(prefix + "." + key, line_of(node), "must be an integer, got '" + s + "'");
      return std::nullopt;
    }
    return v;
  }

  // Reports every key of `sec` that was not read, with the nearest known key.
  void unknown_keys(const YAML::Node& sec, const std::string& prefix,
                    const std::vector<std::string>& known) {
    if (!sec || !sec.IsMap()) return;
    std::set<std::string> seen;
    for (const auto& kv : sec) {
      const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : std::string("?");
      if (!seen.insert(key).second) {
        // yaml-cpp keeps both and reads the first: say so rather than drop one silently.
        issue(prefix.empty() ? key : prefix + "." + key, line_of(kv.first),
              "duplicate key: it is given more than once in this section");
        continue;
      }
      if (std::find(known.begin(), known.end(), key) != known.end()) continue;
      std::string msg = "unknown key";
      const std::string near = nearest_key(key, known);
      if (!near.empty()) msg += "; did you mean '" + near + "'?";
      msg += " Known keys here: " + join(known);
      issue(prefix.empty() ? key : prefix + "." + key, line_of(kv.first), msg);
    }
  }

 private:
  static YAML::Node present(const YAML::Node& sec, const std::string& key) {
    if (!sec || !sec.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
    YAML::Node node = sec[key];
    if (!node.IsDefined() || node.IsNull()) return YAML::Node(YAML::NodeType::Undefined);
    return node;
  }

  std::string file_;
  std::vector<ConfigIssue> issues_;
};

// Does a parameter's "only_with" condition ("alpha=quadratic") hold for these choices?
bool condition_holds(const ParameterSpec& spec, const ParameterSet& set) {
  for (const auto& cond : spec.only_with) {
    const auto eq = cond.find('=');
    const std::string key = cond.substr(0, eq);
    const std::string value = cond.substr(eq + 1);
    if (!set.choices.contains(key) || set.choices.at(key) != value) return false;
  }
  return true;
}

// Reads a closure section: `model` (a registry name) and the chosen closure's parameters.
template <class Interface>
std::optional<ClosureChoice> read_closure(Reader& rd, const YAML::Node& root,
                                          const std::string& name,
                                          const ClosureRegistry<Interface>& registry,
                                          const std::string& default_model,
                                          std::vector<std::string>& warnings) {
  const YAML::Node sec = rd.section(root, name, true);
  if (!sec) return std::nullopt;
  const int sec_line = line_of(sec);
  auto model = rd.choice(sec, name, "model", registry.names(), false, sec_line);
  if (!model) {
    if (sec["model"].IsDefined() && !sec["model"].IsNull()) return std::nullopt;  // reported
    model = default_model;
  }
  const ClosureEntry<Interface>* entry = registry.find(*model);
  ClosureChoice choice{*model, {}};
  std::vector<std::string> known{"model"};
  bool ok = true;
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
    const bool used = condition_holds(p, choice.parameters);
    const bool given = sec[p.key].IsDefined() && !sec[p.key].IsNull();
    if (!used) {
      if (given)
        warnings.push_back(rd.file() + ":" + std::to_string(line_of(sec[p.key])) + ": '" + name +
                           "." + p.key + "' is ignored: it is used only with " + join(p.only_with));
      continue;
    }
    auto v = rd.real(sec, name, p.key, p.required && !p.default_real, sec_line);
    if (!v) {
      if (given || (p.required && !p.default_real)) {
        ok = false;
        continue;
      }
      v = p.default_real;
    }
    if (!within(*v, p)) {
      rd.issue(name + "." + p.key, line_of(sec[p.key]),
               p.key + " = " + fmt_g(*v) + " is not allowed; need " + bound_text(p) +
                   (p.description.empty() ? "" : " (" + p.description + ")"));
      ok = false;
      continue;
    }
    choice.parameters.reals[p.key] = *v;
  }
  rd.unknown_keys(sec, name, known);
  if (!ok) return std::nullopt;
  return choice;
}

template <class Interface>
bool check_closure(Reader& rd, const YAML::Node& root, const std::string& name,
                   const ClosureRegistry<Interface>& registry, const ClosureChoice& choice,
                   const CaseContext& context) {
  const auto& spec = registry.find(choice.model)->spec;
  if (!spec.check) return true;
  const auto problems = spec.check(choice.parameters, context);
  for (const auto& pr : problems) {
    const YAML::Node sec = root[name];
    const YAML::Node node = sec[pr.key];
    rd.issue(name + "." + pr.key, node.IsDefined() ? line_of(node) : line_of(sec), pr.message);
  }
  return problems.empty();
}

// The line of a "---" that starts a second YAML document, or 0. (YAML::Load reads only the first
// and ignores the rest; YAML::LoadAll of yaml-cpp 0.7 can loop forever on malformed input, which
// the fuzzer found: fuzz/regressions/timeout-f340ff01...)
int second_document_line(const std::string& text) {
  bool content = false;
  int line_no = 0;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(start, end - start);
    ++line_no;
    const bool marker = line.rfind("---", 0) == 0 &&
                        (line.size() == 3 || line[3] == ' ' || line[3] == '\t' || line[3] == '\r');
    if (marker && content) return line_no;
    const auto first = line.find_first_not_of(" \t\r");
    if (!marker && first != std::string::npos && line[first] != '#' && line[first] != '%')
      content = true;
    if (marker) content = line.find_first_not_of(" \t\r", 3) != std::string::npos;
    start = end + 1;
  }
  return 0;
}

LoadedCase parse(const std::string& text, const std::string& source) {
  Reader rd(source);
  if (const int line = second_document_line(text); line > 0)
    throw ConfigError({{source, "", line,
                        "a second YAML document starts here (---); a case file is one document"}});
  YAML::Node loaded;
  try {
    loaded = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(
        {{source, "", e.mark.line >= 0 ? e.mark.line + 1 : 0, "malformed YAML: " + e.msg}});
  }
  // Read through a const node: yaml-cpp's non-const operator[] may add keys.
  const YAML::Node& root = loaded;
  if (!root.IsMap()) {
    throw ConfigError({{source, "", line_of(root),
                        "a case file must be a YAML mapping with sections mixture, flow, "
                        "segregation, diffusion, rheology, solver, output"}});
  }

  LoadedCase out;
  Case& c = out.value;
  c.source = source;
  rd.unknown_keys(root, "",
                  {"description", "mixture", "flow", "segregation", "diffusion", "rheology",
                   "solver", "initial", "output"});
  if (root["description"].IsDefined() && !root["description"].IsScalar() &&
      !root["description"].IsNull())
    rd.issue("description", line_of(root["description"]), "must be a string");

  // mixture
  bool mixture_ok = false;
  if (const YAML::Node sec = rd.section(root, "mixture", true)) {
    const int l = line_of(sec);
    auto r = rd.real(sec, "mixture", "size_ratio", true, l);
    auto ft = rd.real(sec, "mixture", "large_fraction", true, l);
    if (r && !(*r >= 1.0))
      rd.issue("mixture.size_ratio", line_of(sec["size_ratio"]),
               "r = d_L/d_S = " + fmt_g(*r) + " must be >= 1 (the large grains are species L)");
    if (ft && !(*ft > 0.0 && *ft < 1.0))
      rd.issue("mixture.large_fraction", line_of(sec["large_fraction"]),
               "f_T = " + fmt_g(*ft) + " must lie strictly between 0 and 1");
    if (r) c.mixture.size_ratio = *r;
    if (ft) c.mixture.large_fraction = *ft;
    mixture_ok = r && ft && *r >= 1.0;
    rd.unknown_keys(sec, "mixture", {"size_ratio", "large_fraction"});
  }

  // flow
  bool angle_ok = false;
  if (const YAML::Node sec = rd.section(root, "flow", true)) {
    const int l = line_of(sec);
    auto th = rd.real(sec, "flow", "inclination_deg", true, l);
    auto h = rd.real(sec, "flow", "height", true, l);
    auto slip = rd.real(sec, "flow", "base_slip", false, l);
    if (th && !(*th > 0.0 && *th < 90.0))
      rd.issue("flow.inclination_deg", line_of(sec["inclination_deg"]),
               "theta = " + fmt_g(*th) + " deg must lie strictly between 0 and 90");
    if (h && !(*h > 0.0))
      rd.issue("flow.height", line_of(sec["height"]), "h = " + fmt_g(*h) + " must be > 0 (in d_S)");
    if (slip && !(*slip >= 0.0))
      rd.issue("flow.base_slip", line_of(sec["base_slip"]),
               "u(0) = " + fmt_g(*slip) + " must be >= 0 (in sqrt(g d_S))");
    if (th) c.flow.inclination_deg = *th;
    if (h) c.flow.height = *h;
    if (slip) c.flow.base_slip = *slip;
    angle_ok = th && *th > 0.0 && *th < 90.0;
    rd.unknown_keys(sec, "flow", {"inclination_deg", "height", "base_slip"});
  }

  auto seg =
      read_closure(rd, root, "segregation", segregation_fluxes(), "force_based", out.warnings);
  auto dif = read_closure(rd, root, "diffusion", diffusivities(), "shear_scaled", out.warnings);
  auto rhe = read_closure(rd, root, "rheology", rheologies(), "mu_I", out.warnings);
  if (seg) c.segregation = *seg;
  if (dif) c.diffusion = *dif;
  if (rhe) c.rheology = *rhe;

  // solver
  if (const YAML::Node sec = rd.section(root, "solver", false)) {
    const int l = line_of(sec);
    if (auto m = rd.choice(sec, "solver", "method", {"closed_form", "transient"}, false, l))
      c.solver.method = *m;
    const bool transient = c.solver.method == "transient";
    // Keys of the other method are reported as ignored, not refused.
    auto used = [&](const std::string& key, bool for_transient) {
      const YAML::Node node = sec[key];
      if (!node.IsDefined() || node.IsNull()) return false;
      if (for_transient != transient) {
        out.warnings.push_back(rd.file() + ":" + std::to_string(line_of(node)) + ": 'solver." +
                               key + "' is ignored: it is used only with solver.method: " +
                               (for_transient ? "transient" : "closed_form"));
        return false;
      }
      return true;
    };
    auto integer_in = [&](const std::string& key, long lo, long hi, bool for_transient) {
      std::optional<long> v;
      if (!used(key, for_transient)) return v;
      v = rd.integer(sec, "solver", key);
      if (v && (*v < lo || *v > hi)) {
        rd.issue("solver." + key, line_of(sec[key]),
                 key + " = " + std::to_string(*v) + " must lie in [" + std::to_string(lo) + ", " +
                     std::to_string(hi) + "]");
        v.reset();
      }
      return v;
    };
    auto positive = [&](const std::string& key) {
      std::optional<double> v;
      if (!used(key, true)) return v;
      v = rd.real(sec, "solver", key, false, l);
      if (v && !(*v > 0.0)) {
        rd.issue("solver." + key, line_of(sec[key]), key + " = " + fmt_g(*v) + " must be > 0");
        v.reset();
      }
      return v;
    };
    auto choice = [&](const std::string& key, const std::vector<std::string>& allowed) {
      std::optional<std::string> v;
      if (used(key, true)) v = rd.choice(sec, "solver", key, allowed, false, l);
      return v;
    };
    if (auto n = integer_in("points", 2, 1000000, false)) c.solver.points = static_cast<int>(*n);
    if (auto n = integer_in("cells", 4, 1000000, true)) c.solver.cells = static_cast<int>(*n);
    if (auto n = integer_in("max_steps", 1, 1000000000, true)) c.solver.max_steps = *n;
    if (auto g = choice("grid", {"uniform", "clustered"})) c.solver.grid = *g;
    if (auto v = choice("scheme", {"sg_logmean", "sg_harmonic", "upwind", "central"}))
      c.solver.scheme = *v;
    if (auto v = choice("momentum", {"quasi_steady", "inertial"})) c.solver.momentum = *v;
    if (auto v = positive("stretching")) c.solver.stretching = *v;
    if (auto v = positive("rtol")) c.solver.rtol = *v;
    if (auto v = positive("atol")) c.solver.atol = *v;
    if (auto v = positive("t_end")) c.solver.t_end = *v;
    if (auto v = positive("steady_tolerance")) c.solver.steady_tolerance = *v;
    if (auto v = positive("regularization")) c.solver.regularization = *v;
    if (used("dilatancy", true))
      if (auto v = rd.boolean(sec, "solver", "dilatancy")) c.solver.dilatancy = *v;
    rd.unknown_keys(
        sec, "solver",
        {"method", "points", "cells", "grid", "stretching", "scheme", "momentum", "rtol", "atol",
         "t_end", "steady_tolerance", "regularization", "max_steps", "dilatancy"});
    if (transient && c.solver.dilatancy && c.solver.momentum != "inertial") {
      out.warnings.push_back(rd.file() + ":" + std::to_string(line_of(sec["dilatancy"])) +
                             ": 'solver.dilatancy' has no effect with quasi_steady momentum: I, "
                             "hence phi(I), is uniform there");
      c.solver.dilatancy = false;
    }
    if (transient && c.solver.grid != "clustered" && sec["stretching"].IsDefined())
      out.warnings.push_back(rd.file() + ":" + std::to_string(line_of(sec["stretching"])) +
                             ": 'solver.stretching' is ignored: it is used only with grid: "
                             "clustered");
  }
  const bool transient = c.solver.method == "transient";

  // initial (transient only)
  if (const YAML::Node sec = rd.section(root, "initial", false)) {
    const int l = line_of(sec);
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
      // Relative to the case file's folder, so that a case and its data travel together.
      std::filesystem::path file(*v);
      if (file.is_relative()) file = std::filesystem::path(source).parent_path() / file;
      std::error_code ec;
      const auto absolute = std::filesystem::absolute(file, ec);
      c.initial.file = (ec ? file : absolute).lexically_normal().string();
      if (transient && !std::filesystem::is_regular_file(c.initial.file, ec))
        rd.issue(
            "initial.file", line_of(sec["file"]),
            "no such file: " + c.initial.file + " (relative paths are relative to the case file)");
    }
    const bool needs_file =
        c.initial.composition == "from_file" || c.initial.velocity == "from_file";
    if (needs_file && c.initial.file.empty())
      rd.issue("initial.file",
               line_of(sec[c.initial.composition == "from_file" ? "composition" : "velocity"]),
               "missing: initial.composition or velocity 'from_file' needs a "
               "CSV file with columns y, f_L (and u)");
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
    if (auto d = rd.text(sec, "output", "directory", false, l)) {
      if (d->empty())
        rd.issue("output.directory", line_of(sec["directory"]), "must not be empty");
      else
        c.output.directory = *d;
    }
    if (auto p = rd.boolean(sec, "output", "plot")) c.output.plot = *p;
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
        for (std::size_t k = 0; k < times.size(); ++k) {
          double t = 0.0;
          const YAML::Node item = times[k];
          if (!item.IsScalar() || !YAML::convert<double>::decode(item, t) || !std::isfinite(t) ||
              t < 0.0) {
            rd.issue("output.times", line_of(item),
                     "item " + std::to_string(k + 1) + " must be a time >= 0 (in sqrt(d_S/g))");
            continue;
          }
          c.output.times.push_back(t);
        }
        if (transient)
          for (double t : c.output.times)
            if (t > c.solver.t_end)
              out.warnings.push_back(
                  rd.file() + ":" + std::to_string(line_of(times)) + ": output time " + fmt_g(t) +
                  " is after solver.t_end = " + fmt_g(c.solver.t_end) + " and will not be written");
      }
    }
    rd.unknown_keys(sec, "output", {"directory", "plot", "times"});
  }

  // Checks across sections, only on values that parsed.
  const CaseContext context = c.context();
  bool seg_ok = seg && mixture_ok &&
                check_closure(rd, root, "segregation", segregation_fluxes(), *seg, context);
  bool rhe_ok = rhe && check_closure(rd, root, "rheology", rheologies(), *rhe, context);
  if (dif) check_closure(rd, root, "diffusion", diffusivities(), *dif, context);
  (void)seg_ok;

  if (rhe_ok && angle_ok) {
    const auto rheology = rheologies().find(rhe->model)->make(rhe->parameters, context);
    const double tan_theta = std::tan(c.flow.inclination_rad());
    const double mu_s = rheology->static_friction();
    const double mu_2 = rheology->limiting_friction();
    const std::string range = "steady flow needs tan(theta) in (mu_s, mu_2) = (" + fmt_g(mu_s) +
                              ", " + fmt_g(mu_2) + "), i.e. theta in (" +
                              fmt_g(std::atan(mu_s) * 180.0 / kPi, 5) + ", " +
                              fmt_g(std::atan(mu_2) * 180.0 / kPi, 5) + ") deg";
    const int l = line_of(root["flow"]["inclination_deg"]);
    if (!(tan_theta > mu_s)) {
      rd.issue("flow.inclination_deg", l,
               "no flow: tan(theta) = " + fmt_g(tan_theta) + " <= mu_s; " + range);
    } else if (!(tan_theta < mu_2)) {
      rd.issue("flow.inclination_deg", l,
               "accelerating flow: tan(theta) = " + fmt_g(tan_theta) + " >= mu_2; " + range);
    } else {
      const double i_steady = rheology->inertial_number_at(tan_theta);
      const double phi = rheology->packing_fraction(i_steady).value;
      if (!(phi > 0.0 && phi <= 1.0))
        rd.issue("rheology.phi_slope", line_of(root["rheology"]["phi_slope"]),
                 "phi = phi_max - a I = " + fmt_g(phi) + " at the steady I = " + fmt_g(i_steady) +
                     " must lie in (0, 1]");
    }
  }
  if (transient && seg && seg->model == "force_based" &&
      seg->parameters.choices.contains("alpha") && seg->parameters.choice("alpha") == "constant") {
    rd.issue("segregation.alpha", line_of(root["segregation"]["alpha"]),
             "constant alpha gives a flux f alpha0 that does not vanish at f = 1, so no "
             "transient scheme can keep f <= 1; solver.method: transient needs alpha: linear or "
             "quadratic (closed_form handles constant alpha, capped at f = 1)");
  }
  if (c.solver.method == "closed_form" && seg && dif &&
      (seg->model != "force_based" || dif->model != "shear_scaled")) {
    rd.issue("solver.method", line_of(root["solver"]),
             "closed_form (Eq. 7) needs segregation.model: force_based and diffusion.model: "
             "shear_scaled");
  }

  if (!rd.issues().empty()) throw ConfigError(rd.issues());
  return out;
}

// Shortest text that reads back as the same double.
std::string exact(double v) {
  char buf[40];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

void emit_closure(YAML::Emitter& e, const std::string& name, const ClosureChoice& choice) {
  e << YAML::Key << name << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "model" << YAML::Value << choice.model;
  for (const auto& [k, v] : choice.parameters.choices) e << YAML::Key << k << YAML::Value << v;
  for (const auto& [k, v] : choice.parameters.reals) e << YAML::Key << k << YAML::Value << exact(v);
  e << YAML::EndMap;
}

}  // namespace

LoadedCase load_case_text(const std::string& text, const std::string& source) {
  try {
    return parse(text, source);
  } catch (const ConfigError&) {
    throw;
  } catch (const std::exception& e) {
    // Anything yaml-cpp or a closure throws on odd input becomes a located ConfigError.
    throw ConfigError({{source, "", 0, std::string("cannot read case: ") + e.what()}});
  }
}

LoadedCase load_case_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError({{path, "", 0, "cannot open the case file"}});
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw ConfigError({{path, "", 0, "cannot read the case file"}});
  return load_case_text(buffer.str(), path);
}

std::string resolved_case_yaml(const Case& c) {
  YAML::Emitter e;
  e << YAML::BeginMap;
  e << YAML::Key << "mixture" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "size_ratio" << YAML::Value << exact(c.mixture.size_ratio);
  e << YAML::Key << "large_fraction" << YAML::Value << exact(c.mixture.large_fraction);
  e << YAML::EndMap;
  e << YAML::Key << "flow" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "inclination_deg" << YAML::Value << exact(c.flow.inclination_deg);
  e << YAML::Key << "height" << YAML::Value << exact(c.flow.height);
  e << YAML::Key << "base_slip" << YAML::Value << exact(c.flow.base_slip);
  e << YAML::EndMap;
  emit_closure(e, "segregation", c.segregation);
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
      e << YAML::Key << "stretching" << YAML::Value << exact(c.solver.stretching);
    e << YAML::Key << "scheme" << YAML::Value << c.solver.scheme;
    e << YAML::Key << "momentum" << YAML::Value << c.solver.momentum;
    e << YAML::Key << "rtol" << YAML::Value << exact(c.solver.rtol);
    e << YAML::Key << "atol" << YAML::Value << exact(c.solver.atol);
    e << YAML::Key << "t_end" << YAML::Value << exact(c.solver.t_end);
    e << YAML::Key << "steady_tolerance" << YAML::Value << exact(c.solver.steady_tolerance);
    if (c.solver.momentum == "inertial") {
      e << YAML::Key << "regularization" << YAML::Value << exact(c.solver.regularization);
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
  e << YAML::Key << "directory" << YAML::Value << YAML::DoubleQuoted << c.output.directory;
  e << YAML::Key << "plot" << YAML::Value << c.output.plot;
  if (c.solver.method == "transient" && !c.output.times.empty()) {
    e << YAML::Key << "times" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (double t : c.output.times) e << exact(t);
    e << YAML::EndSeq;
  }
  e << YAML::EndMap;
  e << YAML::EndMap;
  return std::string("# Resolved from ") + c.source + ": every default filled in.\n" + e.c_str() +
         "\n";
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
