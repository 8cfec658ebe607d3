// Simulation: one DEM run, gluing the parts together in a fixed order (LAMMPS's Verlet::run):
//
//   setup (construction): wrap positions, build the list, compute forces (history not advanced)
//   each step:
//     1. VelocityVerlet::initial_integrate       half kick, drift                  (VV1)
//     2. if NeighbourList::needs_rebuild:         blow-up check: every position, velocity and
//                                                 angular velocity finite; wrap positions into
//                                                 the box; every sort_every-th build, sort the
//                                                 grains in space (spatial_order.hpp); rebuild
//                                                 the list with CellList,
//                                                 ContactHistory::carry_over
//     3. ParticleStore::clear_forces, ContactForces::add (history advanced), Gravity::add
//     4. blow-up check: overlap beyond max_overlap_fraction (r_i + r_j)
//     5. VelocityVerlet::final_integrate          half kick                         (VV2)
// Within a run, gravity (3), 5 and the next step's 1, its rebuild test and its clearing of the
// forces go grain by grain in one pass (step_seam.hpp: the same bits, one pass over the arrays
// instead of five), except in a step with an external force or an overlap beyond the limit,
// which need every sum first.
// A non-finite position always asks for a rebuild (the displacement test fails on it), so a NaN
// or infinity is caught in the step where it reaches a position: the same step for a velocity,
// the next one for a force or an angular velocity. Checking every grain each step instead cost 4%.
//
// Threads (settings.threads > 1, OpenMP; ThreadedRun, src/dem/engine/threaded_run.hpp): run(steps)
// opens one parallel region for all its steps, not one per loop: on a shared machine each fork,
// join or barrier can cost as much as a few hundred grains' forces (bench/README.md). The contacts:
// each thread takes a block of rows of the half list (ForceBlocks), adds the forces on grains no
// earlier block reaches straight into the particles' arrays and lists the others (a border layer),
// added after every thread's loop in thread order, so every grain gets its terms in the serial
// loop's order (ForceTarget): any number of threads gives the bits of one. The borders between the
// blocks therefore need not be fixed: after each step they move by the threads' measured speeds
// (work per second, smoothed), since the two cores of a shared machine often run at different
// speeds for seconds. On two threads (no external force) a step has one barrier (SpinBarrier, at
// its end): each thread integrates the grains only it touches (gravity, 5, then 1 and 2 of the next
// step) as soon as its contacts are done (the first sums its terms on the border grains apart, so
// that their lines stay with the second), and the second, once the first's contacts are done (an
// atomic flag), takes those sums, adds its border terms and integrates the border grains; the
// split balances the two threads' whole busy time. On more threads, with an external force, or on
// two threads when the grains are unsorted in space (the border layer is then most of the second
// block), the per-grain work goes in chunks (WorkClaims) after a barrier: each thread starts on
// its own block's grains and, once done, takes over the rest of another's; two barriers a step on
// two threads, three on more, two more with an external force (applied by one thread). A list
// rebuild adds four (the binning on one thread, the rows on all). Errors found inside the region
// stop every thread at the same step and are thrown after it, as from a serial step.
//
// Contact laws, neighbour search and integration stay in their own classes; this one only owns
// them and the step counter. Checkpoints (checkpoint.hpp) save everything a step depends on, so a
// resumed run continues bit for bit, on any number of threads.
#pragma once

#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

#include "segrheo/dem/engine/box.hpp"
#include "segrheo/dem/engine/cell_list.hpp"
#include "segrheo/dem/engine/contact_forces.hpp"
#include "segrheo/dem/engine/contact_history.hpp"
#include "segrheo/dem/engine/force_blocks.hpp"
#include "segrheo/dem/engine/gravity.hpp"
#include "segrheo/dem/engine/hooke_history.hpp"
#include "segrheo/dem/engine/neighbour_list.hpp"
#include "segrheo/dem/engine/particle_store.hpp"
#include "segrheo/dem/engine/velocity_verlet.hpp"

namespace segrheo::dem {

struct SimulationSettings {
  // About 50 steps a contact (docs/theory.md, "DEM scene and protocol").
  double dt = 1.0e-4;                  // sqrt(d_S/g)
  double incline = 0.0;                // theta, radians
  double g = 1.0;                      // units of g
  double skin = 0.2;                   // d_S; list rebuilt when a grain has moved skin/2
  double max_overlap_fraction = 0.05;  // blow-up when delta > this (r_i + r_j)
  int threads = 1;                     // OpenMP threads of a run (one without OpenMP)
  // Grains sorted in space before every sort_every-th list build (0: never). The chute rebuilds
  // every 100-300 steps, so 10 sorts about as often as LAMMPS's default (every 1000 steps); a
  // sort of 9,000 grains costs about one step. Grain ids do not change (particle_store.hpp).
  int sort_every = 10;
  HookeHistoryParameters contact;
};

// A force added to the grains after the contacts and gravity in every force evaluation (the
// intruder protocol's tether and mutual repulsion, intruder_hold.hpp).
using ExternalForce = std::function<void(ParticleStore&, const Box&)>;

struct EnergyBreakdown {
  double translational = 0.0;  // sum m v^2 / 2
  double rotational = 0.0;     // sum I w^2 / 2
  double elastic = 0.0;        // springs of the touching pairs, k_n delta^2/2 + k_t |s|^2/2
  double gravitational = 0.0;  // -sum m g . x, with the wrapped positions
  [[nodiscard]] double total() const {
    return translational + rotational + elastic + gravitational;
  }
};

class Simulation {
 public:
  // Validates the settings (std::invalid_argument) and runs the setup.
  Simulation(ParticleStore particles, const Box& box, const SimulationSettings& settings);

  void step() { run(1); }
  void run(std::int64_t steps);

  [[nodiscard]] std::int64_t step_count() const { return step_; }
  [[nodiscard]] double time() const { return static_cast<double>(step_) * settings_.dt; }
  [[nodiscard]] const ParticleStore& particles() const { return particles_; }
  // Mutable access for protocols (set masses, velocities, freeze grains) between steps.
  ParticleStore& particles() { return particles_; }
  [[nodiscard]] const Box& box() const { return box_; }
  [[nodiscard]] const SimulationSettings& settings() const { return settings_; }
  [[nodiscard]] const NeighbourList& neighbours() const { return list_; }
  [[nodiscard]] const ContactHistory& history() const { return history_; }
  [[nodiscard]] const OverlapReport& last_overlap() const { return overlap_; }
  [[nodiscard]] const HookeHistory& contact_law() const { return forces_.law(); }
  // threads >= 1 (std::invalid_argument otherwise); without OpenMP every run uses one.
  void set_threads(int threads);
  // Threads the last run actually ran on (OpenMP may grant fewer than asked).
  [[nodiscard]] int threads_used() const { return threads_used_; }
  // Tilts the chute (the protocol starts at 30 degrees, then runs at 25); the new gravity acts
  // from the next force evaluation, i.e. from the second half kick of the next step.
  void set_incline(double incline_radians);
  // Adds `force` from the next force evaluation on (an empty function removes it). Not saved in
  // checkpoints: whoever set it sets it again after a resume.
  void set_external_force(ExternalForce force) { external_ = std::move(force); }

  [[nodiscard]] EnergyBreakdown energy() const;

 private:
  struct Restored {};  // tag: the checkpoint reader restores the state, so no setup
  Simulation(ParticleStore particles, const Box& box, const SimulationSettings& settings, Restored);
  friend class CheckpointReader;
  friend class ThreadedRun;  // a run on threads > 1 (src/dem/engine/threaded_run.hpp)

  void serial_run(std::int64_t steps);  // steps > 0
  void split_blocks();  // by speeds_ once every thread's is measured, else equal work
  void rebuild();
  [[nodiscard]] bool sort_due() const;
  void sort_grains();
  void compute_forces(bool update_history);
  void check_overlap() const;
  void check_finite() const;

  SimulationSettings settings_;
  ParticleStore particles_;
  Box box_;
  CellList cells_;
  NeighbourList list_, spare_list_;
  ContactHistory history_;
  ContactForces forces_;
  Gravity gravity_;
  VelocityVerlet integrator_;
  OverlapReport overlap_;
  ExternalForce external_;
  std::int64_t step_ = 0;
  int threads_used_ = 1;
  ForceBlocks blocks_;  // the threads' rows of the list, replanned at every build
  // Each thread's contact speed (estimated work per second, 0 until measured), for the split of
  // the rows; the split does not change the results, so this is not saved in checkpoints.
  std::vector<double> speeds_;
  std::vector<std::vector<BorderTerm>> border_terms_;  // each thread's (contact_forces.hpp)
  std::vector<std::vector<int>> row_buffers_;          // each thread's rows of a list build
};

}  // namespace segrheo::dem
