// ContactForces: the force loop. For every listed pair it takes the separation to the nearest
// image, skips pairs that do not touch (and zeroes their history), and adds the contact law's force
// and torques to both grains (Newton's third law, each pair once). It only adds forces: clearing
// them and moving grains belong to the caller and the integrator.
//
// Threads: Simulation::run gives each OpenMP thread one block of rows (ForceBlocks: contiguous
// rows). A thread adds the forces on grains no earlier block reaches straight into the particles'
// arrays; those on the others (the rows are sorted in space, so only grains near the block's
// lower border) it lists in row order (ForceTarget), and the lists are added after every thread's
// loop, in thread order. Each grain then gets its terms in the order one thread adds them, row by
// row, so a threaded run gives the same bits as a serial one, wherever the blocks' borders are.
// Each pair's history sits in its row, so threads never share it.
//
// The loop also reports the deepest overlap delta / (r_i + r_j) it saw, for the blow-up check.
#pragma once

#include <cstddef>

#include "segrheo/dem/engine/box.hpp"
#include "segrheo/dem/engine/contact_history.hpp"
#include "segrheo/dem/engine/hooke_history.hpp"
#include "segrheo/dem/engine/neighbour_list.hpp"
#include "segrheo/dem/engine/particle_store.hpp"

namespace segrheo::dem {

struct OverlapReport {
  double deepest = 0.0;  // largest delta / (r_i + r_j) over the touching pairs (0 when none)
  int i = -1;            // the pair where it occurred
  int j = -1;
  int contacts = 0;  // touching pairs
};

// A term of a grain's force and torque, kept to be added later (ForceTarget).
struct BorderTerm {
  std::size_t grain = 0;
  Vec3 force;
  Vec3 torque;
};

// Where a contact loop adds its forces and torques: for grains i >= direct_from into `force` and
// `torque` (the particles' arrays); the terms for the others are appended to `border`, in the
// order a serial loop would add them (needed only when direct_from > 0).
//
// With `sums`, the terms for partners j >= sums.from (grains another thread integrates, whose
// force lines it keeps in its cache) are summed, in the same order, into sums.force[j - from] and
// sums.torque[j - from] instead. A grain's first term is stored as 0 - term, as the loop would
// subtract it from a cleared force, and marks sums.seen[j - from]: the caller clears `seen` only
// and reads only the marked sums, which then equal the serial loop's partial sums.
struct PartialSums {
  std::size_t from = 0;
  Vec3* force = nullptr;
  Vec3* torque = nullptr;
  unsigned char* seen = nullptr;
};

struct ForceTarget {
  Vec3* force = nullptr;
  Vec3* torque = nullptr;
  std::size_t direct_from = 0;
  std::vector<BorderTerm>* border = nullptr;
  const PartialSums* sums = nullptr;  // rows i >= sums->from must not be in the loop's range
};

// Adds the listed terms to the particles' forces and torques, in order.
void add_border_terms(std::span<const BorderTerm> terms, Vec3* force, Vec3* torque);

// Stores the marked sums of grains [sums.from, sums.from + count) as their force and torque,
// which must be cleared and have no other terms yet (the serial loop's partial sums go first).
void store_partial_sums(const PartialSums& sums, std::size_t count, Vec3* force, Vec3* torque);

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
