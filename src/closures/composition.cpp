#include "segrheo/closures/composition.hpp"

#include <stdexcept>
#include <string>
#include <utility>

namespace segrheo {

Composition::Composition() : Composition(binary(1.0, 0.5)) {}

Composition::Composition(std::vector<Constituent> species) : species_(std::move(species)) {
  if (species_.size() == 2) return;  // S and L in the given order (binary mixtures keep it)
  // As the case's species form reads them: S the first of the smallest, L the last of the
  // largest.
  large_ = 0;
  for (std::size_t n = 1; n < species_.size(); ++n) {
    if (species_[n].diameter < species_[small_].diameter) small_ = n;
    if (species_[n].diameter >= species_[large_].diameter) large_ = n;
  }
  if (large_ == small_) large_ = small_ == 0 ? 1 : 0;
}

Composition Composition::binary(double size_ratio, double large_fraction, double density_ratio) {
  return Composition(
      {{1.0, 1.0, 1.0 - large_fraction}, {size_ratio, density_ratio, large_fraction}});
}

// A closure built for N species and called with another number of fractions (the binary forms on
// a ternary, say) would read past them: refused, whichever call it came through.
void Composition::check_sizes(std::span<const double> f, std::span<double> gradient) const {
  if (f.size() != species_.size() || (!gradient.empty() && gradient.size() != species_.size()))
    throw std::invalid_argument("a mixture of " + std::to_string(species_.size()) +
                                " species called with " + std::to_string(f.size()) +
                                " fractions (the binary forms take two species only)");
}

double Composition::size_ratio() const {
  return species_[large_].diameter / species_[small_].diameter;
}

double Composition::density_ratio() const {
  return species_[large_].density / species_[small_].density;
}

double Composition::mass(std::size_t n) const {
  const Constituent& s = species_[n];
  return s.density * s.diameter * s.diameter * s.diameter;
}

// Written about species 0, d_0 + sum_n (d_n - d_0) f_n (equal to sum f_n d_n where the fractions
// sum to 1), so that a binary mixture gives 1 + (r - 1) f_L to the bit.
double Composition::volume_mean_diameter(std::span<const double> f,
                                         std::span<double> gradient) const {
  check_sizes(f, gradient);
  const double d0 = species_[0].diameter;
  double d = d0;
  for (std::size_t n = 1; n < species_.size(); ++n) d += (species_[n].diameter - d0) * f[n];
  if (!gradient.empty()) {
    gradient[0] = 0.0;
    for (std::size_t n = 1; n < species_.size(); ++n) gradient[n] = species_[n].diameter - d0;
  }
  return d;
}

double Composition::sauter_mean_diameter(std::span<const double> f,
                                         std::span<double> gradient) const {
  check_sizes(f, gradient);
  double inverse = 0.0;  // 1 / d_mix
  for (std::size_t n = 0; n < species_.size(); ++n) inverse += f[n] / species_[n].diameter;
  if (!gradient.empty()) {
    for (std::size_t n = 0; n < species_.size(); ++n)
      gradient[n] = -1.0 / (species_[n].diameter * inverse * inverse);
  }
  return 1.0 / inverse;
}

double Composition::particle_density(std::span<const double> f) const {
  check_sizes(f, {});
  double rho = 0.0;
  for (std::size_t n = 0; n < species_.size(); ++n) rho += f[n] * species_[n].density;
  return rho;
}

}  // namespace segrheo
