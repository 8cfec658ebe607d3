// What a parameter sweep runs: axes (a case key and its values) and the points they make, either
// every combination (the cartesian product) or the lists zipped (the i-th values together). Each
// point is a set of overrides of the case (model/case_override.hpp), so a swept value is read and
// validated exactly as the file's own.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "segrheo/model/case_override.hpp"

namespace segrheo {

struct SweepAxis {
  std::string key;                  // dotted case key, e.g. "mixture.large_fraction"
  std::vector<std::string> values;  // YAML values, as --set takes them
};

struct SweepPlan {
  std::vector<SweepAxis> axes;
  bool zip = false;  // the i-th values of every axis together (equal lengths), not all combinations
};

// "KEY=V1,V2,..." (commas inside [...] belong to a list value) or "KEY=LOW:HIGH:N", N evenly
// spaced numbers from LOW to HIGH inclusive. std::invalid_argument saying what is wrong.
SweepAxis parse_sweep_axis(const std::string& argument);

struct SweepPoint {
  std::string name;        // "p0000", "p0001", ...: its directory in the sweep's output
  CaseOverrides settings;  // one value of every axis
};

// The points in order: the product varies the last axis fastest. std::invalid_argument for no
// axes, a key swept twice, zipped lists of unequal lengths, or more than kMaxSweepPoints points.
std::vector<SweepPoint> sweep_points(const SweepPlan& plan);

inline constexpr std::size_t kMaxSweepPoints = 100000;

}  // namespace segrheo
