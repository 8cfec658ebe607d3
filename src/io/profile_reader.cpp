#include "segrheo/io/profile_reader.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <vector>

#include "segrheo/errors.hpp"
#include "segrheo/io/text_file.hpp"

namespace segrheo {

InitialProfile read_profile_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError({{path, "initial.file", 0, "cannot open the initial profile"}});
  std::string line;
  int line_no = 0;
  std::vector<std::string> header;
  InitialProfile out;
  int iy = -1, if_l = -1, iu = -1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line[0] == '#' || line.find_first_not_of(" \t\r") == std::string::npos)
      continue;
    const auto cells = split_csv_line(line);
    if (header.empty()) {
      header = cells;
      for (int k = 0; k < static_cast<int>(header.size()); ++k) {
        if (header[k] == "y") iy = k;
        if (header[k] == "f_L") if_l = k;
        if (header[k] == "u") iu = k;
      }
      if (iy < 0 || if_l < 0)
        throw ConfigError({{path, "initial.file", line_no,
                            "the header must name columns y and f_L (u optional)"}});
      continue;
    }
    if (cells.size() != header.size())
      throw ConfigError({{path, "initial.file", line_no,
                          "expected " + std::to_string(header.size()) + " fields, got " +
                              std::to_string(cells.size())}});
    auto number = [&](int k) {
      try {
        std::size_t used = 0;
        const double v = std::stod(cells[k], &used);
        if (used != cells[k].size()) throw std::invalid_argument("trailing");
        return v;
      } catch (const std::exception&) {
        throw ConfigError({{path, "initial.file", line_no,
                            "column " + header[k] + ": '" + cells[k] + "' is not a number"}});
      }
    };
    const double y = number(iy);
    double f = number(if_l);
    // A transient run's own output may lie a few solver tolerances outside [0, 1]; that much is
    // clipped, more is an error.
    constexpr double kSlack = 1e-3;
    if (!(f >= -kSlack && f <= 1.0 + kSlack))
      throw ConfigError(
          {{path, "initial.file", line_no, "f_L = " + std::to_string(f) + " must lie in [0, 1]"}});
    f = std::clamp(f, 0.0, 1.0);
    if (!out.y.empty() && !(y > out.y.back()))
      throw ConfigError({{path, "initial.file", line_no, "y must increase down the file"}});
    out.y.push_back(y);
    out.f.push_back(f);
    if (iu >= 0) {
      const double u = number(iu);
      if (!std::isfinite(u))
        throw ConfigError({{path, "initial.file", line_no, "u must be finite"}});
      out.u.push_back(u);
    }
  }
  if (out.y.size() < 2)
    throw ConfigError({{path, "initial.file", line_no, "need at least two rows of data"}});
  return out;
}

}  // namespace segrheo
