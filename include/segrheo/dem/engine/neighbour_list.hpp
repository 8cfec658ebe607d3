// NeighbourList: the Verlet list of candidate contacts, every pair closer than r_i + r_j + skin
// at the last build, each pair once (a half list in compressed rows: row i holds the partners
// j > i of grain i, sorted). Built by CellList.
//
// Rebuild criterion (LAMMPS "neigh_modify check yes"): the list stays valid while no grain has
// moved more than skin/2 since the build, because two grains can then have closed their gap by at
// most skin. A non-finite position also asks for a rebuild, where the blow-up check reports it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "segrheo/dem/engine/box.hpp"
#include "segrheo/dem/engine/cell_list.hpp"
#include "segrheo/dem/engine/particle_store.hpp"

namespace segrheo::dem {

class NeighbourList {
 public:
  explicit NeighbourList(double skin);  // throws std::invalid_argument unless skin > 0

  [[nodiscard]] double skin() const { return skin_; }
  // The rebuild criterion: a grain has moved too far once its squared displacement since the
  // build exceeds this, (skin/2)^2.
  [[nodiscard]] double rebuild_distance2() const { return 0.25 * skin_ * skin_; }

  // Positions must already be wrapped into the box along its periodic axes. builds() counts on
  // from `previous` when given (two lists that take turns keep one count).
  void build(const ParticleStore& particles, const Box& box, CellList& cells,
             const NeighbourList* previous = nullptr);

  // The same build shared among threads (Simulation::run), in phases separated by barriers:
  //   begin_build (one thread): bins the grains (CellList::bin);
  //   build_rows (each thread, its own range [begin, end) and scratch array): finds the rows;
  //   count_rows (one thread): the offsets, from the row lengths;
  //   copy_rows (each thread, the `begin` and scratch of its build_rows): puts the rows in place.
  void begin_build(const ParticleStore& particles, const Box& box, CellList& cells,
                   const NeighbourList* previous);
  void build_rows(const ParticleStore& particles, const Box& box, const CellList& cells,
                  std::size_t begin, std::size_t end, std::vector<int>& scratch);
  void count_rows();
  void copy_rows(std::size_t begin, const std::vector<int>& scratch);
  [[nodiscard]] bool needs_rebuild(std::span<const Vec3> positions) const {
    return needs_rebuild(positions, 0, positions.size());
  }
  // The test on grains [begin, end) only (one thread's share in Simulation::run); true as well
  // when the number of grains has changed since the build.
  [[nodiscard]] bool needs_rebuild(std::span<const Vec3> positions, std::size_t begin,
                                   std::size_t end) const;

  [[nodiscard]] std::size_t rows() const { return offsets_.empty() ? 0 : offsets_.size() - 1; }
  [[nodiscard]] std::size_t pairs() const { return partners_.size(); }
  // Row i is partners()[offsets()[i] .. offsets()[i + 1]).
  [[nodiscard]] std::span<const int> offsets() const { return offsets_; }
  [[nodiscard]] std::span<const int> partners() const { return partners_; }
  // Position of every grain at the last build (the reference of the rebuild criterion).
  [[nodiscard]] std::span<const Vec3> reference_positions() const { return reference_; }
  [[nodiscard]] std::int64_t builds() const { return builds_; }
  // Per row, the pairs that touched at the build (the threads' work estimate, force_blocks.hpp);
  // empty after restore().
  [[nodiscard]] std::span<const int> touching() const { return touching_; }
  // The entry of pair (i, j) (any order), or -1 if the pair is not listed.
  [[nodiscard]] std::ptrdiff_t find(int i, int j) const;

  // Restores a list saved by the checkpoint writer; throws std::invalid_argument if the arrays do
  // not form a half list (sizes, sorted rows, partners > row).
  void restore(std::vector<int> offsets, std::vector<int> partners, std::vector<Vec3> reference,
               std::int64_t builds);

 private:
  double skin_;
  std::vector<int> offsets_, partners_, touching_;
  std::vector<Vec3> reference_;
  std::vector<int> scratch_;  // the rows of a one-thread build
  std::int64_t builds_ = 0;
};

}  // namespace segrheo::dem
