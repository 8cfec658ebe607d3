// Simulation: one DEM run, gluing the parts together in a fixed order (LAMMPS's Verlet::run):
//
//   setup (construction): wrap positions, build the list, compute forces (history not advanced)
//   each step:
//     1. VelocityVerlet::initial_integrate       half kick, drift                  (VV1)
//     2. if NeighbourList::needs_rebuild:         blow-up check: every position, velocity and
//                                                 angular velocity finite; wrap positions into
//                                                 the box, rebuild the list with CellList,
//                                                 ContactHistory::carry_over
//     3. ParticleStore::clear_forces, ContactForces::add (history advanced), Gravity::add
//     4. blow-up check: overlap beyond max_overlap_fraction (r_i + r_j)
//     5. VelocityVerlet::final_integrate          half kick                         (VV2)
// A non-finite position always asks for a rebuild (the displacement test fails on it), so a NaN
// or infinity is caught in the step where it reaches a position: the same step for a velocity,
// the next one for a force or an angular velocity. Checking every grain each step instead cost 4%.
//
// Contact laws, neighbour search and integration stay in their own classes; this one only owns
// them and the step counter. Checkpoints (checkpoint.hpp) save everything a step depends on, so a
// resumed run continues bit for bit on the same number of threads (the force loop carries no
// state of its own from step to step); on another number, to round-off.
#pragma once

#include <cstdint>
#include <functional>
#include <utility>

#include "segrheo/dem/box.hpp"
#include "segrheo/dem/cell_list.hpp"
#include "segrheo/dem/contact_forces.hpp"
#include "segrheo/dem/contact_history.hpp"
#include "segrheo/dem/gravity.hpp"
#include "segrheo/dem/hooke_history.hpp"
#include "segrheo/dem/neighbour_list.hpp"
#include "segrheo/dem/particle_store.hpp"
#include "segrheo/dem/velocity_verlet.hpp"

namespace segrheo::dem {

struct SimulationSettings {
  double dt = 1.0e-4;                  // sqrt(d_S/g): about 50 steps a contact (physics.md 4)
  double incline = 0.0;                // theta, radians
  double g = 1.0;                      // units of g
  double skin = 0.2;                   // d_S; list rebuilt when a grain has moved skin/2
  double max_overlap_fraction = 0.05;  // blow-up when delta > this (r_i + r_j)
  int threads = 1;  // OpenMP threads of the force loop, the integrator and the rebuild test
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

  void step();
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
  void set_threads(int threads) {
    forces_.set_threads(threads);
    settings_.threads = forces_.threads();
  }
  [[nodiscard]] int threads_used() const { return forces_.threads_used(); }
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

  void rebuild();
  void compute_forces(bool update_history);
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
};

}  // namespace segrheo::dem
