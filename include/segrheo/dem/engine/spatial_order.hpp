// Spatial order of the grains in memory (LAMMPS's "atom_modify sort"). A shear flow scrambles an
// initial order within a few tens of time units: the partners of a grain then lie anywhere in the
// arrays, every contact is a cache miss, and with two threads each one writes forces over the whole
// range of the other (measured on the r = 1.5 calibration run after 800 time units, 9,114 grains:
// 1.1e7 particle-steps/s on one thread and on two; after sorting 1.2e7 and 2.3e7). Simulation
// therefore sorts the grains every few list builds (SimulationSettings::sort_every).
//
// spatial_order: the grains by bins of width `bin`, y (the depth) slowest, then z, then x, and by
//   index within a bin, so that ForceBlocks' contiguous blocks of rows are horizontal slabs.
// renumber: a list and its shear history after ParticleStore::permute(order), so that every pair
//   keeps its history under the grains' new indices.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "segrheo/dem/engine/contact_history.hpp"
#include "segrheo/dem/engine/neighbour_list.hpp"
#include "segrheo/dem/engine/particle_store.hpp"

namespace segrheo::dem {

// Throws std::invalid_argument unless bin > 0 and every position is finite.
std::vector<std::size_t> spatial_order(const ParticleStore& particles, double bin);

// `order` as given to ParticleStore::permute (index k holds the grain that was at order[k]).
void renumber(NeighbourList& list, ContactHistory& history, std::span<const std::size_t> order);

}  // namespace segrheo::dem
