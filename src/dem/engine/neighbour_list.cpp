#include "segrheo/dem/engine/neighbour_list.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace segrheo::dem {

NeighbourList::NeighbourList(double skin) : skin_(skin) {
  if (!(skin > 0.0) || !std::isfinite(skin)) {
    throw std::invalid_argument("NeighbourList: skin = " + std::to_string(skin) +
                                ". Violated constraint: skin > 0");
  }
}

void NeighbourList::build(const ParticleStore& particles, const Box& box, CellList& cells,
                          const NeighbourList* previous) {
  begin_build(particles, box, cells, previous);
  scratch_.clear();
  build_rows(particles, box, cells, 0, particles.size(), scratch_);
  count_rows();
  copy_rows(0, scratch_);
}

void NeighbourList::begin_build(const ParticleStore& particles, const Box& box, CellList& cells,
                                const NeighbourList* previous) {
  cells.bin(particles, box, skin_);
  const std::size_t n = particles.size();
  offsets_.assign(n + 1, 0);
  touching_.assign(n, 0);
  reference_.assign(particles.position().begin(), particles.position().end());
  builds_ = (previous != nullptr ? previous->builds_ : builds_) + 1;
}

void NeighbourList::build_rows(const ParticleStore& particles, const Box& box,
                               const CellList& cells, std::size_t begin, std::size_t end,
                               std::vector<int>& scratch) {
  scratch.clear();
  cells.rows(particles, box, skin_, begin, end, scratch, offsets_.data() + begin + 1,
             touching_.data() + begin);
}

void NeighbourList::count_rows() {
  for (std::size_t i = 0; i + 1 < offsets_.size(); ++i) offsets_[i + 1] += offsets_[i];
  partners_.resize(static_cast<std::size_t>(offsets_.back()));
}

void NeighbourList::copy_rows(std::size_t begin, const std::vector<int>& scratch) {
  // scratch holds the rows from `begin` on as build_rows left them, counted by count_rows.
  std::copy(scratch.begin(), scratch.end(), partners_.begin() + offsets_[begin]);
}

bool NeighbourList::needs_rebuild(std::span<const Vec3> positions, std::size_t begin,
                                  std::size_t end) const {
  if (positions.size() != reference_.size()) return true;
  const double limit2 = rebuild_distance2();
  for (std::size_t i = begin; i < end; ++i) {
    // Written as !(d2 <= limit) so that a NaN position also triggers the rebuild.
    if (!(norm2(positions[i] - reference_[i]) <= limit2)) return true;
  }
  return false;
}

std::ptrdiff_t NeighbourList::find(int i, int j) const {
  if (i > j) std::swap(i, j);
  if (i < 0 || static_cast<std::size_t>(i) >= rows()) return -1;
  const auto row = static_cast<std::size_t>(i);
  const auto begin = partners_.begin() + offsets_[row];
  const auto end = partners_.begin() + offsets_[row + 1];
  const auto it = std::lower_bound(begin, end, j);
  return (it != end && *it == j) ? it - partners_.begin() : -1;
}

void NeighbourList::restore(std::vector<int> offsets, std::vector<int> partners,
                            std::vector<Vec3> reference, std::int64_t builds) {
  const auto fail = [](const std::string& what) {
    throw std::invalid_argument("NeighbourList: restored list is invalid: " + what);
  };
  if (offsets.size() != reference.size() + 1) fail("offsets do not match the number of grains");
  if (offsets.front() != 0 || static_cast<std::size_t>(offsets.back()) != partners.size()) {
    fail("offsets do not span the partners");
  }
  const int n = static_cast<int>(reference.size());
  for (std::size_t i = 0; i + 1 < offsets.size(); ++i) {
    if (offsets[i + 1] < offsets[i]) fail("offsets decrease");
    for (int k = offsets[i]; k < offsets[i + 1]; ++k) {
      const int j = partners[static_cast<std::size_t>(k)];
      if (j <= static_cast<int>(i) || j >= n) fail("partner out of range");
      if (k > offsets[i] && j <= partners[static_cast<std::size_t>(k) - 1]) fail("row not sorted");
    }
  }
  offsets_ = std::move(offsets);
  partners_ = std::move(partners);
  reference_ = std::move(reference);
  touching_.clear();  // not saved: ForceBlocks recounts it from the reference positions
  builds_ = builds;
}

}  // namespace segrheo::dem
