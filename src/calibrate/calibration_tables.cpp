#include "segrheo/calibrate/calibration_tables.hpp"

#include <cstdio>
#include <sstream>

#include "segrheo/format.hpp"

namespace segrheo {
namespace {

std::string exact(double v) { return fmt_g(v, 10); }

}  // namespace

std::string points_csv(const dem::Calibration& cal) {
  std::ostringstream out;
  out << "# intruder protocol, one row per release mass. Units: m_S, d_S, sqrt(g d_S), "
         "m_S g^(1/2) d_S^(-3/2) for eta; x = eta d_L v_L in m_S g\n"
      << "mass,trajectories,v_L,v_L_standard_error,mean_height,eta,x,x_standard_error\n";
  for (std::size_t k = 0; k < cal.velocities.size(); ++k) {
    const auto& v = cal.velocities[k];
    const auto& p = cal.points[k];
    out << exact(v.mass) << ',' << v.trajectories << ',' << exact(v.velocity) << ','
        << exact(v.standard_error) << ',' << exact(v.mean_height) << ','
        << exact(p.x / (v.diameter * (v.velocity != 0.0 ? v.velocity : 1.0))) << ',' << exact(p.x)
        << ',' << exact(p.sigma_x) << '\n';
  }
  return out.str();
}

std::string trajectories_csv(std::span<const dem::CycleRecord> cycles) {
  std::ostringstream out;
  out << "# y of every released intruder, d_S above the top of the base; t since its release, "
         "sqrt(d_S/g); mass m_S\n"
      << "cycle,intruder,mass,t,y\n";
  for (const auto& c : cycles) {
    for (const auto& tr : c.trajectories) {
      for (std::size_t f = 0; f < tr.t.size(); ++f) {
        out << tr.cycle << ',' << tr.intruder << ',' << exact(tr.mass) << ',' << exact(tr.t[f])
            << ',' << exact(tr.y[f]) << '\n';
      }
    }
  }
  return out.str();
}

std::string profile_csv(const dem::FlowProfile& p) {
  std::ostringstream out;
  out << "# depth profile averaged over the tracks. y: d_S above the base; u: sqrt(g d_S); "
         "gammadot: sqrt(g/d_S); P, tau: m_S g / d_S^2; eta: m_S g^(1/2) d_S^(-3/2); phi, mu, I: "
         "1\n"
      << "y,phi,u,gammadot,P,tau,mu,eta,I\n";
  for (std::size_t b = 0; b < p.y.size(); ++b) {
    out << exact(p.y[b]) << ',' << exact(p.phi[b]) << ',' << exact(p.u[b]) << ','
        << exact(p.shear_rate[b]) << ',' << exact(p.pressure[b]) << ',' << exact(p.shear_stress[b])
        << ',' << exact(p.friction[b]) << ',' << exact(p.viscosity[b]) << ','
        << exact(p.inertial_number[b]) << '\n';
  }
  return out.str();
}

}  // namespace segrheo
