// The result every solver returns: depth profiles in the fixed column set of profile.csv, and a
// summary of scalar results. Units: d_S, m_S, m_S g (g = 1).
#pragma once

#include <string>
#include <vector>

namespace segrheo {

struct ProfileColumn {
  std::string name;  // CSV header, e.g. "gammadot"
  std::string unit;  // e.g. "sqrt(g/d_S)"
  std::string meaning;
};

// The columns of profile.csv, in order; every solver fills all of them.
const std::vector<ProfileColumn>& profile_columns();

// A column of one species' volume fraction, for mixtures of three or more species (profile.csv's
// f_<name> columns after the fixed ones).
struct SpeciesColumn {
  std::string name;
  std::vector<double> values;
};

struct Profile {
  std::vector<double> y, f_L, u, gammadot, P, tau, eta, phi, I, D, v_L;
  std::vector<SpeciesColumn> species;  // empty for two species

  [[nodiscard]] std::size_t size() const { return y.size(); }
  void resize(std::size_t n);
  // Column by index in profile_columns() order.
  [[nodiscard]] const std::vector<double>& column(std::size_t index) const;
};

struct SummaryItem {
  std::string key;
  double value = 0.0;
  std::string unit;
  std::string meaning;
};

// Scalar histories of a transient run, one row per recorded time.
struct TimeSeries {
  std::vector<ProfileColumn> columns;
  std::vector<std::vector<double>> rows;
};

struct Snapshot {
  double time = 0.0;
  Profile profile;
};

// f_L(y, t) on the cell centres at a set of times, for space-time maps.
struct SpaceTimeMap {
  std::vector<double> y;
  std::vector<double> times;
  std::vector<std::vector<double>> f;  // f[time index][cell]
};

struct SolverResult {
  Profile profile;
  std::vector<SummaryItem> summary;
  std::vector<std::string> notes;  // remarks a user should see (e.g. the constant-alpha cap)
  // Transient solvers only:
  TimeSeries series;
  std::vector<Snapshot> snapshots;
  SpaceTimeMap map;

  [[nodiscard]] double summary_value(const std::string& key) const;  // throws std::out_of_range
};

}  // namespace segrheo
