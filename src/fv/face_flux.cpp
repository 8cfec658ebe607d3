#include "segrheo/fv/face_flux.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "segrheo/fv/pair_exchange_flux.hpp"

namespace segrheo {

double bernoulli(double x) {
  if (std::abs(x) < 1e-10) return 1.0 - 0.5 * x;
  return x / std::expm1(x);  // expm1 -> inf for large x gives 0; -> -1 for very negative x
}

double bernoulli_derivative(double x) { return bernoulli_with_derivative(x).derivative; }

ValueDerivative bernoulli_with_derivative(double x) {
  // B' = (1 - B e^x) / (e^x - 1): one expm1 and one division. Near 0 the series
  // B = 1 - x/2 + x^2/12 - x^4/720, B' = -1/2 + x/6 - x^3/180 (next terms below 1e-18 there).
  if (std::abs(x) < 1e-3) {
    const double x2 = x * x;
    return {1.0 - 0.5 * x + x2 / 12.0 - x2 * x2 / 720.0, -0.5 + x / 6.0 - x * x2 / 180.0};
  }
  const double em = std::expm1(x);
  if (std::isinf(em)) return {0.0, 0.0};  // x > ~709: B and B' below any double
  const double inverse = 1.0 / em;
  const double b = x * inverse;
  return {b, (1.0 - b * (em + 1.0)) * inverse};
}

void FaceFluxScheme::fluxes(std::span<const double> f, std::span<const FaceState> faces,
                            const SegregationFlux& segregation, std::span<double> out) const {
  for (std::size_t k = 1; k < f.size(); ++k) out[k] = flux(f[k - 1], f[k], faces[k], segregation);
}

void FaceFluxScheme::flux_sensitivities(std::span<const double> f, std::span<const FaceState> faces,
                                        const SegregationFlux& segregation,
                                        std::span<FluxSensitivity> out) const {
  for (std::size_t k = 1; k < f.size(); ++k)
    out[k] = flux_sensitivity(f[k - 1], f[k], faces[k], segregation);
}

namespace {

// Acceptor factors enter the face velocity floored at 0 and softened below `softening` (the
// time-stepping default kAcceptorSoftening, 1e-6), q -> q^2 / (q + softening): a cell that IDA's
// tolerance puts a hair above f = 1 accepts nothing,
// and the factor is C^1 at q = 0, so that a top cell whose 1 - f is below the tolerance does not
// make the Newton iteration chatter. It changes f only where 1 - f < softening. (Letting the
// factor go negative instead is unstable: it reverses the flux on both faces of the cell.)
double soft_acceptor(double q, double softening) {
  if (q <= 0.0) return 0.0;
  return q * q / (q + softening);
}

double soft_acceptor_derivative(double q, double softening) {
  if (q <= 0.0) return 0.0;
  const double s = q + softening;
  return q * (q + 2.0 * softening) / (s * s);
}

// A two-point mean and its partial derivatives in p and q.
struct MeanSensitivity {
  double value, p, q;
};

// Logarithmic mean (p - q) / ln(p / q): the exact mean of an exponential profile, between the
// geometric and arithmetic means, and 0 when either factor is 0.
// In both, the series in e = (p - q)/(p + q) for |e| < 1e-4 (tested without a division).
double log_mean(double p, double q) {
  if (p <= 0.0 || q <= 0.0) return 0.0;
  if (std::abs(p - q) < 1e-4 * (p + q)) {  // series, no cancellation
    const double e = (p - q) / (p + q);
    return 0.5 * (p + q) * (1.0 - e * e / 3.0);
  }
  return (p - q) / std::log(p / q);
}

MeanSensitivity log_mean_sensitivity(double p, double q) {
  if (p <= 0.0 || q <= 0.0) return {0.0, 0.0, 0.0};
  if (std::abs(p - q) < 1e-4 * (p + q)) {  // L and dL/dp = 1/2 - e/3 + e^2/6 (q: e -> -e)
    const double e = (p - q) / (p + q);
    return {0.5 * (p + q) * (1.0 - e * e / 3.0), 0.5 - e / 3.0 + e * e / 6.0,
            0.5 + e / 3.0 + e * e / 6.0};
  }
  const double k = 1.0 / std::log(p / q);
  const double l = (p - q) * k;
  return {l, k * (1.0 - l / p), -k * (1.0 - l / q)};
}

double harmonic_mean(double p, double q) {
  const double s = p + q;
  return s > 0.0 ? 2.0 * p * q / s : 0.0;
}

MeanSensitivity harmonic_mean_sensitivity(double p, double q) {
  const double s = p + q;
  if (!(s > 0.0)) return {0.0, 0.0, 0.0};
  return {2.0 * p * q / s, 2.0 * q * q / (s * s), 2.0 * p * p / (s * s)};
}

// SG flux J = (D/dy)[B(-Pe) a - B(Pe) b] for face velocity v, using B(-x) = B(x) + x.
double scharfetter_gummel(double a, double b, double v, const FaceState& face) {
  if (!(face.diffusivity > 0.0)) return v > 0.0 ? v * a : v * b;  // no shear: pure advection
  const double pe = v * face.dy / face.diffusivity;
  const double bp = bernoulli(pe);
  return face.diffusivity / face.dy * ((bp + pe) * a - bp * b);
}

// The SG flux and its derivatives in a, b (at fixed v and D), v and D.
FluxSensitivity scharfetter_gummel_sensitivity(double a, double b, double v,
                                               const FaceState& face) {
  FluxSensitivity s;
  if (!(face.diffusivity > 0.0)) {
    s.flux = v > 0.0 ? v * a : v * b;
    s.a = v > 0.0 ? v : 0.0;
    s.b = v > 0.0 ? 0.0 : v;
    s.speed = v > 0.0 ? a : b;  // d/dv; the caller multiplies by dv/d speed
    return s;
  }
  const double inverse_d = 1.0 / face.diffusivity;
  const double k = face.diffusivity / face.dy;
  const double pe = v * face.dy * inverse_d;
  const auto [bp, dbp] = bernoulli_with_derivative(pe);
  s.flux = k * ((bp + pe) * a - bp * b);
  s.a = k * (bp + pe);
  s.b = -k * bp;
  s.speed = (dbp + 1.0) * a - dbp * b;                 // dJ/dv
  s.diffusivity = (s.flux - v * s.speed) * inverse_d;  // pe / dy = v / D
  return s;
}

// A cell's softened acceptor factor and its derivative in f: the SG schemes' per-cell part.
struct SoftAcceptor {
  double value, derivative;
};

SoftAcceptor soft_acceptor_of(double f, const SegregationFlux& segregation, double softening) {
  const ValueDerivative acceptor = segregation.mobility(f).acceptor;
  return {soft_acceptor(acceptor.value, softening),
          soft_acceptor_derivative(acceptor.value, softening) * acceptor.derivative};
}

template <double (*Mean)(double, double), MeanSensitivity (*MeanDerivatives)(double, double)>
class ScharfetterGummel final : public FaceFluxScheme {
 public:
  ScharfetterGummel(std::string name, double softening)
      : name_(std::move(name)), softening_(softening) {}
  [[nodiscard]] std::string name() const override { return name_; }
  [[nodiscard]] double flux(double a, double b, const FaceState& face,
                            const SegregationFlux& segregation) const override {
    return flux_from(a, b, soft_acceptor_of(a, segregation, softening_).value,
                     soft_acceptor_of(b, segregation, softening_).value, face, segregation);
  }
  [[nodiscard]] FluxSensitivity flux_sensitivity(
      double a, double b, const FaceState& face,
      const SegregationFlux& segregation) const override {
    return sensitivity_from(a, b, soft_acceptor_of(a, segregation, softening_),
                            soft_acceptor_of(b, segregation, softening_), face, segregation);
  }
  // Each cell's acceptor once, carried from the face below to the face above.
  void fluxes(std::span<const double> f, std::span<const FaceState> faces,
              const SegregationFlux& segregation, std::span<double> out) const override {
    if (f.empty()) return;
    double below = soft_acceptor_of(f[0], segregation, softening_).value;
    for (std::size_t k = 1; k < f.size(); ++k) {
      const double above = soft_acceptor_of(f[k], segregation, softening_).value;
      out[k] = flux_from(f[k - 1], f[k], below, above, faces[k], segregation);
      below = above;
    }
  }
  void flux_sensitivities(std::span<const double> f, std::span<const FaceState> faces,
                          const SegregationFlux& segregation,
                          std::span<FluxSensitivity> out) const override {
    if (f.empty()) return;
    SoftAcceptor below = soft_acceptor_of(f[0], segregation, softening_);
    for (std::size_t k = 1; k < f.size(); ++k) {
      const SoftAcceptor above = soft_acceptor_of(f[k], segregation, softening_);
      out[k] = sensitivity_from(f[k - 1], f[k], below, above, faces[k], segregation);
      below = above;
    }
  }

 private:
  [[nodiscard]] static double flux_from(double a, double b, double acc_a, double acc_b,
                                        const FaceState& face, const SegregationFlux& segregation) {
    const double v =
        face.speed * segregation.mobility(0.5 * (a + b)).donor.value * Mean(acc_a, acc_b);
    return scharfetter_gummel(a, b, v, face);
  }
  [[nodiscard]] static FluxSensitivity sensitivity_from(double a, double b, SoftAcceptor acc_a,
                                                        SoftAcceptor acc_b, const FaceState& face,
                                                        const SegregationFlux& segregation) {
    const ValueDerivative donor = segregation.mobility(0.5 * (a + b)).donor;
    const MeanSensitivity mean = MeanDerivatives(acc_a.value, acc_b.value);
    const double v_per_speed = donor.value * mean.value;
    const double v = face.speed * v_per_speed;
    const double dv_da = face.speed * (0.5 * donor.derivative * mean.value +
                                       donor.value * mean.p * acc_a.derivative);
    const double dv_db = face.speed * (0.5 * donor.derivative * mean.value +
                                       donor.value * mean.q * acc_b.derivative);
    FluxSensitivity s = scharfetter_gummel_sensitivity(a, b, v, face);
    const double dj_dv = s.speed;
    s.a += dj_dv * dv_da;
    s.b += dj_dv * dv_db;
    s.speed = dj_dv * v_per_speed;
    return s;
  }

  std::string name_;
  double softening_;
};

// The pair exchange flux of two species (pair_exchange_flux.hpp) with q = 1 - f and the face
// speed v = speed donor((a + b)/2): the mixtures-of-N-species scheme for N = 2, for closures whose
// acceptor is 1 - f.
class PairExchange final : public FaceFluxScheme {
 public:
  [[nodiscard]] std::string name() const override { return "sg_pair"; }
  [[nodiscard]] double flux(double a, double b, const FaceState& face,
                            const SegregationFlux& segregation) const override {
    const double v = face.speed * segregation.mobility(0.5 * (a + b)).donor.value;
    return pair_exchange_flux(a, 1.0 - a, b, 1.0 - b, v, face);
  }
  [[nodiscard]] FluxSensitivity flux_sensitivity(
      double a, double b, const FaceState& face,
      const SegregationFlux& segregation) const override {
    const ValueDerivative donor = segregation.mobility(0.5 * (a + b)).donor;
    const double v = face.speed * donor.value;
    const PairFluxSensitivity g = pair_exchange_flux_sensitivity(a, 1.0 - a, b, 1.0 - b, v, face);
    const double dv = 0.5 * face.speed * donor.derivative;  // dv/da = dv/db
    FluxSensitivity s;
    s.flux = g.flux;
    s.a = g.p_a - g.q_a + g.speed * dv;
    s.b = g.p_b - g.q_b + g.speed * dv;
    s.speed = g.speed * donor.value;
    // G = (D/dy) Phi(v dy / D): dG/dD = (G - v dG/dv) / D.
    s.diffusivity = face.diffusivity > 0.0 ? (g.flux - v * g.speed) / face.diffusivity : 0.0;
    return s;
  }
};

class DonorAcceptorUpwind final : public FaceFluxScheme {
 public:
  [[nodiscard]] std::string name() const override { return "upwind"; }
  [[nodiscard]] FluxSensitivity flux_sensitivity(
      double a, double b, const FaceState& face,
      const SegregationFlux& segregation) const override {
    const bool up = face.speed >= 0.0;
    const double donor = up ? a : b;
    const double receiver = up ? b : a;
    const ValueDerivative m_d = segregation.mobility(donor).donor;
    const ValueDerivative m_r = segregation.mobility(receiver).acceptor;
    const double per_speed = m_d.value * donor * m_r.value;
    const double d_donor = face.speed * (m_d.derivative * donor + m_d.value) * m_r.value;
    const double d_receiver = face.speed * m_d.value * donor * m_r.derivative;
    const double k = face.diffusivity / face.dy;
    FluxSensitivity s;
    s.flux = face.speed * per_speed - k * (b - a);
    s.a = (up ? d_donor : d_receiver) + k;
    s.b = (up ? d_receiver : d_donor) - k;
    s.speed = per_speed;
    s.diffusivity = -(b - a) / face.dy;
    return s;
  }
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
  [[nodiscard]] FluxSensitivity flux_sensitivity(
      double a, double b, const FaceState& face,
      const SegregationFlux& segregation) const override {
    const double m = 0.5 * (a + b);
    const MobilityFactors mob = segregation.mobility(m);
    const double per_speed = mob.donor.value * mob.acceptor.value * m;
    const double d_m = face.speed * (mob.donor.derivative * mob.acceptor.value * m +
                                     mob.donor.value * mob.acceptor.derivative * m +
                                     mob.donor.value * mob.acceptor.value);
    const double k = face.diffusivity / face.dy;
    FluxSensitivity s;
    s.flux = face.speed * per_speed - k * (b - a);
    s.a = 0.5 * d_m + k;
    s.b = 0.5 * d_m - k;
    s.speed = per_speed;
    s.diffusivity = -(b - a) / face.dy;
    return s;
  }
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
  static const std::vector<std::string> names{"sg_logmean", "sg_harmonic", "sg_pair", "upwind",
                                              "central"};
  return names;
}

std::unique_ptr<FaceFluxScheme> make_face_flux_scheme(const std::string& name,
                                                      double acceptor_softening) {
  if (name == "sg_logmean")
    return std::make_unique<ScharfetterGummel<log_mean, log_mean_sensitivity>>(name,
                                                                               acceptor_softening);
  if (name == "sg_harmonic")
    return std::make_unique<ScharfetterGummel<harmonic_mean, harmonic_mean_sensitivity>>(
        name, acceptor_softening);
  if (name == "sg_pair") return std::make_unique<PairExchange>();
  if (name == "upwind") return std::make_unique<DonorAcceptorUpwind>();
  if (name == "central") return std::make_unique<Central>();
  throw std::invalid_argument("unknown face-flux scheme '" + name + "'");
}

}  // namespace segrheo
