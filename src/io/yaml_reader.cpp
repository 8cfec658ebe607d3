#include "segrheo/io/yaml_reader.hpp"

namespace segrheo {
namespace {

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

}  // namespace

YAML::Node load_single_document(const std::string& text, const std::string& source) {
  if (const int line = second_document_line(text); line > 0)
    throw ConfigError({{source, "", line,
                        "a second YAML document starts here (---); a case file is one document"}});
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(
        {{source, "", e.mark.line >= 0 ? e.mark.line + 1 : 0, "malformed YAML: " + e.msg}});
  }
}

}  // namespace segrheo
