// DepthProfiles: coarse-grained depth profiles of a chute flow, in bins of width
// dy along y from y_min, time-averaged over the calls to sample() (each call adds one snapshot;
// averages are ratios of sums over all snapshots).
//
// With A = lx lz the cell's area, V_b = A dy a bin's volume and S the number of snapshots:
//   phi_b      = sum_s sum_i V_i^b / (S V_b), V_i^b the exact volume of sphere i cut by the slab
//                (sphere-slab intersection, (DP1) in the .cpp) (DP1)
//   u_b        = sum_s sum_i V_i^b v_x,i / sum_s sum_i V_i^b   (volume = mass weighted mean) (DP2)
//   gammadot_b = (u_{b+1} - u_{b-1}) / (2 dy), one-sided at the two end bins                (DP3)
//   sigma_ab   = kinetic + contact, compressive positive: (DP4)
//     kinetic: (1/(S V_b)) sum over grains whose centre is in b of m (v_a - <v_a>_b)(v_b -
//     <v_b>_b),
//              the fluctuation about the bin's time-averaged mean (mass weighted, by centre)
//     contact: (1/(S V_b)) sum over touching pairs of F_a d_b f^b, F the force on i from j,
//              d = x_i - x_j (nearest image) and f^b the fraction of the branch's extent in y
//              that lies in bin b (the Irving-Kirkwood line distribution: the branch, not its
//              end points, carries the force, so a contact across a bin edge is split in
//              proportion; a branch with d_y = 0 goes wholly to its bin)
//   P = sigma_yy, tau = -sigma_xy, mu = tau / P, eta = tau / gammadot,
// The signs: with compression positive, the layer above a plane y pushes down on it (sigma_yy > 0)
// and drags it downslope, which is sigma_xy < 0 (the momentum balance d sigma_xy / dy =
// rho phi g sin theta, sigma_xy = 0 at the free surface); tau = -sigma_xy is then the positive
// shear stress of a chute flow (the tension-positive sigma_xy), so mu, eta > 0 where u_x grows
// with y.
//   I = gammadot d / sqrt(P / rho_p)   (GDR MiDi 2004; rho_p = 6/pi)                          (DP5)
// The contact forces are re-evaluated from the current state with the stored shear history and
// without advancing it, so sampling does not disturb the run. Frozen grains count in phi and in
// the contact stress (their contacts with mobile grains carry the load into the base).
#pragma once

#include <cstddef>
#include <vector>

#include "segrheo/dem/engine/simulation.hpp"

namespace segrheo::dem {

class DepthProfiles {
 public:
  // Bins [y_min + b dy, y_min + (b + 1) dy) for b < bins; throws std::invalid_argument unless
  // dy > 0, bins > 0 and lx, lz > 0.
  // The volume of the grains of each type in `tracked_types` is also binned, for the species'
  // shares of the solid volume (a bidisperse mixture's f_L, or every species of N).
  DepthProfiles(double y_min, double bin_width, std::size_t bins, double lx, double lz,
                std::vector<int> tracked_types = {});

  void sample(const Simulation& simulation);
  void reset();

  [[nodiscard]] std::size_t bins() const { return bins_; }
  [[nodiscard]] std::size_t samples() const { return samples_; }
  [[nodiscard]] double bin_width() const { return dy_; }
  [[nodiscard]] double bin_centre(std::size_t b) const;

  [[nodiscard]] double packing_fraction(std::size_t b) const;  // (DP1)
  [[nodiscard]] double velocity(std::size_t b) const;          // (DP2), 0 for an empty bin
  // Volume of the k-th tracked type / volume of all grains in bin b (0 for an empty bin).
  [[nodiscard]] double type_fraction(std::size_t b, std::size_t k = 0) const;
  [[nodiscard]] const std::vector<int>& tracked_types() const { return tracked_types_; }
  [[nodiscard]] double shear_rate(std::size_t b) const;  // (DP3)
  [[nodiscard]] double stress_xy(std::size_t b) const;   // (DP4)
  [[nodiscard]] double stress_yy(std::size_t b) const;
  [[nodiscard]] double kinetic_stress_yy(std::size_t b) const;
  [[nodiscard]] double pressure(std::size_t b) const { return stress_yy(b); }
  [[nodiscard]] double shear_stress(std::size_t b) const { return -stress_xy(b); }
  [[nodiscard]] double friction(std::size_t b) const;   // mu = tau / P
  [[nodiscard]] double viscosity(std::size_t b) const;  // eta = tau / gammadot
  // I with grain diameter d (1 for the small grains).
  [[nodiscard]] double inertial_number(std::size_t b, double diameter = 1.0) const;

  // Volume of the sphere of radius r centred at c that lies between the planes y = a < y = b.
  [[nodiscard]] static double sphere_slab_volume(double c, double r, double a, double b);

 private:
  [[nodiscard]] double bin_volume_total() const;  // S V_b
  void add_branch(double y_i, double y_j, double sxy, double syy);

  double y_min_, dy_;
  std::size_t bins_;
  double area_;
  std::size_t samples_ = 0;
  // Per bin sums over snapshots.
  std::vector<int> tracked_types_;
  std::vector<int> slot_of_type_;                    // type -> index into tracked_types_, or -1
  std::vector<double> volume_, volume_vx_;           // (DP1), (DP2)
  std::vector<std::vector<double>> volume_tracked_;  // per tracked type, for type_fraction
  std::vector<double> mass_, mass_vx_, mass_vy_;     // kinetic part, by centre
  std::vector<double> mass_vxvy_, mass_vyvy_;
  std::vector<double> contact_xy_, contact_yy_;
};

}  // namespace segrheo::dem
