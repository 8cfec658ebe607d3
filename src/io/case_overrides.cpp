#include "segrheo/io/case_overrides.hpp"

#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>
#include <utility>

#include "segrheo/io/yaml_reader.hpp"

namespace segrheo {

namespace {

std::vector<std::string> key_parts(const std::string& key) {
  std::vector<std::string> parts(1);
  for (char ch : key) {
    if (ch == '.')
      parts.emplace_back();
    else
      parts.back() += ch;
  }
  return parts;
}

// "pairs[1]" -> {"pairs", 1}; "k" -> {"k", none} (parse_case_override checked the form).
std::pair<std::string, std::optional<std::size_t>> list_item(const std::string& part) {
  const auto open = part.find('[');
  if (open == std::string::npos || part.back() != ']') return {part, std::nullopt};
  return {part.substr(0, open),
          static_cast<std::size_t>(std::stoul(part.substr(open + 1, part.size() - open - 2)))};
}

// Does a problem reported at `issue_key` concern the override of `key`? Its own key, an item or
// key below it (a list or a section set whole), or a section on its path (a misspelt section is
// reported as an unknown key there).
bool concerns(const std::string& issue_key, const std::string& key) {
  if (issue_key.empty()) return false;
  if (issue_key == key) return true;
  if (key.rfind(issue_key + ".", 0) == 0) return true;
  return issue_key.rfind(key + ".", 0) == 0 || issue_key.rfind(key + "[", 0) == 0;
}

}  // namespace

std::string override_source(const std::string& file, const CaseOverride& o) {
  return file + " (--set " + o.text() + ")";
}

void apply_case_overrides(YAML::Node& root, const CaseOverrides& overrides,
                          const std::string& source) {
  if (overrides.empty() || !root.IsMap()) return;  // the loader reports a file that is no map
  std::vector<ConfigIssue> issues;
  for (const auto& o : overrides) {
    YAML::Node value;
    try {
      value = YAML::Load(o.value);
    } catch (const YAML::Exception& e) {
      issues.push_back({override_source(source, o), o.key, 0, "VALUE is not YAML: " + e.msg});
      continue;
    }
    const auto parts = key_parts(o.key);
    // reset() rebinds a handle; assignment would overwrite the node it refers to.
    YAML::Node node;
    node.reset(root);
    std::string path;
    bool ok = true;
    for (std::size_t i = 0; i + 1 < parts.size() && ok; ++i) {
      path += (i == 0 ? "" : ".") + parts[i];
      const auto [name, item] = list_item(parts[i]);
      YAML::Node child = node[name];
      if (item) {
        // An item of a list that the file has: segregation.pairs[1].neutral_mass.
        if (!child.IsDefined() || !child.IsSequence() || *item >= child.size() ||
            !child[*item].IsMap()) {
          issues.push_back({override_source(source, o), path, 0,
                            "the file has no item " + std::to_string(*item) +
                                " (counted from 0) "
                                "with keys in a list '" +
                                name + "' here"});
          ok = false;
          break;
        }
        child.reset(child[*item]);
      } else if (!child.IsDefined() || child.IsNull()) {
        node[name] = YAML::Node(YAML::NodeType::Map);
        child.reset(node[name]);
      } else if (!child.IsMap()) {
        issues.push_back({override_source(source, o), path, 0,
                          "'" + path + "' is a value in the file, not a section with keys"});
        ok = false;
        break;
      }
      node.reset(child);
    }
    if (ok && list_item(parts.back()).second) {
      issues.push_back({override_source(source, o), o.key, 0,
                        "an item of a list is set by its keys (e.g. pairs[0].k=1), not whole"});
      ok = false;
    }
    if (ok) node[parts.back()] = value;
  }
  if (!issues.empty()) throw ConfigError(issues);
}

std::vector<ConfigIssue> attribute_to_overrides(std::vector<ConfigIssue> issues,
                                                const CaseOverrides& overrides) {
  for (auto& issue : issues) {
    // The last override of a key is the one in effect.
    for (auto o = overrides.rbegin(); o != overrides.rend(); ++o) {
      if (!concerns(issue.key, o->key)) continue;
      issue.file = override_source(issue.file, *o);
      issue.line = 0;
      break;
    }
  }
  return issues;
}

std::vector<std::string> attribute_warnings_to_overrides(std::vector<std::string> warnings,
                                                         const std::string& file,
                                                         const CaseOverrides& overrides) {
  for (auto& w : warnings) {
    if (w.rfind(file + ":", 0) != 0) continue;
    const auto rest = w.find(": ", file.size());
    if (rest == std::string::npos) continue;
    for (auto o = overrides.rbegin(); o != overrides.rend(); ++o) {
      const std::string quoted = "'" + o->key;
      const auto at = w.find(quoted, rest);
      if (at == std::string::npos) continue;
      const char next = at + quoted.size() < w.size() ? w[at + quoted.size()] : '\0';
      if (next != '\'' && next != '.' && next != '[') continue;
      w = override_source(file, *o) + w.substr(rest);
      break;
    }
  }
  return warnings;
}

std::string case_text_with_overrides(const std::string& text, const CaseOverrides& overrides,
                                     const std::string& source) {
  if (overrides.empty()) return text;
  YAML::Node root = load_single_document(text, source);
  apply_case_overrides(root, overrides, source);
  YAML::Emitter e;
  e << root;
  std::string header = "# " + source + " with";
  for (const auto& o : overrides) header += " --set " + o.text();
  return header + "\n" + e.c_str() + "\n";
}

}  // namespace segrheo
