// The band of a prediction that its inputs' uncertainty allows: each varied parameter (a dotted
// case key with its 95% interval, e.g. a calibration's m_N, c and b, or k from a fit) is drawn
// independently from a split normal with its mode at the case's value and a standard deviation of
// (value - low) / 1.96 below and (high - value) / 1.96 above; the case is solved for every draw
// and the band is the pointwise 2.5% and 97.5% quantiles of f_L(y) and u(y) (sampling, not
// linearised: A is far from linear in m_N when m_N / r^3 is near 1). Draws outside a model's
// range (study/case_parameters.hpp) are refused and counted. Correlations between the parameters
// (m_N and c come from one straight-line fit) are not modelled; the band says so.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "segrheo/model/case.hpp"

namespace segrheo {

struct VariedParameter {
  std::string key;
  double low = 0.0, high = 0.0;  // the 95% interval
};

struct BandOptions {
  std::vector<VariedParameter> vary;
  int samples = 200;
  std::uint64_t seed = 1;
};

struct UncertaintyBand {
  std::vector<double> f_L_low, f_L_high, u_low, u_high;  // on the y given
  int used = 0, refused = 0;
  std::string method;  // one line for reports
};

// Throws std::invalid_argument for an unknown key, an interval that does not hold the case's
// value, fewer than 20 samples, or when more than half the draws are refused.
UncertaintyBand uncertainty_band(const Case& c, const std::vector<double>& y,
                                 const BandOptions& options);

// "KEY=LOW:HIGH" (as on the command line); throws std::invalid_argument naming the text.
VariedParameter parse_varied_parameter(const std::string& text);

}  // namespace segrheo
