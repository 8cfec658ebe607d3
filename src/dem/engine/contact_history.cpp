#include "segrheo/dem/engine/contact_history.hpp"

#include <algorithm>
#include <stdexcept>

namespace segrheo::dem {

void ContactHistory::reset(const NeighbourList& list) { shear_.assign(list.pairs(), Vec3{}); }

void ContactHistory::carry_over(const NeighbourList& old_list, const NeighbourList& new_list) {
  begin_carry_over(old_list, new_list);
  carry_over_rows(old_list, new_list, 0, new_list.rows());
  end_carry_over();
}

void ContactHistory::begin_carry_over(const NeighbourList& old_list,
                                      const NeighbourList& new_list) {
  if (shear_.size() != old_list.pairs()) {
    throw std::logic_error("ContactHistory: the history does not match the old list");
  }
  scratch_.resize(new_list.pairs());  // carry_over_rows zeroes its rows
}

void ContactHistory::carry_over_rows(const NeighbourList& old_list, const NeighbourList& new_list,
                                     std::size_t begin, std::size_t end) {
  const auto old_offsets = old_list.offsets();
  const auto old_partners = old_list.partners();
  const auto new_offsets = new_list.offsets();
  const auto new_partners = new_list.partners();
  const std::size_t new_end = std::min(end, new_list.rows());
  if (begin >= new_end) return;
  std::fill(scratch_.begin() + new_offsets[begin], scratch_.begin() + new_offsets[new_end], Vec3{});
  const std::size_t merge_end = std::min(new_end, old_list.rows());
  for (std::size_t i = begin; i < merge_end; ++i) {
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
}

Vec3 ContactHistory::shear_of(const NeighbourList& list, int i, int j) const {
  const std::ptrdiff_t k = list.find(i, j);
  if (k < 0) return Vec3{};
  const Vec3 s = shear_[static_cast<std::size_t>(k)];
  return i < j ? s : -s;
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
