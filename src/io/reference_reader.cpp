#include "segrheo/io/reference_reader.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "segrheo/errors.hpp"
#include "segrheo/format.hpp"
#include "segrheo/io/species_reader.hpp"
#include "segrheo/io/text_file.hpp"

namespace segrheo {
namespace {

// The shares of a mixture of three or more species beside f_L, with f_<name>_se their standard
// errors where given. Named by the caller (a run of a known case), or else every column
// f_<word> that is not of f_L's family (f_L_se, f_L_low, ...) nor another column's error, low,
// high, reference, prediction or difference; fewer than three such leave a binary file as it
// is (f_S beside f_L is not a mixture of species by name).
struct ShareColumns {
  std::vector<std::string> names;
  std::vector<int> value, se;  // indices in the header; se -1 where not given
};

bool is_word(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char ch) {
    return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_';
  });
}

ShareColumns share_columns(const std::vector<std::string>& header,
                           const std::vector<std::string>& named, const std::string& path,
                           int line_no) {
  const auto index = [&](const std::string& name) {
    const auto at = std::find(header.begin(), header.end(), name);
    return at == header.end() ? -1 : static_cast<int>(at - header.begin());
  };
  ShareColumns out;
  if (!named.empty()) {
    for (const auto& name : named) {
      if (index("f_" + name) < 0)
        throw ConfigError(
            {{path, "f_" + name, line_no, "no column f_" + name + " for the species " + name}});
      out.names.push_back(name);
    }
  } else {
    for (const auto& column : header) {
      if (!column.starts_with("f_")) continue;
      const std::string name = column.substr(2);
      if (!is_word(name) || name == "L" || name.starts_with("L_")) continue;
      const bool derived = std::any_of(kDerivedShareSuffixes.begin(), kDerivedShareSuffixes.end(),
                                       [&](const char* suffix) { return name.ends_with(suffix); });
      if (!derived) out.names.push_back(name);
    }
    if (out.names.size() < 3) return {};
  }
  for (const auto& name : out.names) {
    out.value.push_back(index("f_" + name));
    out.se.push_back(index("f_" + name + "_se"));
  }
  return out;
}

}  // namespace

ReferenceProfile read_reference_csv(const std::string& path, const ReferenceCsvOptions& options) {
  const double share_slack = options.share_slack;
  std::ifstream in(path);
  if (!in) throw ConfigError({{path, "", 0, "cannot open the reference file"}});
  ReferenceProfile ref;
  ref.source = path;
  const std::vector<std::pair<std::string, std::vector<double>*>> wanted = {
      {"y", &ref.y},       {"f_L", &ref.f_L}, {"f_L_se", &ref.f_L_se}, {"u", &ref.u},
      {"u_se", &ref.u_se}, {"phi", &ref.phi}, {"phi_se", &ref.phi_se}};
  std::map<std::string, int> column;  // wanted name -> index in the header
  std::vector<std::string> header;
  ShareColumns shares;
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
                            "phi_se, f_<species>, f_<species>_se optional); it names: " +
                                line}});
      }
      shares = share_columns(header, options.species, path, line_no);
      ref.species_names = shares.names;
      ref.species_f.resize(shares.names.size());
      ref.species_f_se.resize(shares.names.size());
      if (!shares.names.empty()) ref.species_count = shares.names.size();
      continue;
    }
    if (cells.size() != header.size()) {
      throw ConfigError({{path, "", line_no,
                          "expected " + std::to_string(header.size()) + " fields, got " +
                              std::to_string(cells.size())}});
    }
    const auto number = [&](const std::string& name, int k) {
      const std::string& cell = cells[static_cast<std::size_t>(k)];
      double v = 0.0;
      try {
        std::size_t used = 0;
        v = std::stod(cell, &used);
        if (used != cell.size()) throw std::invalid_argument("trailing characters");
      } catch (const std::exception&) {
        throw ConfigError({{path, name, line_no, "'" + cell + "' is not a number"}});
      }
      if (!std::isfinite(v)) throw ConfigError({{path, name, line_no, "must be finite"}});
      if (name.ends_with("_se") && v < 0.0) {
        throw ConfigError({{path, name, line_no, "a standard error must be >= 0"}});
      }
      return v;
    };
    // A share lies in [0, 1]; share_slack more is a solver's tolerance, clipped.
    const auto share = [&](const std::string& name, int k) {
      const double v = number(name, k);
      if (v < -share_slack || v > 1.0 + share_slack) {
        throw ConfigError(
            {{path, name, line_no, name + " = " + fmt_g(v, 8) + " must lie in [0, 1]"}});
      }
      return std::clamp(v, 0.0, 1.0);
    };
    for (const auto& [name, target] : wanted) {
      const auto it = column.find(name);
      if (it == column.end()) continue;
      target->push_back(name == "f_L" ? share(name, it->second) : number(name, it->second));
    }
    for (std::size_t n = 0; n < shares.names.size(); ++n) {
      const std::string name = "f_" + shares.names[n];
      ref.species_f[n].push_back(share(name, shares.value[n]));
      if (shares.se[n] >= 0) ref.species_f_se[n].push_back(number(name + "_se", shares.se[n]));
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
