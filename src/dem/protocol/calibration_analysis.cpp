#include "segrheo/dem/protocol/calibration_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "segrheo/dem/engine/units.hpp"

namespace segrheo::dem {

FlowProfile average_profiles(std::span<const CycleRecord> cycles) {
  if (cycles.empty()) throw std::invalid_argument("average_profiles: no cycles");
  std::size_t bins = cycles.front().profile.y.size();
  for (const auto& c : cycles) bins = std::min(bins, c.profile.y.size());
  FlowProfile out;
  out.y.assign(cycles.front().profile.y.begin(),
               cycles.front().profile.y.begin() + static_cast<std::ptrdiff_t>(bins));
  std::vector<double> sxy(bins, 0.0), syy(bins, 0.0);
  out.phi.assign(bins, 0.0);
  out.u.assign(bins, 0.0);
  const double n = static_cast<double>(cycles.size());
  for (const auto& c : cycles) {
    for (std::size_t b = 0; b < bins; ++b) {
      out.phi[b] += c.profile.phi[b] / n;
      out.u[b] += c.profile.u[b] / n;
      sxy[b] += c.profile.stress_xy[b] / n;
      syy[b] += c.profile.stress_yy[b] / n;
    }
  }
  const double rho_p = kParticleDensity;
  for (std::size_t b = 0; b < bins; ++b) {
    double gd = 0.0;  // (DP3)
    if (bins > 1) {
      const std::size_t lo = b == 0 ? 0 : b - 1, hi = b + 1 == bins ? b : b + 1;
      gd = (out.u[hi] - out.u[lo]) / (out.y[hi] - out.y[lo]);
    }
    const double p = syy[b], tau = -sxy[b];
    out.shear_rate.push_back(gd);
    out.pressure.push_back(p);
    out.shear_stress.push_back(tau);
    out.friction.push_back(p > 0.0 ? tau / p : 0.0);
    out.viscosity.push_back(gd != 0.0 ? tau / gd : 0.0);
    out.inertial_number.push_back(p > 0.0 ? gd / std::sqrt(p / rho_p) : 0.0);  // (DP5)
  }
  return out;
}

double profile_at(const FlowProfile& profile, const std::vector<double>& column, double y) {
  const auto& ys = profile.y;
  if (ys.empty() || column.size() != ys.size()) {
    throw std::invalid_argument("profile_at: empty profile or column of another length");
  }
  if (y <= ys.front()) return column.front();
  if (y >= ys.back()) return column.back();
  const auto it = std::upper_bound(ys.begin(), ys.end(), y);
  const auto hi = static_cast<std::size_t>(it - ys.begin()), lo = hi - 1;
  const double w = (y - ys[lo]) / (ys[hi] - ys[lo]);
  return (1.0 - w) * column[lo] + w * column[hi];
}

Calibration analyse_calibration(std::span<const CycleRecord> cycles, double incline,
                                double tether_height) {
  if (cycles.empty()) throw std::invalid_argument("analyse_calibration: no cycles");
  Calibration cal;
  cal.cycles = static_cast<int>(cycles.size());
  cal.tether_height = tether_height;
  cal.profile = average_profiles(cycles);
  const FlowProfile& fp = cal.profile;

  std::vector<IntruderTrajectory> all;
  for (const auto& c : cycles) all.insert(all.end(), c.trajectories.begin(), c.trajectories.end());
  cal.trajectories = all.size();
  cal.velocities = rise_velocities(all);
  for (const auto& v : cal.velocities) {
    const double eta = profile_at(fp, fp.viscosity, v.mean_height);
    cal.points.push_back(
        {v.mass, eta * v.diameter * v.velocity, eta * v.diameter * v.standard_error});
  }
  // A mass with a single trajectory has no spread, hence no error: then no point is weighted.
  if (std::any_of(cal.points.begin(), cal.points.end(),
                  [](const NeutralMassPoint& p) { return p.sigma_x == 0.0; })) {
    for (auto& p : cal.points) p.sigma_x = 0.0;
  }
  cal.fit = fit_neutral_mass(cal.points, incline);

  cal.phi = profile_at(fp, fp.phi, tether_height);
  cal.shear_rate = profile_at(fp, fp.shear_rate, tether_height);
  cal.inertial_number = profile_at(fp, fp.inertial_number, tether_height);
  cal.viscosity = profile_at(fp, fp.viscosity, tether_height);
  cal.friction = profile_at(fp, fp.friction, tether_height);

  for (const auto& c : cycles) cal.kinetic_energy.push_back(c.kinetic_energy);
  if (cycles.size() > 1 && cycles.front().kinetic_energy > 0.0) {
    cal.kinetic_energy_drift = (cycles.back().kinetic_energy - cycles.front().kinetic_energy) /
                               cycles.front().kinetic_energy;
  }

  std::vector<double> bs;
  for (const auto& c : cycles) {
    if (c.msd_tracked > 0 && cal.shear_rate > 0.0) bs.push_back(c.msd_diffusion / cal.shear_rate);
  }
  if (!bs.empty()) {
    double mean = 0.0;
    for (const double b : bs) mean += b;
    mean /= static_cast<double>(bs.size());
    double var = 0.0;
    for (const double b : bs) var += (b - mean) * (b - mean);
    cal.b = mean;
    const auto n = static_cast<double>(bs.size());
    cal.b_standard_error = bs.size() > 1 ? std::sqrt(var / (n - 1.0) / n) : 0.0;
  }
  return cal;
}

}  // namespace segrheo::dem
