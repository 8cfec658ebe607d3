#include "segrheo/closures/alpha_profile.hpp"

#include <stdexcept>

namespace segrheo {

AlphaProfile::AlphaProfile(Kind kind, double alpha0, double k)
    : kind_(kind), alpha0_(alpha0), k_(kind == Kind::quadratic ? k : 0.0) {}

ValueDerivative AlphaProfile::operator()(double f) const {
  switch (kind_) {
    case Kind::constant:
      return {alpha0_, 0.0};
    case Kind::linear:
      return {alpha0_ * (1.0 - f), -alpha0_};
    case Kind::quadratic:
      return {alpha0_ * (1.0 - f) * (1.0 + k_ * f), alpha0_ * (k_ - 1.0 - 2.0 * k_ * f)};
  }
  return {0.0, 0.0};
}

AlphaProfile::Kind AlphaProfile::parse(const std::string& name) {
  if (name == "constant") return Kind::constant;
  if (name == "linear") return Kind::linear;
  if (name == "quadratic") return Kind::quadratic;
  throw std::invalid_argument("unknown alpha profile '" + name + "'");
}

}  // namespace segrheo
