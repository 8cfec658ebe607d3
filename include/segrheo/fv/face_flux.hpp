// Face-flux schemes for the large-species transport J = f v_L(f) - D df/dy across one interior
// face, from the two cell values either side (a: the cell below, b: the cell above). Like a
// Riemann solver in Clawpack, a scheme knows nothing of time stepping or of the grid beyond the
// face: the residual assembly evaluates speed and diffusivity at the face and calls flux().
//
//   sg_logmean   (default) Scharfetter-Gummel exponential fitting,
//                  J = (D/dy) [B(-Pe) a - B(Pe) b],  B(x) = x / (e^x - 1),  Pe = v dy / D,
//                with the face velocity v = speed donor((a+b)/2) L(acceptor(a), acceptor(b)),
//                L the logarithmic mean (exact for an exponential profile of 1 - f). Symmetric in
//                a and b, so second order; exact for the exponential layers of high cell Peclet
//                number; L vanishes when either side is pure large grains (acceptor 1 - f = 0),
//                so no flux enters a full cell and 0 <= f <= 1 is kept.
//                At steady state J = 0 reads ln(b/a) = Pe: the midpoint rule for d(ln f)/dy.
//   sg_harmonic  the same with the harmonic mean of the acceptors (about 4x the error of L).
//   sg_pair      the exchange flux of the pair L, S (pair_exchange_flux.hpp), the scheme of
//   mixtures
//                of N species for N = 2: J = (D/dy) [B(-Pe) a (1 - b) - B(Pe) b (1 - a)],
//                Pe = speed donor((a+b)/2) dy / D; for closures whose acceptor is 1 - f.
//                Second order; at steady state the midpoint rule for d ln(f/(1 - f))/dy.
//   upwind       monotone first-order two-point (donor-acceptor) flux,
//                  J = speed donor(f_d) f_d acceptor(f_r) - D (b - a)/dy,
//                f_d the cell the grains leave (a if speed > 0), f_r the one they enter.
//   central      J = speed donor(m) acceptor(m) m - D (b - a)/dy, m = (a + b)/2: second order,
//                and oscillates/leaves [0, 1] above cell Peclet 2 (a baseline to fail).
#pragma once

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "segrheo/closures/segregation_flux.hpp"

namespace segrheo {

struct FaceState {
  double dy = 1.0;           // distance between the two cell centres, d_S
  double speed = 0.0;        // SegregationFlux::speed at the face, sqrt(g d_S)
  double diffusivity = 0.0;  // D at the face, d_S sqrt(g d_S)
};

// A face flux and its partial derivatives: in the two cell values at fixed face speed and
// diffusivity, and in those two (the residual assembly chains them to f for the exact Jacobian).
struct FluxSensitivity {
  double flux = 0.0;
  double a = 0.0, b = 0.0;   // dJ/da, dJ/db
  double speed = 0.0;        // dJ/d(FaceState::speed)
  double diffusivity = 0.0;  // dJ/d(FaceState::diffusivity)
};

class FaceFluxScheme {
 public:
  virtual ~FaceFluxScheme() = default;
  [[nodiscard]] virtual std::string name() const = 0;
  // Upward flux of large grains through the face, in sqrt(g d_S) (volume fraction times speed).
  [[nodiscard]] virtual double flux(double a, double b, const FaceState& face,
                                    const SegregationFlux& segregation) const = 0;
  [[nodiscard]] virtual FluxSensitivity flux_sensitivity(
      double a, double b, const FaceState& face, const SegregationFlux& segregation) const = 0;
  // The same for the interior faces of a column of cells at once: face k (1 <= k < f.size())
  // lies between cells k-1 and k, with state faces[k]; out[k] = flux(f[k-1], f[k], faces[k]),
  // entry 0 is left alone. The default calls the one-face functions; a scheme with per-cell
  // factors (the SG schemes' acceptors) evaluates them once per cell instead of once per side.
  virtual void fluxes(std::span<const double> f, std::span<const FaceState> faces,
                      const SegregationFlux& segregation, std::span<double> out) const;
  virtual void flux_sensitivities(std::span<const double> f, std::span<const FaceState> faces,
                                  const SegregationFlux& segregation,
                                  std::span<FluxSensitivity> out) const;
};

// The Bernoulli function B(x) = x / (e^x - 1), B(0) = 1, accurate for all x, and B'(x); both
// together from one exponential.
double bernoulli(double x);
double bernoulli_derivative(double x);
ValueDerivative bernoulli_with_derivative(double x);

// The SG schemes' softening of the acceptor factors below this value, q -> q^2 / (q + s), for
// time stepping (a cell a hair above f = 1 accepts nothing, and Newton does not chatter there);
// the steady solver, which keeps 0 < f < 1 itself, uses 0 (docs/theory.md, "Steady problem").
inline constexpr double kAcceptorSoftening = 1e-6;

// By name: "sg_logmean", "sg_harmonic", "sg_pair", "upwind", "central". Throws
// std::invalid_argument.
std::unique_ptr<FaceFluxScheme> make_face_flux_scheme(
    const std::string& name, double acceptor_softening = kAcceptorSoftening);
const std::vector<std::string>& face_flux_scheme_names();

}  // namespace segrheo
