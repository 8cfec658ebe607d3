#include "segrheo/dem/engine/force_blocks.hpp"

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
  // reach_[i]: one past the farthest grain rows 0 .. i-1 touch (a row, or its last partner:
  // rows are sorted), so that any split's direct_from is a look-up.
  const auto partners = list.partners();
  reach_.assign(rows + 1, 0);
  for (std::size_t i = 0; i < rows; ++i) {
    std::size_t reach = std::max(reach_[i], i + 1);
    if (offsets[i + 1] > offsets[i]) {
      const auto last = static_cast<std::size_t>(offsets[i + 1] - 1);
      reach = std::max(reach, static_cast<std::size_t>(partners[last]) + 1);
    }
    reach_[i + 1] = reach;
  }
  const std::vector<double> equal(static_cast<std::size_t>(threads), 1.0);
  split(equal);
  builds_ = list.builds();
}

void ForceBlocks::split(std::span<const double> speeds) {
  const std::size_t rows = work_.size() - 1;
  const std::size_t threads = speeds.size();
  double total_speed = 0.0;
  for (const double v : speeds) total_speed += v;
  start_.assign(threads + 1, rows);
  start_[0] = 0;
  double before = 0.0;
  for (std::size_t b = 1; b < threads; ++b) {
    // The first row at which block b's share of the work begins.
    before += speeds[b - 1];
    const double target = work_[rows] * before / total_speed;
    const auto it = std::lower_bound(work_.begin(), work_.end(), target);
    start_[b] = std::max(start_[b - 1], static_cast<std::size_t>(it - work_.begin()));
  }
  direct_from_.resize(threads);
  for (std::size_t b = 0; b < threads; ++b) direct_from_[b] = reach_[start_[b]];
}

}  // namespace segrheo::dem
