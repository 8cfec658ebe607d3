#include "segrheo/fv/face_flux.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace segrheo {

double bernoulli(double x) {
  if (std::abs(x) < 1e-10) return 1.0 - 0.5 * x;
  return x / std::expm1(x);  // expm1 -> inf for large x gives 0; -> -1 for very negative x
}

namespace {

// Harmonic mean of two acceptor factors, each floored at 0. In exact arithmetic f never exceeds
// 1 (the flux into a pure-large cell is diffusive, outwards); where IDA's tolerance puts a cell a
// hair above 1, it accepts nothing. (Letting the mean go negative instead is unstable: it reverses
// the flux on both faces of the cell.)
double harmonic_mean(double p, double q) {
  p = std::max(p, 0.0);
  q = std::max(q, 0.0);
  const double s = p + q;
  return s > 0.0 ? 2.0 * p * q / s : 0.0;
}

class ScharfetterGummelHarmonic final : public FaceFluxScheme {
 public:
  [[nodiscard]] std::string name() const override { return "sg_harmonic"; }
  [[nodiscard]] double flux(double a, double b, const FaceState& face,
                            const SegregationFlux& segregation) const override {
    const double m = 0.5 * (a + b);
    const double v = face.speed * segregation.mobility(m).donor.value *
                     harmonic_mean(segregation.mobility(a).acceptor.value,
                                   segregation.mobility(b).acceptor.value);
    if (!(face.diffusivity > 0.0)) return v > 0.0 ? v * a : v * b;  // no shear: pure advection
    const double pe = v * face.dy / face.diffusivity;
    return face.diffusivity / face.dy * (bernoulli(-pe) * a - bernoulli(pe) * b);
  }
};

class DonorAcceptorUpwind final : public FaceFluxScheme {
 public:
  [[nodiscard]] std::string name() const override { return "upwind"; }
  [[nodiscard]] double flux(double a, double b, const FaceState& face,
                            const SegregationFlux& segregation) const override {
    const bool up = face.speed >= 0.0;
    const double donor = up ? a : b;
    const double receiver = up ? b : a;
    const double advective = face.speed * segregation.mobility(donor).donor.value * donor *
                             segregation.mobility(receiver).acceptor.value;
    return advective - face.diffusivity * (b - a) / face.dy;
  }
};

class Central final : public FaceFluxScheme {
 public:
  [[nodiscard]] std::string name() const override { return "central"; }
  [[nodiscard]] double flux(double a, double b, const FaceState& face,
                            const SegregationFlux& segregation) const override {
    const double m = 0.5 * (a + b);
    const MobilityFactors mob = segregation.mobility(m);
    return face.speed * mob.donor.value * mob.acceptor.value * m -
           face.diffusivity * (b - a) / face.dy;
  }
};

}  // namespace

const std::vector<std::string>& face_flux_scheme_names() {
  static const std::vector<std::string> names{"sg_harmonic", "upwind", "central"};
  return names;
}

std::unique_ptr<FaceFluxScheme> make_face_flux_scheme(const std::string& name) {
  if (name == "sg_harmonic") return std::make_unique<ScharfetterGummelHarmonic>();
  if (name == "upwind") return std::make_unique<DonorAcceptorUpwind>();
  if (name == "central") return std::make_unique<Central>();
  throw std::invalid_argument("unknown face-flux scheme '" + name + "'");
}

}  // namespace segrheo
