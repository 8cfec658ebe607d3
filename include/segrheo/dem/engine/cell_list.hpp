// CellList: finds every pair of grains closer than r_i + r_j + skin, each pair once, in O(N).
//
// Two sizes (or a few) are binned on separate grids, one per size class, so that small grains are
// not binned at the large grains' cutoff (a single grid at the L-L cutoff 2 r_L + skin would put
// (2 r_L + skin)^3 / (2 r_S + skin)^3 ~ 6 times as many small grains in each cell, for r = 2).
// A class gathers the radii within a factor kClassRatio of its smallest one; its grid has cells no
// smaller than its own cutoff 2 r_max + skin. A grain of class a looks for partners of class b in
// b's grid, within ceil((r_max,a + r_max,b + skin) / cell size of b) cells along each axis (1 for
// its own class; 2 when a large grain searches the small grains' grid). This is LAMMPS's "neighbor
// multi" idea, with stencils sized per class pair.
//
// Periodic axes: the grid spans [0, L) (positions must be wrapped) and stencils wrap around,
// without visiting a cell twice when the grid is narrower than the stencil. Open axes: the grid
// spans the class's extent at this build, and the stencil is clipped to it.
//
// The half list keeps pair (i, j) in row min(i, j) only, with each row sorted by partner id; pairs
// of two frozen grains are left out (they never interact).
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "segrheo/dem/engine/box.hpp"
#include "segrheo/dem/engine/particle_store.hpp"

namespace segrheo::dem {

class CellList {
 public:
  static constexpr double kClassRatio = 1.2;

  // The half list for the given skin, in two phases, so that threads can share a build
  // (NeighbourList::build and its phases):
  //   bin:  the size classes and their grids (one thread). Throws std::invalid_argument if a
  //         periodic length is below twice the largest pair cutoff (then a grain could touch two
  //         images of another) or a position is not finite;
  //   rows: rows [begin, end) of the list, appended to `partners`, with each row's length and
  //         its number of pairs touching now (delta > 0); const, so threads may fill disjoint
  //         ranges at once.
  void bin(const ParticleStore& particles, const Box& box, double skin);
  void rows(const ParticleStore& particles, const Box& box, double skin, std::size_t begin,
            std::size_t end, std::vector<int>& partners, int* length, int* touching) const;

  [[nodiscard]] int size_classes() const { return static_cast<int>(grids_.size()); }

 private:
  struct Grid {
    double max_radius = 0.0;
    std::array<int, 3> cells{1, 1, 1};
    std::array<double, 3> origin{0.0, 0.0, 0.0};
    std::array<double, 3> size{1.0, 1.0, 1.0};
    std::vector<int> cell_start;  // cells + 1 entries
    std::vector<int> members;     // grain ids, grouped by cell
  };

  void make_classes(const ParticleStore& particles);
  void bin_class(Grid& grid, int class_index, const ParticleStore& particles, const Box& box,
                 double skin);

  std::vector<int> class_of_;  // per grain
  std::vector<Grid> grids_;
  std::vector<int> cell_of_;  // scratch: per grain, its cell in its own class's grid
};

}  // namespace segrheo::dem
