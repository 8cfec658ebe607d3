// solver.method: auto, "model no more than the scene needs": the closed form where the case's
// closures have one (closed_forms.hpp), the steady finite-volume solver where they do not, and
// the transient solver only when the case asks about time (a finite t_end, an initial
// composition other than well mixed, snapshot times, or inertial momentum, i.e. a start from
// rest). A case that names a method gets that method.
#pragma once

#include <string>

#include "segrheo/model/case.hpp"

namespace segrheo {

struct SolverChoice {
  std::string method;  // closed_form | steady | transient
  std::string reason;  // why, for the summary
};

// The method a case with solver.method: auto runs (any other method is returned as it is).
SolverChoice choose_solver(const Case& c);

}  // namespace segrheo
