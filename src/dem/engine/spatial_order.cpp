#include "segrheo/dem/engine/spatial_order.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <stdexcept>
#include <string>
#include <tuple>

namespace segrheo::dem {

std::vector<std::size_t> spatial_order(const ParticleStore& particles, double bin) {
  if (!(bin > 0.0) || !std::isfinite(bin)) {
    throw std::invalid_argument("spatial_order: bin = " + std::to_string(bin) +
                                ". Violated constraint: bin > 0");
  }
  const auto position = particles.position();
  const std::size_t n = particles.size();
  using Key = std::tuple<std::int64_t, std::int64_t, std::int64_t>;
  std::vector<Key> key(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 x = position[i];
    if (!std::isfinite(x.x + x.y + x.z)) {
      throw std::invalid_argument("spatial_order: position of particle " +
                                  std::to_string(particles.id()[i]) + " is not finite");
    }
    const auto cell = [bin](double v) { return static_cast<std::int64_t>(std::floor(v / bin)); };
    key[i] = {cell(x.y), cell(x.z), cell(x.x)};
  }
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&key](std::size_t a, std::size_t b) { return key[a] < key[b]; });
  return order;
}

void renumber(NeighbourList& list, ContactHistory& history, std::span<const std::size_t> order) {
  const std::size_t n = list.rows();
  if (order.size() != n || history.shear().size() != list.pairs()) {
    throw std::logic_error("renumber: the order, the list and the history do not match");
  }
  std::vector<int> new_index(n);
  for (std::size_t k = 0; k < n; ++k) new_index[order[k]] = static_cast<int>(k);
  struct Entry {
    int row, partner;
    Vec3 shear;
  };
  const auto offsets = list.offsets();
  const auto partners = list.partners();
  const auto shear = history.shear();
  std::vector<Entry> entries;
  entries.reserve(list.pairs());
  for (std::size_t i = 0; i < n; ++i) {
    for (auto k = static_cast<std::size_t>(offsets[i]);
         k < static_cast<std::size_t>(offsets[i + 1]); ++k) {
      const int a = new_index[i];
      const int b = new_index[static_cast<std::size_t>(partners[k])];
      // s is the shear of the row's grain relative to its partner (HH3 of hooke_history.hpp):
      // when the two swap roles, it changes sign.
      entries.push_back({std::min(a, b), std::max(a, b), a < b ? shear[k] : -shear[k]});
    }
  }
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
    return a.row != b.row ? a.row < b.row : a.partner < b.partner;
  });
  std::vector<int> new_offsets(n + 1, 0), new_partners(entries.size());
  std::vector<Vec3> new_shear(entries.size());
  for (std::size_t e = 0; e < entries.size(); ++e) {
    ++new_offsets[static_cast<std::size_t>(entries[e].row) + 1];
    new_partners[e] = entries[e].partner;
    new_shear[e] = entries[e].shear;
  }
  for (std::size_t i = 0; i < n; ++i) new_offsets[i + 1] += new_offsets[i];
  const auto reference = list.reference_positions();
  std::vector<Vec3> new_reference(n);
  for (std::size_t k = 0; k < n; ++k) new_reference[k] = reference[order[k]];
  list.restore(std::move(new_offsets), std::move(new_partners), std::move(new_reference),
               list.builds());
  history.restore(list, std::move(new_shear));
}

}  // namespace segrheo::dem
