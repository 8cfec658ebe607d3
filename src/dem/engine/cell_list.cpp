#include "segrheo/dem/engine/cell_list.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace segrheo::dem {
namespace {

// Cell coordinate along one axis; periodic coordinates are clamped against rounding at x ~ L.
int cell_coordinate(double x, double origin, double size, int cells, bool periodic) {
  const int c = static_cast<int>(std::floor((x - origin) / size));
  if (periodic) return std::clamp(c, 0, cells - 1);
  return c;
}

// The cells within `reach` of coordinate c along one axis, each once.
void axis_stencil(int c, int reach, int cells, bool periodic, std::vector<int>& out) {
  out.clear();
  if (periodic) {
    if (2 * reach + 1 >= cells) {
      for (int k = 0; k < cells; ++k) out.push_back(k);
    } else {
      for (int o = -reach; o <= reach; ++o) out.push_back(((c + o) % cells + cells) % cells);
    }
  } else {
    const int lo = std::max(0, c - reach);
    const int hi = std::min(cells - 1, c + reach);
    for (int k = lo; k <= hi; ++k) out.push_back(k);
  }
}

}  // namespace

void CellList::make_classes(const ParticleStore& particles) {
  std::vector<double> radii(particles.radius().begin(), particles.radius().end());
  std::sort(radii.begin(), radii.end());
  radii.erase(std::unique(radii.begin(), radii.end()), radii.end());
  // Greedy grouping: a class starts at its smallest radius and takes radii up to kClassRatio times
  // it, so that within a class the cutoff varies by at most that factor.
  std::vector<double> class_start, class_max;
  for (double r : radii) {
    if (class_start.empty() || r > kClassRatio * class_start.back()) {
      class_start.push_back(r);
      class_max.push_back(r);
    } else {
      class_max.back() = r;
    }
  }
  grids_.resize(class_start.size());
  for (std::size_t c = 0; c < grids_.size(); ++c) grids_[c].max_radius = class_max[c];
  class_of_.resize(particles.size());
  const auto radius = particles.radius();
  for (std::size_t i = 0; i < particles.size(); ++i) {
    const auto it = std::upper_bound(class_start.begin(), class_start.end(), radius[i]);
    class_of_[i] = static_cast<int>(it - class_start.begin()) - 1;
  }
}

void CellList::bin_class(Grid& grid, int class_index, const ParticleStore& particles,
                         const Box& box, double skin) {
  const auto position = particles.position();
  const std::size_t n = particles.size();
  const double cutoff = 2.0 * grid.max_radius + skin;
  int members = 0;
  std::array<double, 3> lo{0.0, 0.0, 0.0}, hi{0.0, 0.0, 0.0};
  bool first = true;
  for (std::size_t i = 0; i < n; ++i) {
    if (class_of_[i] != class_index) continue;
    ++members;
    for (int a = 0; a < 3; ++a) {
      const double x = position[i][a];
      if (!std::isfinite(x)) {
        throw std::invalid_argument("CellList: position of particle " + std::to_string(i) +
                                    " is not finite");
      }
      if (box.periodic(a) && (x < 0.0 || x >= box.length(a))) {
        throw std::invalid_argument("CellList: particle " + std::to_string(i) +
                                    " is outside the periodic box (positions must be wrapped)");
      }
      const auto ua = static_cast<std::size_t>(a);
      if (first || x < lo[ua]) lo[ua] = x;
      if (first || x > hi[ua]) hi[ua] = x;
    }
    first = false;
  }
  for (int a = 0; a < 3; ++a) {
    const auto ua = static_cast<std::size_t>(a);
    if (box.periodic(a)) {
      const double length = box.length(a);
      grid.cells[ua] = std::max(1, static_cast<int>(std::floor(length / cutoff)));
      grid.size[ua] = length / grid.cells[ua];
      grid.origin[ua] = 0.0;
    } else {
      // The open axis spans the class's extent; never more cells than members, so that a grain
      // thrown far away cannot make the grid huge.
      const double extent = hi[ua] - lo[ua];
      const double wanted = std::floor(extent / cutoff) + 1.0;
      const int cells =
          static_cast<int>(std::min(wanted, static_cast<double>(std::max(members, 1))));
      grid.cells[ua] = std::max(cells, 1);
      grid.size[ua] = grid.cells[ua] > 1 ? std::max(cutoff, extent / (grid.cells[ua] - 1)) : cutoff;
      grid.origin[ua] = lo[ua];
    }
  }
  const int total = grid.cells[0] * grid.cells[1] * grid.cells[2];
  grid.cell_start.assign(static_cast<std::size_t>(total) + 1, 0);
  grid.members.resize(static_cast<std::size_t>(members));
  // Counting sort of the members by cell.
  for (std::size_t i = 0; i < n; ++i) {
    if (class_of_[i] != class_index) continue;
    int cell = 0;
    for (int a = 0; a < 3; ++a) {
      const auto ua = static_cast<std::size_t>(a);
      int c = cell_coordinate(position[i][a], grid.origin[ua], grid.size[ua], grid.cells[ua],
                              box.periodic(a));
      c = std::clamp(c, 0, grid.cells[ua] - 1);  // the open axis's top grain sits at the edge
      cell = cell * grid.cells[ua] + c;
    }
    cell_of_[i] = cell;
    ++grid.cell_start[static_cast<std::size_t>(cell) + 1];
  }
  for (int c = 0; c < total; ++c) {
    grid.cell_start[static_cast<std::size_t>(c) + 1] +=
        grid.cell_start[static_cast<std::size_t>(c)];
  }
  std::vector<int> fill(grid.cell_start.begin(), grid.cell_start.end() - 1);
  for (std::size_t i = 0; i < n; ++i) {
    if (class_of_[i] != class_index) continue;
    const auto slot = static_cast<std::size_t>(fill[static_cast<std::size_t>(cell_of_[i])]++);
    grid.members[slot] = static_cast<int>(i);
  }
}

void CellList::bin(const ParticleStore& particles, const Box& box, double skin) {
  if (!(skin >= 0.0) || !std::isfinite(skin)) {
    throw std::invalid_argument("CellList: skin = " + std::to_string(skin) +
                                ". Violated constraint: skin >= 0");
  }
  const std::size_t n = particles.size();
  if (n == 0) return;
  const double largest_cutoff = 2.0 * particles.max_radius() + skin;
  for (int a = 0; a < 3; ++a) {
    if (box.periodic(a) && box.length(a) < 2.0 * largest_cutoff) {
      throw std::invalid_argument("CellList: periodic length[" + std::to_string(a) +
                                  "] = " + std::to_string(box.length(a)) +
                                  ". Violated constraint: length >= 2 (2 r_max + skin) = " +
                                  std::to_string(2.0 * largest_cutoff));
    }
  }
  make_classes(particles);
  cell_of_.assign(n, 0);
  for (std::size_t c = 0; c < grids_.size(); ++c) {
    bin_class(grids_[c], static_cast<int>(c), particles, box, skin);
  }
}

void CellList::rows(const ParticleStore& particles, const Box& box, double skin, std::size_t begin,
                    std::size_t end, std::vector<int>& partners, int* length, int* touching) const {
  const auto position = particles.position();
  const auto radius = particles.radius();
  const auto frozen = particles.frozen();
  std::array<std::vector<int>, 3> stencil;  // cell indices along each axis
  for (std::size_t i = begin; i < end; ++i) {
    const Vec3 xi = position[i];
    const double ri = radius[i];
    const double class_radius = grids_[static_cast<std::size_t>(class_of_[i])].max_radius;
    const std::size_t row_start = partners.size();
    int row_touching = 0;
    for (const Grid& grid : grids_) {
      const double cutoff = class_radius + grid.max_radius + skin;
      for (int a = 0; a < 3; ++a) {
        const auto ua = static_cast<std::size_t>(a);
        const int c =
            cell_coordinate(xi[a], grid.origin[ua], grid.size[ua], grid.cells[ua], box.periodic(a));
        const int reach = static_cast<int>(std::ceil(cutoff / grid.size[ua]));
        axis_stencil(c, reach, grid.cells[ua], box.periodic(a), stencil[ua]);
      }
      for (int cx : stencil[0]) {
        for (int cy : stencil[1]) {
          const int base = (cx * grid.cells[1] + cy) * grid.cells[2];
          for (int cz : stencil[2]) {
            const auto cell = static_cast<std::size_t>(base) + static_cast<std::size_t>(cz);
            const auto cell_begin = static_cast<std::size_t>(grid.cell_start[cell]);
            const auto cell_end = static_cast<std::size_t>(grid.cell_start[cell + 1]);
            for (std::size_t k = cell_begin; k < cell_end; ++k) {
              const int j = grid.members[k];
              const auto uj = static_cast<std::size_t>(j);
              if (uj <= i || (frozen[i] != 0 && frozen[uj] != 0)) continue;
              const double d2 = norm2(box.minimum_image(xi - position[uj]));
              const double contact = ri + radius[uj];
              const double reach2 = contact + skin;
              if (d2 < reach2 * reach2) {
                partners.push_back(j);
                row_touching += d2 < contact * contact ? 1 : 0;
              }
            }
          }
        }
      }
    }
    std::sort(partners.begin() + static_cast<std::ptrdiff_t>(row_start), partners.end());
    length[i - begin] = static_cast<int>(partners.size() - row_start);
    touching[i - begin] = row_touching;
  }
}

}  // namespace segrheo::dem
