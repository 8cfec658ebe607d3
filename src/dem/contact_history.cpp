#include "segrheo/dem/contact_history.hpp"

#include <algorithm>
#include <stdexcept>

namespace segrheo::dem {

void ContactHistory::reset(const NeighbourList& list) { shear_.assign(list.pairs(), Vec3{}); }

void ContactHistory::carry_over(const NeighbourList& old_list, const NeighbourList& new_list) {
  if (shear_.size() != old_list.pairs()) {
    throw std::logic_error("ContactHistory: the history does not match the old list");
  }
  scratch_.assign(new_list.pairs(), Vec3{});
  const auto old_offsets = old_list.offsets();
  const auto old_partners = old_list.partners();
  const auto new_offsets = new_list.offsets();
  const auto new_partners = new_list.partners();
  const std::size_t rows = std::min(old_list.rows(), new_list.rows());
  for (std::size_t i = 0; i < rows; ++i) {
    auto a = static_cast<std::size_t>(old_offsets[i]);
    const auto a_end = static_cast<std::size_t>(old_offsets[i + 1]);
    auto b = static_cast<std::size_t>(new_offsets[i]);
    const auto b_end = static_cast<std::size_t>(new_offsets[i + 1]);
    while (a < a_end && b < b_end) {  // merge of two sorted rows
      if (old_partners[a] < new_partners[b]) {
        ++a;
      } else if (new_partners[b] < old_partners[a]) {
        ++b;
      } else {
        scratch_[b++] = shear_[a++];
      }
    }
  }
  shear_.swap(scratch_);
}

Vec3 ContactHistory::shear_of(const NeighbourList& list, int i, int j) const {
  const std::ptrdiff_t k = list.find(i, j);
  return k < 0 ? Vec3{} : shear_[static_cast<std::size_t>(k)];
}

std::size_t ContactHistory::nonzero_entries() const {
  return static_cast<std::size_t>(
      std::count_if(shear_.begin(), shear_.end(), [](const Vec3& s) { return s != Vec3{}; }));
}

void ContactHistory::restore(const NeighbourList& list, std::vector<Vec3> shear) {
  if (shear.size() != list.pairs()) {
    throw std::invalid_argument("ContactHistory: restored history does not match the list");
  }
  shear_ = std::move(shear);
}

}  // namespace segrheo::dem
