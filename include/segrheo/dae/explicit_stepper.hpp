// ExplicitStepper: fixed-step SSP-RK2 (Heun; Shu & Osher 1988) on the composition equation of a
// quasi-steady SegregationDae, f' = -div J(f). The baseline against which IDA is measured: it is
// second order in time and stable only below a step limit set by diffusion (dt < dy^2 / 2D) and
// advection (dt < dy / v), which the stability study (bench/) maps out.
#pragma once

#include <vector>

#include "segrheo/dae/segregation_dae.hpp"

namespace segrheo {

struct ExplicitRun {
  std::vector<double> f;  // composition at the end (or at the failure)
  double t = 0.0;         // time reached
  long steps = 0;
  bool blew_up = false;             // a non-finite value or |f| > 10 appeared
  double f_min = 0.0, f_max = 0.0;  // over all steps
};

// Steps f from t0 by n_steps of size dt.
ExplicitRun run_ssp_rk2(const SegregationDae& dae, std::vector<double> f, double t0, double dt,
                        long n_steps);

}  // namespace segrheo
