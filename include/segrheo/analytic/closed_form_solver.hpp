// ClosedFormSolver: the steady state of a case from the closed forms, built on the same closure
// objects the numerical solvers use: composition from SteadyConcentration (Eq. 7 and its
// constant/linear variants), velocity from SteadyVelocity, and every other column of the profile
// from the closures at the resulting state.
#pragma once

#include "segrheo/model/case.hpp"
#include "segrheo/model/profile.hpp"

namespace segrheo {

// The paper's A = alpha0 cot(theta) / (6 b c phi) for a case's closures (Eq. 7).
// Throws SolverError when the closures are not force_based + shear_scaled.
double segregation_number(const Case& c, const Closures& closures);

// Throws SolverError (e.g. f_0L out of double range).
SolverResult solve_closed_form(const Case& c, const Closures& closures);

}  // namespace segrheo
