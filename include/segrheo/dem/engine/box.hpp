// Box: the simulation cell. Each axis is either periodic with length L (coordinates wrapped into
// [0, L), pair separations taken to the nearest image) or open (no boundary at all: the free
// surface of a chute is open in y). The chute is periodic in x and z and open in y.
//
// Minimum image by a single shift is exact only while every interacting pair is closer than L/2;
// CellList checks L >= 2 (largest pair cutoff) when it bins, so that one image at most interacts.
#pragma once

#include <array>
#include <span>

#include "segrheo/dem/engine/vec3.hpp"

namespace segrheo::dem {

class Box {
 public:
  // Throws std::invalid_argument unless each periodic length is positive and finite.
  Box(const Vec3& lengths, const std::array<bool, 3>& periodic);
  // The chute: periodic in x (length lx) and z (length lz), open in y.
  static Box chute(double lx, double lz);
  static Box fully_periodic(double lx, double ly, double lz);

  [[nodiscard]] bool periodic(int axis) const { return periodic_[static_cast<unsigned>(axis)]; }
  // The period along a periodic axis (0 for an open one).
  [[nodiscard]] double length(int axis) const { return lengths_[axis]; }

  // The separation a - b brought to its nearest periodic image. Exact for |component| < 1.5 L,
  // which holds between list rebuilds (positions are wrapped at each rebuild and move < skin/2).
  [[nodiscard]] Vec3 minimum_image(Vec3 d) const {
    if (periodic_[0]) d.x = fold(d.x, lengths_.x, half_.x);
    if (periodic_[1]) d.y = fold(d.y, lengths_.y, half_.y);
    if (periodic_[2]) d.z = fold(d.z, lengths_.z, half_.z);
    return d;
  }
  // Brings one position into [0, L) along every periodic axis.
  [[nodiscard]] Vec3 wrap(Vec3 x) const;
  void wrap(std::span<Vec3> positions) const;

 private:
  static double fold(double d, double length, double half) {
    if (d > half) return d - length;
    if (d < -half) return d + length;
    return d;
  }

  Vec3 lengths_, half_;
  std::array<bool, 3> periodic_;
};

}  // namespace segrheo::dem
