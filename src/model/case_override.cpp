#include "segrheo/model/case_override.hpp"

#include <cctype>
#include <stdexcept>

namespace segrheo {

CaseOverride parse_case_override(const std::string& argument) {
  const auto eq = argument.find('=');
  if (eq == std::string::npos) throw std::invalid_argument("expected KEY=VALUE (no '=')");
  CaseOverride o{argument.substr(0, eq), argument.substr(eq + 1)};
  std::string part;
  for (std::size_t i = 0; i <= o.key.size(); ++i) {
    if (i < o.key.size() && o.key[i] != '.') {
      part += o.key[i];
      continue;
    }
    if (part.empty())
      throw std::invalid_argument(
          "KEY must be dotted names as in the case file, e.g. "
          "segregation.k (got '" +
          o.key + "')");
    // A name, or a name and an item of its list: "pairs[0]".
    std::size_t name_end = part.size();
    if (part.back() == ']') {
      name_end = part.find('[');
      const std::string index = name_end == std::string::npos
                                    ? ""
                                    : part.substr(name_end + 1, part.size() - name_end - 2);
      if (index.empty() || index.size() > 2 ||
          index.find_first_not_of("0123456789") != std::string::npos || name_end == 0)
        throw std::invalid_argument("KEY: an item of a list is name[N], N a number (got '" + o.key +
                                    "')");
    }
    for (std::size_t k = 0; k < name_end; ++k) {
      const char ch = part[k];
      if (std::isalnum(static_cast<unsigned char>(ch)) == 0 && ch != '_')
        throw std::invalid_argument(
            "KEY may hold letters, digits, '_', '.' and items name[N] only (got '" + o.key + "')");
    }
    part.clear();
  }
  if (o.value.empty()) throw std::invalid_argument("no VALUE after '='");
  for (char ch : o.value) {
    // One line: the value is recorded in comments of the files a run writes.
    if (std::iscntrl(static_cast<unsigned char>(ch)) != 0)
      throw std::invalid_argument("VALUE must be one line without control characters");
  }
  return o;
}

}  // namespace segrheo
