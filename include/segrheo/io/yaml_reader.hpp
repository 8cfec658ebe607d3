// YamlSectionReader: reads typed values from the map sections of a YAML file and collects every
// problem (file, dotted key, line, message) instead of stopping at the first, so that a case file's
// errors are reported at once (ConfigError). Shared by the continuum case loader and the DEM case
// loader.
#pragma once

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "segrheo/errors.hpp"

namespace segrheo {

// 1-based line of a node, 0 when unknown.
inline int line_of(const YAML::Node& node) {
  // yaml-cpp marks are 0-based; a default (null) mark has line -1.
  const YAML::Mark mark = node.Mark();
  return mark.line >= 0 ? mark.line + 1 : 0;
}

inline std::string join(const std::vector<std::string>& words, const std::string& sep = ", ") {
  std::string out;
  for (const auto& w : words) {
    if (!out.empty()) out += sep;
    out += w;
  }
  return out;
}

// The one YAML document of `text`; ConfigError (with the line) for malformed YAML or a second
// document.
YAML::Node load_single_document(const std::string& text, const std::string& source);

// The nearest of `candidates` to `word` by edit distance, or "" when none is close (case_loader).
std::string nearest_key(const std::string& word, const std::vector<std::string>& candidates);

// Collects issues for one file and reads typed values from map sections, remembering which keys
// each section used so that the rest can be reported as unknown.
class YamlSectionReader {
 public:
  explicit YamlSectionReader(std::string file) : file_(std::move(file)) {}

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

  // A sequence of numbers (a YAML list, or a single number as a list of one).
  std::optional<std::vector<double>> reals(const YAML::Node& sec, const std::string& prefix,
                                           const std::string& key, bool required,
                                           int section_line) {
    const YAML::Node node = present(sec, key);
    const std::string dotted = prefix + "." + key;
    if (!node) {
      if (required) issue(dotted, section_line, "missing required key");
      return std::nullopt;
    }
    if (node.IsScalar()) {
      const auto v = real(sec, prefix, key, required, section_line);
      if (!v) return std::nullopt;
      return std::vector<double>{*v};
    }
    if (!node.IsSequence() || node.size() == 0) {
      issue(dotted, line_of(node), "must be a list of numbers, e.g. [4, 8, 12]");
      return std::nullopt;
    }
    std::vector<double> out;
    for (std::size_t k = 0; k < node.size(); ++k) {
      double v = 0.0;
      const YAML::Node item = node[k];
      if (!item.IsScalar() || !YAML::convert<double>::decode(item, v) || !std::isfinite(v)) {
        issue(dotted + "[" + std::to_string(k) + "]", line_of(item),
              "must be a finite number, got '" + (item.IsScalar() ? item.Scalar() : "?") + "'");
        return std::nullopt;
      }
      out.push_back(v);
    }
    return out;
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

}  // namespace segrheo
