// ContactForces: the force loop. For every listed pair it takes the separation to the nearest
// image, skips pairs that do not touch (and zeroes their history), and adds the contact law's force
// and torques to both grains (Newton's third law, each pair once). It only adds forces: clearing
// them and moving grains belong to the caller and the integrator.
//
// Threads: Simulation::run gives each OpenMP thread one block of rows (ForceBlocks: contiguous
// rows of about equal work). A thread adds the forces on the grains that an earlier block also
// reaches (the rows are sorted in space, so only grains near the blocks' border) into its own
// arrays, summed afterwards, and the rest straight into the particles' arrays (ForceTarget). Each
// pair's history sits in its row, so threads never share it. The result differs from one
// thread's only by the order of the floating-point sums (round-off); a given thread count always
// gives the same bits.
//
// The loop also reports the deepest overlap delta / (r_i + r_j) it saw, for the blow-up check.
#pragma once

#include <cstddef>

#include "segrheo/dem/box.hpp"
#include "segrheo/dem/contact_history.hpp"
#include "segrheo/dem/hooke_history.hpp"
#include "segrheo/dem/neighbour_list.hpp"
#include "segrheo/dem/particle_store.hpp"

namespace segrheo::dem {

struct OverlapReport {
  double deepest = 0.0;  // largest delta / (r_i + r_j) over the touching pairs (0 when none)
  int i = -1;            // the pair where it occurred
  int j = -1;
  int contacts = 0;  // touching pairs
};

// Where a contact loop adds its forces and torques: for grains i >= direct_from into `force` and
// `torque` (the particles' arrays), for the others into `own_force` and `own_torque` (a thread's
// arrays of particles.size(), which another thread's block may also reach below direct_from).
struct ForceTarget {
  Vec3* force = nullptr;
  Vec3* torque = nullptr;
  Vec3* own_force = nullptr;
  Vec3* own_torque = nullptr;
  std::size_t direct_from = 0;
};

// The deeper of two reports, with the contacts of both (to merge the threads' reports).
OverlapReport merge(const OverlapReport& a, const OverlapReport& b);

class ContactForces {
 public:
  explicit ContactForces(const HookeHistory& law) : law_(law) {}

  [[nodiscard]] const HookeHistory& law() const { return law_; }

  // Adds every contact's force and torque to particles.force()/torque() and advances the history
  // by dt (update_history = false at setup, as LAMMPS does, so a restart does not count a step
  // twice). The history must match the list (std::logic_error otherwise).
  OverlapReport add(ParticleStore& particles, const Box& box, const NeighbourList& list,
                    ContactHistory& history, double dt, bool update_history) const;

  // The same for the pairs of rows [row_begin, row_end) only, added into `target`, for one
  // thread of a threaded caller. No checks.
  OverlapReport add_rows(ParticleStore& particles, const Box& box, const NeighbourList& list,
                         ContactHistory& history, double dt, bool update_history,
                         std::size_t row_begin, std::size_t row_end,
                         const ForceTarget& target) const;

 private:
  HookeHistory law_;
};

}  // namespace segrheo::dem
