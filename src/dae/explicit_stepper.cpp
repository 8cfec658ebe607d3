#include "segrheo/dae/explicit_stepper.hpp"

#include <algorithm>
#include <cmath>

namespace segrheo {

ExplicitRun run_ssp_rk2(const SegregationDae& dae, std::vector<double> f, double t0, double dt,
                        long n_steps) {
  ExplicitRun out;
  out.t = t0;
  out.f_min = *std::min_element(f.begin(), f.end());
  out.f_max = *std::max_element(f.begin(), f.end());
  const std::size_t n = f.size();
  std::vector<double> stage(n);
  for (long k = 0; k < n_steps; ++k) {
    const std::vector<double> r1 = dae.composition_rate(out.t, f);
    for (std::size_t i = 0; i < n; ++i) stage[i] = f[i] + dt * r1[i];
    const std::vector<double> r2 = dae.composition_rate(out.t + dt, stage);
    for (std::size_t i = 0; i < n; ++i) f[i] = 0.5 * (f[i] + stage[i] + dt * r2[i]);
    out.t += dt;
    ++out.steps;
    for (double v : f) {
      out.f_min = std::min(out.f_min, v);
      out.f_max = std::max(out.f_max, v);
      if (!std::isfinite(v) || std::abs(v) > 10.0) out.blew_up = true;
    }
    if (out.blew_up) break;
  }
  out.f = std::move(f);
  return out;
}

}  // namespace segrheo
