#include "segrheo/fv/grid.hpp"

#include <cmath>
#include <stdexcept>

namespace segrheo {

Grid::Grid(Kind kind, int cells, double height, double stretching) : height_(height) {
  if (cells < 2) throw std::invalid_argument("Grid: need at least 2 cells");
  if (!(height > 0.0)) throw std::invalid_argument("Grid: height must be > 0");
  if (kind == Kind::clustered && !(stretching > 0.0))
    throw std::invalid_argument("Grid: stretching must be > 0");
  faces_.resize(static_cast<std::size_t>(cells) + 1);
  for (int j = 0; j <= cells; ++j) {
    const double s = static_cast<double>(j) / cells;
    faces_[j] = kind == Kind::uniform ? height * s
                                      : height * std::tanh(stretching * s) / std::tanh(stretching);
  }
  faces_.front() = 0.0;
  faces_.back() = height;
  centres_.resize(cells);
  widths_.resize(cells);
  for (int i = 0; i < cells; ++i) {
    centres_[i] = 0.5 * (faces_[i] + faces_[i + 1]);
    widths_[i] = faces_[i + 1] - faces_[i];
  }
}

Grid::Kind Grid::parse(const std::string& name) {
  if (name == "uniform") return Kind::uniform;
  if (name == "clustered") return Kind::clustered;
  throw std::invalid_argument("unknown grid '" + name + "'");
}

}  // namespace segrheo
