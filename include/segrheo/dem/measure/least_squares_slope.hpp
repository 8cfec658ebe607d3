// The least-squares slope of y against x, sum (x - <x>)(y - <y>) / sum (x - <x>)^2, shared by the
// trajectory and diffusivity fits. Throws std::invalid_argument for sizes that differ, fewer than
// two points, or x all equal.
#pragma once

#include <span>

namespace segrheo::dem {

double least_squares_slope(std::span<const double> x, std::span<const double> y);

}  // namespace segrheo::dem
