#include "segrheo/io/result_writer.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <vector>

#include "segrheo/format.hpp"
#include "segrheo/version.hpp"

namespace segrheo {

namespace {
std::string number(double v) {
  if (std::isnan(v)) return "nan";
  return fmt_g(v, 12);
}

// The same text as number(), appended: std::to_chars with 12 significant digits is printf's
// %.12g, at a tenth of its cost (the space-time map has some 45,000 numbers).
void append_number(std::string& out, double v) {
  if (std::isnan(v)) {
    out += "nan";
    return;
  }
  char buf[32];
  const auto end = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 12).ptr;
  out.append(buf, end);
}
}  // namespace

std::string profile_csv(const Profile& profile, const Case& c) {
  std::ostringstream out;
  const auto& cols = profile_columns();
  out << "# written by " << provenance() << "\n";
  out << "# segrheo profile: case " << c.source << ", solver " << c.solver.method << "\n";
  out << "# units: length d_S, mass m_S, force m_S g (g = 1, time sqrt(d_S/g))\n";
  if (c.mixture.multicomponent()) {
    out << "# species (diameter in d_S, density in rho_S):";
    for (const Species& sp : c.mixture.species)
      out << " " << sp.name << " (" << fmt_g(sp.diameter) << ", " << fmt_g(sp.density) << ")";
    out << "; f_L and v_L are those of the largest, " << c.mixture.large_name() << "\n";
  } else if (!c.mixture.names.empty() || c.mixture.density_ratio != 1.0)
    out << "# species: S = " << c.mixture.small_name()
        << " (diameter d_S, density rho_S), L = " << c.mixture.large_name() << " (diameter "
        << fmt_g(c.mixture.size_ratio) << " d_S, density " << fmt_g(c.mixture.density_ratio)
        << " rho_S); f_L is the volume "
        << "fraction of " << c.mixture.large_name() << "\n";
  for (const auto& col : cols)
    out << "# " << col.name << " [" << col.unit << "]: " << col.meaning << "\n";
  for (const auto& sp : profile.species)
    out << "# f_" << sp.name << " [1]: volume fraction of " << sp.name << "\n";
  if (profile.size() > 0 && profile.y.back() == c.flow.height)
    out << "# the last row is the free surface y = h: P, tau, gammadot, eta and D vanish there "
           "and\n"
           "# v_L is not defined (nan); the segregation flux is zero on the surface\n";
  else
    out << "# rows are the finite-volume cell centres (cell averages of f_L)\n";
  for (std::size_t j = 0; j < cols.size(); ++j) out << (j ? "," : "") << cols[j].name;
  for (const auto& sp : profile.species) out << ",f_" << sp.name;
  out << "\n";
  std::string rows;
  for (std::size_t i = 0; i < profile.size(); ++i) {
    for (std::size_t j = 0; j < cols.size(); ++j) {
      if (j > 0) rows += ',';
      append_number(rows, profile.column(j)[i]);
    }
    for (const auto& sp : profile.species) {
      rows += ',';
      append_number(rows, sp.values[i]);
    }
    rows += '\n';
  }
  return out.str() + rows;
}

std::string time_series_csv(const TimeSeries& series, const Case& c) {
  std::ostringstream out;
  out << "# written by " << provenance() << "\n";
  out << "# segrheo time series: case " << c.source << "\n";
  for (const auto& col : series.columns)
    out << "# " << col.name << " [" << col.unit << "]: " << col.meaning << "\n";
  for (std::size_t j = 0; j < series.columns.size(); ++j)
    out << (j ? "," : "") << series.columns[j].name;
  out << "\n";
  std::string rows;
  for (const auto& row : series.rows) {
    for (std::size_t j = 0; j < row.size(); ++j) {
      if (j > 0) rows += ',';
      append_number(rows, row[j]);
    }
    rows += '\n';
  }
  return out.str() + rows;
}

std::string space_time_csv(const SpaceTimeMap& map, const Case& c) {
  std::ostringstream out;
  out << "# written by " << provenance() << "\n";
  out << "# segrheo space-time map of f_L: case " << c.source << "\n"
      << "# t [sqrt(d_S/g)], y [d_S] (cell centres), f_L [1]; one block per time, blank-line\n"
      << "# separated (gnuplot: splot with pm3d)\n"
      << "t,y,f_L\n";
  std::string rows;
  rows.reserve(map.times.size() * (map.y.size() * 48 + 1));
  std::vector<std::string> heights(map.y.size());  // the same in every block: formatted once
  for (std::size_t i = 0; i < map.y.size(); ++i) append_number(heights[i], map.y[i]);
  for (std::size_t k = 0; k < map.times.size(); ++k) {
    std::string time;
    append_number(time, map.times[k]);
    for (std::size_t i = 0; i < map.y.size(); ++i) {
      rows += time;
      rows += ',';
      rows += heights[i];
      rows += ',';
      append_number(rows, map.f[k][i]);
      rows += '\n';
    }
    rows += '\n';
  }
  return out.str() + rows;
}

std::string snapshot_name(double time) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "profile_t%012.3f.csv", time);
  return buf;
}

std::string summary_yaml(const SolverResult& result, const Case& c, double run_seconds) {
  std::ostringstream out;
  out << "# segrheo summary: case " << c.source;
  for (const auto& o : c.overrides) out << " --set " << o;
  out << ", solver " << c.solver.method;
  if (c.solver.auto_method == c.solver.method) out << " (" << c.solver.method_reason << ")";
  out << "\n";
  for (const auto& s : result.summary)
    out << s.key << ": " << number(s.value) << "  # [" << s.unit << "] " << s.meaning << "\n";
  out << "run_time: " << fmt_g(run_seconds, 4) << "  # [s] wall time of the solve\n";
  out << "written_by: \"" << provenance() << "\"\n";
  for (const auto& note : result.notes) out << "# note: " << note << "\n";
  return out.str();
}

std::string summary_text(const SolverResult& result, double run_seconds) {
  std::ostringstream out;
  for (const auto& s : result.summary) {
    char line[160];
    std::snprintf(line, sizeof line, "  %-22s %-14s %s\n", s.key.c_str(), number(s.value).c_str(),
                  s.unit == "1" ? "" : s.unit.c_str());
    out << line;
  }
  char line[160];
  std::snprintf(line, sizeof line, "  %-22s %-14s s\n", "run_time", fmt_g(run_seconds, 4).c_str());
  out << line;
  for (const auto& note : result.notes) out << "  note: " << note << "\n";
  return out.str();
}

}  // namespace segrheo
