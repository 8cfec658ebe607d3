// ForceBlocks: how a threaded run splits the rows of the half list among its threads for the
// contact loop: one contiguous block of rows per thread (each thread's grains then stay in its
// own cache; interleaved chunks of rows were 1.6 times slower on two threads), of about equal
// estimated work. A row costs its listed pairs plus kTouchingWeight for each pair that touched at
// the build: the contact law costs several times the distance test every listed pair gets, and a
// chute is dense at the base and dilute at the surface, in row order, so that equal pair counts
// left the two threads 1.75 : 1 apart. split() then moves the borders by the threads' measured
// speeds (a shared machine's cores run at different speeds); the forces do not depend on where
// the borders are (contact_forces.hpp). direct_from tells each block which grains it shares with
// earlier blocks.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "segrheo/dem/engine/box.hpp"
#include "segrheo/dem/engine/neighbour_list.hpp"

namespace segrheo::dem {

class ForceBlocks {
 public:
  static constexpr double kTouchingWeight = 3.0;  // bench/README.md: measured balance

  // Plans `threads` blocks of `list` of equal work; `radius` (the grains' radii) and `box`
  // recount the touching pairs of a restored list, which does not carry them.
  void plan(const NeighbourList& list, std::span<const double> radius, const Box& box, int threads);
  // Moves the borders so that block b gets the share speeds[b] / sum(speeds) of the work (one
  // speed > 0 per block of the plan): threads that run faster get more rows.
  void split(std::span<const double> speeds);
  // The estimated work of rows [first, last).
  [[nodiscard]] double work(std::size_t first, std::size_t last) const {
    return work_[last] - work_[first];
  }
  // Whether the plan is for this build of the list (NeighbourList::builds) and thread count.
  [[nodiscard]] bool planned_for(const NeighbourList& list, int threads) const {
    return builds_ == list.builds() && blocks() == threads;
  }

  [[nodiscard]] int blocks() const { return static_cast<int>(start_.size()) - 1; }
  // Rows [first, second) of block b (thread b's).
  [[nodiscard]] std::pair<std::size_t, std::size_t> rows(int block) const {
    const auto b = static_cast<std::size_t>(block);
    return {start_[b], start_[b + 1]};
  }
  // The first grain from which on no earlier block's pairs reach: block b's contacts may share
  // the grains [rows(b).first, direct_from(b)) with earlier blocks, and no others (a half list
  // has partners j > i only). 0 for block 0.
  [[nodiscard]] std::size_t direct_from(int block) const {
    return direct_from_[static_cast<std::size_t>(block)];
  }

 private:
  std::vector<std::size_t> start_{0};
  std::vector<std::size_t> direct_from_{0};
  std::vector<double> work_;        // the work of rows 0 .. i-1
  std::vector<std::size_t> reach_;  // one past the farthest grain rows 0 .. i-1 touch
  std::int64_t builds_ = -1;
};

}  // namespace segrheo::dem
