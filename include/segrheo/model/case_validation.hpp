// The physical and numerical rules a case must satisfy, checked on the Case itself: a case read
// from a file (the loader reports each problem at its key's line), built in code, or changed by a
// study (a fit's trial, a sweep's point) meets the same rules.
#pragma once

#include <string>
#include <vector>

#include "segrheo/model/case.hpp"

namespace segrheo {

struct CaseProblem {
  std::string key;      // dotted case key the problem is reported at, e.g. "flow.height"
  std::string message;  // what is wrong and what is needed, with the value and its unit
  // Sections the check also read (e.g. "rheology" for the incline's range): a problem is only
  // meaningful when those were read correctly.
  std::vector<std::string> involves;
  std::string line_at;  // the key whose line to point at when `key` is absent from the file
  int item = -1;        // for a list key: the place of the item at fault (from 0)
};

struct CaseValidation {
  std::vector<CaseProblem> errors;
  std::vector<CaseProblem> warnings;  // consistent enough to run, but probably not meant
  [[nodiscard]] bool ok() const { return errors.empty(); }
};

// Every rule at once (ranges of the scene, of each closure's parameters and of the solver
// settings, and the checks across sections), so that a user sees all problems in one go.
// Closures the registry does not know are skipped (the loader reports their names).
CaseValidation validate_case(const Case& c);

// Solver settings whose integers the loader must range-check before narrowing them to int.
struct IntegerRange {
  long low;
  long high;
};
inline constexpr IntegerRange kPointsRange{2, 1000000};
inline constexpr IntegerRange kCellsRange{4, 1000000};
inline constexpr IntegerRange kMaxStepsRange{1, 1000000000};

}  // namespace segrheo
