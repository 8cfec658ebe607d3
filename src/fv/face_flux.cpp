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

// Acceptor factors enter the face velocity floored at 0 and softened below kSoftening,
// q -> q^2 / (q + kSoftening): a cell that IDA's tolerance puts a hair above f = 1 accepts nothing,
// and the factor is C^1 at q = 0, so that a top cell whose 1 - f is below the tolerance does not
// make the Newton iteration chatter. It changes f only where 1 - f < kSoftening. (Letting the
// factor go negative instead is unstable: it reverses the flux on both faces of the cell.)
constexpr double kSoftening = 1e-6;

double soft_acceptor(double q) {
  q = std::max(q, 0.0);
  return q * q / (q + kSoftening);
}

// Logarithmic mean (p - q) / ln(p / q): the exact mean of an exponential profile, between the
// geometric and arithmetic means, and 0 when either factor is 0.
double log_mean(double p, double q) {
  if (p <= 0.0 || q <= 0.0) return 0.0;
  const double e = (p - q) / (p + q);
  if (std::abs(e) < 1e-4) return 0.5 * (p + q) * (1.0 - e * e / 3.0);  // series, no cancellation
  return (p - q) / std::log(p / q);
}

double harmonic_mean(double p, double q) {
  const double s = p + q;
  return s > 0.0 ? 2.0 * p * q / s : 0.0;
}

// SG flux J = (D/dy)[B(-Pe) a - B(Pe) b] for face velocity v, using B(-x) = B(x) + x.
double scharfetter_gummel(double a, double b, double v, const FaceState& face) {
  if (!(face.diffusivity > 0.0)) return v > 0.0 ? v * a : v * b;  // no shear: pure advection
  const double pe = v * face.dy / face.diffusivity;
  const double bp = bernoulli(pe);
  return face.diffusivity / face.dy * ((bp + pe) * a - bp * b);
}

template <double (*Mean)(double, double)>
class ScharfetterGummel final : public FaceFluxScheme {
 public:
  explicit ScharfetterGummel(std::string name) : name_(std::move(name)) {}
  [[nodiscard]] std::string name() const override { return name_; }
  [[nodiscard]] double flux(double a, double b, const FaceState& face,
                            const SegregationFlux& segregation) const override {
    const double v = face.speed * segregation.mobility(0.5 * (a + b)).donor.value *
                     Mean(soft_acceptor(segregation.mobility(a).acceptor.value),
                          soft_acceptor(segregation.mobility(b).acceptor.value));
    return scharfetter_gummel(a, b, v, face);
  }

 private:
  std::string name_;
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
  static const std::vector<std::string> names{"sg_logmean", "sg_harmonic", "upwind", "central"};
  return names;
}

std::unique_ptr<FaceFluxScheme> make_face_flux_scheme(const std::string& name) {
  if (name == "sg_logmean") return std::make_unique<ScharfetterGummel<log_mean>>(name);
  if (name == "sg_harmonic") return std::make_unique<ScharfetterGummel<harmonic_mean>>(name);
  if (name == "upwind") return std::make_unique<DonorAcceptorUpwind>();
  if (name == "central") return std::make_unique<Central>();
  throw std::invalid_argument("unknown face-flux scheme '" + name + "'");
}

}  // namespace segrheo
