// step_seam: the work between two steps of velocity Verlet, grain by grain in one pass: gravity
// on the step's forces, the second half kick (VV2, velocity_verlet.hpp), the next step's first
// half kick and drift (VV1), its list rebuild test (skin/2, NeighbourList::needs_rebuild) and its
// cleared force and torque. Each grain gets the same operations in the same order as from
// Gravity::add, final_integrate, initial_integrate, needs_rebuild and clear_forces called one
// after the other, so the same bits; but its arrays are read and written once instead of five
// times (bench/README.md: the per-grain work was about a tenth of a step on one thread, and on two
// threads, with half the grains each, it took each thread as long as it took one).
//
// Only for a step without an external force and within the overlap limit: those need every sum
// before the kick (Simulation::run).
#pragma once

#include <cstddef>

#include "segrheo/dem/engine/gravity.hpp"
#include "segrheo/dem/engine/neighbour_list.hpp"
#include "segrheo/dem/engine/particle_store.hpp"
#include "segrheo/dem/engine/velocity_verlet.hpp"

namespace segrheo::dem {

// Grains [begin, end); returns whether one of them has moved more than skin/2 since the list's
// build (or is not finite), i.e. whether the next step must rebuild the list.
//
// lines_elsewhere: the grains' positions and velocities were last read by another processor (the
// border grains of the two-thread step, threaded_run.hpp). Then the stores wait for their lines
// to be taken over, a few at a time; the loop asks for the lines of x, v and omega some grains
// ahead instead, with intent to write (PREFETCHW, where the processor has it): the border grains'
// pass at 2,443 grains took 5.5-6.3k cycles a step instead of 9.0-9.4k (bench/README.md). The
// results do not depend on it.
bool close_and_open_step(ParticleStore& particles, std::size_t begin, std::size_t end,
                         const Gravity& gravity, const VelocityVerlet& integrator,
                         const NeighbourList& list, bool lines_elsewhere = false);

}  // namespace segrheo::dem
