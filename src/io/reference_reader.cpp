#include "segrheo/io/reference_reader.hpp"

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "segrheo/errors.hpp"
#include "segrheo/format.hpp"
#include "segrheo/io/text_file.hpp"

namespace segrheo {
ReferenceProfile read_reference_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError({{path, "", 0, "cannot open the reference file"}});
  ReferenceProfile ref;
  ref.source = path;
  const std::vector<std::pair<std::string, std::vector<double>*>> wanted = {
      {"y", &ref.y},       {"f_L", &ref.f_L}, {"f_L_se", &ref.f_L_se}, {"u", &ref.u},
      {"u_se", &ref.u_se}, {"phi", &ref.phi}, {"phi_se", &ref.phi_se}};
  std::map<std::string, int> column;  // wanted name -> index in the header
  std::vector<std::string> header;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line[0] == '#' || line.find_first_not_of(" \t\r") == std::string::npos) {
      continue;
    }
    const auto cells = split_csv_line(line);
    if (header.empty()) {
      header = cells;
      for (int k = 0; k < static_cast<int>(header.size()); ++k) {
        for (const auto& [name, target] : wanted) {
          if (header[static_cast<std::size_t>(k)] == name) column[name] = k;
        }
      }
      if (!column.contains("y") || !column.contains("f_L")) {
        throw ConfigError({{path, "", line_no,
                            "the header must name columns y and f_L (u, phi, f_L_se, u_se, "
                            "phi_se optional); it names: " +
                                line}});
      }
      continue;
    }
    if (cells.size() != header.size()) {
      throw ConfigError({{path, "", line_no,
                          "expected " + std::to_string(header.size()) + " fields, got " +
                              std::to_string(cells.size())}});
    }
    for (const auto& [name, target] : wanted) {
      const auto it = column.find(name);
      if (it == column.end()) continue;
      const std::string& cell = cells[static_cast<std::size_t>(it->second)];
      double v = 0.0;
      try {
        std::size_t used = 0;
        v = std::stod(cell, &used);
        if (used != cell.size()) throw std::invalid_argument("trailing characters");
      } catch (const std::exception&) {
        throw ConfigError({{path, name, line_no, "'" + cell + "' is not a number"}});
      }
      if (!std::isfinite(v)) throw ConfigError({{path, name, line_no, "must be finite"}});
      if (name == "f_L" && (v < 0.0 || v > 1.0)) {
        throw ConfigError({{path, name, line_no, "f_L = " + fmt_g(v) + " must lie in [0, 1]"}});
      }
      if (name.ends_with("_se") && v < 0.0) {
        throw ConfigError({{path, name, line_no, "a standard error must be >= 0"}});
      }
      target->push_back(v);
    }
    if (ref.y.size() > 1 && !(ref.y.back() > ref.y[ref.y.size() - 2])) {
      throw ConfigError({{path, "y", line_no, "y must increase down the file"}});
    }
    ref.lines.push_back(line_no);
  }
  if (header.empty()) throw ConfigError({{path, "", line_no, "no header line (y, f_L, ...)"}});
  if (ref.y.empty()) throw ConfigError({{path, "", line_no, "no rows of data"}});
  ref.surface_height = half_bulk_height(ref.y, ref.phi);
  return ref;
}

}  // namespace segrheo
