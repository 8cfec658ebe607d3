// ContactForces: the force loop. For every listed pair it takes the separation to the nearest
// image, skips pairs that do not touch (and zeroes their history), and adds the contact law's force
// and torques to both grains (Newton's third law, each pair once). It only adds forces: clearing
// them and moving grains belong to the caller and the integrator.
//
// Threads (OpenMP): the rows of the half list are split into contiguous blocks of about equal pair
// counts, one per thread. Each pair's history sits in its row, so threads never share it; forces
// on partner grains may collide, so thread 0 adds into the store and every other thread into a
// private array, summed into the store in thread order afterwards. The result differs from one
// thread's only by the order of the floating-point sums (round-off); a given thread count always
// gives the same bits.
//
// The loop also reports the deepest overlap delta / (r_i + r_j) it saw, for the blow-up check.
#pragma once

#include <vector>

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

class ContactForces {
 public:
  explicit ContactForces(const HookeHistory& law, int threads = 1);

  // threads >= 1; more than one needs OpenMP (without it the loop runs on one thread).
  void set_threads(int threads);
  [[nodiscard]] int threads() const { return threads_; }
  // Threads the last add() actually ran on (OpenMP may grant fewer than asked).
  [[nodiscard]] int threads_used() const { return threads_used_; }
  [[nodiscard]] const HookeHistory& law() const { return law_; }

  // Adds every contact's force and torque to particles.force()/torque() and advances the history
  // by dt (update_history = false at setup, as LAMMPS does, so a restart does not count a step
  // twice). The history must match the list.
  OverlapReport add(ParticleStore& particles, const Box& box, const NeighbourList& list,
                    ContactHistory& history, double dt, bool update_history);

 private:
  OverlapReport add_rows(ParticleStore& particles, const Box& box, const NeighbourList& list,
                         ContactHistory& history, double dt, bool update_history,
                         std::size_t row_begin, std::size_t row_end, Vec3* force,
                         Vec3* torque) const;

  HookeHistory law_;
  int threads_;
  int threads_used_ = 1;
  std::vector<std::vector<Vec3>> force_buffers_, torque_buffers_;  // threads 1..T-1
};

}  // namespace segrheo::dem
