// Solvers of a mixture of three or more species (MulticomponentDae; docs/theory.md, "Mixtures of N
// species"). Both start from the well-mixed layer and time-step it with IDA (BDF, the DAE's
// banded Jacobian, which keeps every species' mass and sum_n f_n = 1) to a detected steady state
// (max |df/dt| < solver.steady_tolerance);
//   steady:    then Newton on the steady equations themselves (every species' flux balance with
//              its mass, and sum_n f_n = 1 in every cell), so that the profile carries the grid's
//              error alone; its result is the steady profile and the path's counters.
//   transient: the same, with the time series of every species' centre of mass.
#pragma once

#include <string>
#include <vector>

#include "segrheo/dae/multicomponent_dae.hpp"
#include "segrheo/dae/transient_solver.hpp"
#include "segrheo/model/case.hpp"
#include "segrheo/model/profile.hpp"

namespace segrheo {

// Throws SolverError on an IDA failure, a non-finite state or a Newton finish that fails for the
// steady method.
SolverResult solve_multicomponent(const Case& c, const Closures& closures,
                                  const ProgressFn& progress = nullptr);

// Newton on the steady equations of `dae` from state y (sizes dae.size()), keeping every
// species' mass `masses` (d_S): converged, the state, the iterations and max |df/dt| at the end.
struct MulticomponentNewton {
  bool converged = false;
  std::vector<double> y;
  int iterations = 0;
  double steady_residual = 0.0;
  std::string failure;
};
MulticomponentNewton multicomponent_steady_state(const MulticomponentDae& dae,
                                                 std::vector<double> y,
                                                 const std::vector<double>& masses);

}  // namespace segrheo
