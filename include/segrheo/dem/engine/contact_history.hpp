// ContactHistory: the shear displacement s of every listed pair (HH3 of hooke_history.hpp), stored
// entry by entry alongside a NeighbourList so that the force loop reads it without a lookup.
// A pair keeps its s while it stays in contact; s is zero for a pair that is not touching.
//
// When the list is rebuilt, carry_over() matches pairs by (i, j) between the old and the new list
// (both have sorted rows, so row by row this is a merge, O(pairs)). A touching pair is always in
// the new list (it is closer than r_i + r_j), so no history is ever lost; new pairs start at zero.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "segrheo/dem/engine/neighbour_list.hpp"
#include "segrheo/dem/engine/vec3.hpp"

namespace segrheo::dem {

class ContactHistory {
 public:
  // Zero history for every entry of the list.
  void reset(const NeighbourList& list);
  // Moves the history from the entries of old_list (which it must match) to those of new_list.
  void carry_over(const NeighbourList& old_list, const NeighbourList& new_list);
  // The same shared among threads: begin (one thread), rows [begin, end) of the new list (each
  // thread, disjoint ranges covering all rows), end (one thread), with barriers between.
  void begin_carry_over(const NeighbourList& old_list, const NeighbourList& new_list);
  void carry_over_rows(const NeighbourList& old_list, const NeighbourList& new_list,
                       std::size_t begin, std::size_t end);
  void end_carry_over() { shear_.swap(scratch_); }

  [[nodiscard]] std::span<Vec3> shear() { return shear_; }
  [[nodiscard]] std::span<const Vec3> shear() const { return shear_; }
  // The shear of grain i relative to grain j (indices), zero when the pair is not listed. The
  // entry holds it for the row's grain, the one with the smaller index; shear_of(j, i) is its
  // negative.
  [[nodiscard]] Vec3 shear_of(const NeighbourList& list, int i, int j) const;
  [[nodiscard]] std::size_t nonzero_entries() const;  // entries with a non-zero shear

  // Restores a saved history; throws std::invalid_argument unless it matches the list's entries.
  void restore(const NeighbourList& list, std::vector<Vec3> shear);

 private:
  std::vector<Vec3> shear_, scratch_;
};

}  // namespace segrheo::dem
