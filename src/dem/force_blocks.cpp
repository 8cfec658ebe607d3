#include "segrheo/dem/force_blocks.hpp"

#include <algorithm>

namespace segrheo::dem {
namespace {

// Pairs of row i that touch at the list's reference positions (as NeighbourList's build counts).
int touching_pairs(const NeighbourList& list, std::span<const double> radius, const Box& box,
                   std::size_t i) {
  const auto offsets = list.offsets();
  const auto partners = list.partners();
  const auto position = list.reference_positions();
  int touching = 0;
  for (auto k = static_cast<std::size_t>(offsets[i]); k < static_cast<std::size_t>(offsets[i + 1]);
       ++k) {
    const auto j = static_cast<std::size_t>(partners[k]);
    const double d2 = norm2(box.minimum_image(position[i] - position[j]));
    const double contact = radius[i] + radius[j];
    touching += d2 < contact * contact ? 1 : 0;
  }
  return touching;
}

}  // namespace

void ForceBlocks::plan(const NeighbourList& list, std::span<const double> radius, const Box& box,
                       int threads) {
  const std::size_t rows = list.rows();
  const auto offsets = list.offsets();
  const auto touching = list.touching();
  const bool counted = touching.size() == rows;
  work_.assign(rows + 1, 0.0);
  for (std::size_t i = 0; i < rows; ++i) {
    const int contacts = counted ? touching[i] : touching_pairs(list, radius, box, i);
    work_[i + 1] =
        work_[i] + static_cast<double>(offsets[i + 1] - offsets[i]) + kTouchingWeight * contacts;
  }
  start_.assign(static_cast<std::size_t>(threads) + 1, rows);
  start_[0] = 0;
  for (int b = 1; b < threads; ++b) {
    // The first row at which b / threads of the work is done.
    const double target = work_[rows] * b / threads;
    const auto it = std::lower_bound(work_.begin(), work_.end(), target);
    start_[static_cast<std::size_t>(b)] = static_cast<std::size_t>(it - work_.begin());
  }
  // Each block's reach (one past its last row or its farthest partner), and the farthest reach
  // of the blocks before each.
  const auto partners = list.partners();
  direct_from_.assign(static_cast<std::size_t>(threads), 0);
  std::size_t reach = 0;
  for (std::size_t b = 0; b + 1 < start_.size(); ++b) {
    direct_from_[b] = reach;
    reach = std::max(reach, start_[b + 1]);
    for (std::size_t i = start_[b]; i < start_[b + 1]; ++i) {
      if (offsets[i + 1] > offsets[i]) {  // rows are sorted: the last partner is the farthest
        const auto last = static_cast<std::size_t>(offsets[i + 1] - 1);
        reach = std::max(reach, static_cast<std::size_t>(partners[last]) + 1);
      }
    }
  }
  builds_ = list.builds();
}

}  // namespace segrheo::dem
