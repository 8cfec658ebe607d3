// The steady state of the finite-volume problem, solved directly (docs/theory.md, "Steady
// problem"): with zero flux through the base and the surface, a steady state has J = 0 on every
// interior face, and the mass of large grains fixes which of that one-parameter family it is,
//   J_k(f_{k-1}, f_k) = 0   (k = 1 .. N - 1),     sum_i f_i dy_i = M.
// Newton's method on these N equations: the Jacobian is lower bidiagonal (each face couples the
// two cells beside it) bordered by the mass row, solved exactly in O(N) by elimination; the step
// is shortened to keep 0 < f < 1 and to decrease the residual. Quasi-steady momentum (at steady
// state the momentum balance is quasi-steady whatever the momentum model).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "segrheo/dae/segregation_dae.hpp"
#include "segrheo/model/case.hpp"
#include "segrheo/model/profile.hpp"

namespace segrheo {

struct NewtonSettings {
  int max_iterations = 50;
  // Converged when every update is below this fraction of min(f, 1 - f) of its cell (or at the
  // round-off of f).
  double relative_update = 1e-10;
};

struct NewtonOutcome {
  std::vector<double> f;  // the last iterate (the solution when converged)
  bool converged = false;
  int iterations = 0;
  double steady_residual = 0.0;  // max_i |df_i/dt| = max_i |J_{i+1} - J_i| / dy_i at f
  std::string failure;           // why it stopped, when not converged
};

// Newton from f_guess (cell values in (0, 1)) to the steady state of mass M = sum f_i dy_i.
NewtonOutcome newton_steady_state(const SegregationDae& dae, std::vector<double> f_guess,
                                  double mass, const NewtonSettings& settings = {});

// solver.method: steady. Newton from the well-mixed state, and if that fails from `guess` (f_L at
// height y; the caller passes the closed form where the case's closures have one); then by
// continuation in the segregation strength (the speed scaled by s from 0, where the well-mixed
// state is exact, to 1); if that fails too, from a pseudo-transient run (IDA from the well-mixed
// start until the rate is below 1e-5). The summary says which path found it. Throws SolverError
// when none does.
using ProfileGuess = std::function<double(double y)>;
SolverResult solve_steady(const Case& c, const Closures& closures, const ProfileGuess& guess = {});

}  // namespace segrheo
