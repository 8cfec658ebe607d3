// The composition of a mixture as the closures see it: each species' diameter and particle density
// (in units of the smallest species S: d_S and rho_S) and its depth-averaged volume fraction, and
// the mixture quantities the closures take from the local fractions f_n of every species
// (docs/theory.md, "Closures" and "Mixtures of N species"). A binary mixture is the composition
// {S: 1, 1; L: r, R} with fractions {1 - f_T, f_T}; its species 0 is S and species 1 is L even when
// the two diameters are equal (a density difference alone). With three or more species, S is the
// smallest (the first listed of equal ones) and L the largest diameter (the last listed of equal
// ones), as the case's species form reads them.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

namespace segrheo {

struct Constituent {
  double diameter = 1.0;  // d_S
  double density = 1.0;   // rho_S
  double fraction = 0.0;  // depth-averaged volume fraction
};

class Composition {
 public:
  // Equal spheres in equal parts (r = 1, f_T = 0.5): what a closure sees before a case gives more.
  Composition();
  // The species in the order of the case file; at least two, fractions summing to 1 (the case's
  // rules check it; here it is taken as given).
  explicit Composition(std::vector<Constituent> species);
  // S = {1, 1, 1 - f_T}, L = {r, R, f_T}.
  static Composition binary(double size_ratio, double large_fraction, double density_ratio = 1.0);

  [[nodiscard]] std::size_t size() const { return species_.size(); }
  [[nodiscard]] const Constituent& operator[](std::size_t n) const { return species_[n]; }
  [[nodiscard]] std::span<const Constituent> species() const { return species_; }
  [[nodiscard]] std::size_t small() const { return small_; }
  [[nodiscard]] std::size_t large() const { return large_; }
  // r = d_L / d_S and R = rho_L / rho_S of the binary view.
  [[nodiscard]] double size_ratio() const;
  [[nodiscard]] double density_ratio() const;
  // The grain mass rho d^3 of species n, in m_S.
  [[nodiscard]] double mass(std::size_t n) const;

  // Mixture quantities at the local volume fractions f (one per species, summing to 1). Each
  // writes its partial derivatives d/df_n into `gradient` when that is not empty (same size as
  // f); only their differences along sum df_n = 0 matter. Other sizes than the composition's
  // throw std::invalid_argument.
  //   volume-averaged diameter d_mix = sum f_n d_n (the diffusivity's length, Fan et al. 2015)
  [[nodiscard]] double volume_mean_diameter(std::span<const double> f,
                                            std::span<double> gradient = {}) const;
  //   surface-weighted (Sauter) diameter d_mix = 1 / sum (f_n / d_n)
  [[nodiscard]] double sauter_mean_diameter(std::span<const double> f,
                                            std::span<double> gradient = {}) const;
  //   particle density rho_p = sum f_n rho_n (the bulk density is phi rho_p)
  [[nodiscard]] double particle_density(std::span<const double> f) const;

 private:
  void check_sizes(std::span<const double> f, std::span<double> gradient) const;

  std::vector<Constituent> species_;
  std::size_t small_ = 0, large_ = 1;
};

// The local fractions of a binary mixture at large fraction f_L: {1 - f_L, f_L}.
struct BinaryFractions {
  double f[2];
  explicit BinaryFractions(double large_fraction) : f{1.0 - large_fraction, large_fraction} {}
  [[nodiscard]] std::span<const double> view() const { return f; }
};

}  // namespace segrheo
