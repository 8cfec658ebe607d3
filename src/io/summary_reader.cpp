#include "segrheo/io/summary_reader.hpp"

#include <charconv>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "segrheo/io/text_file.hpp"

namespace segrheo {

std::vector<SummaryItem> read_summary_yaml(const std::string& path) {
  std::istringstream in(read_text_file(path));
  std::vector<SummaryItem> out;
  int line_no = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    if (line.empty() || line[0] == '#') continue;
    const auto colon = line.find(": ");
    if (colon == std::string::npos)
      throw std::runtime_error(path + ":" + std::to_string(line_no) + ": not a 'key: value' line");
    SummaryItem item;
    item.key = line.substr(0, colon);
    const auto comment = line.find("  # ", colon);
    const std::string value = line.substr(
        colon + 2, comment == std::string::npos ? std::string::npos : comment - colon - 2);
    // YAML's spellings of the non-finite, as yaml_number writes them.
    if (value == ".nan") {
      item.value = std::numeric_limits<double>::quiet_NaN();
    } else if (value == ".inf" || value == "-.inf") {
      item.value = (value[0] == '-' ? -1.0 : 1.0) * std::numeric_limits<double>::infinity();
    } else {
      const char* end = value.data() + value.size();
      const auto [ptr, ec] = std::from_chars(value.data(), end, item.value);
      if (ec != std::errc() || ptr != end) continue;  // not a number: written_by
    }
    if (comment != std::string::npos) {
      const std::string note = line.substr(comment + 4);
      const auto close = note.find("] ");
      if (note.rfind('[', 0) == 0 && close != std::string::npos) {
        item.unit = note.substr(1, close - 1);
        item.meaning = note.substr(close + 2);
      } else {
        item.meaning = note;
      }
    }
    out.push_back(std::move(item));
  }
  return out;
}

}  // namespace segrheo
