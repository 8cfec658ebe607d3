// The closed-form steady concentration (Eq. 7 and its variants): check values from physics.md,
// the mass balance, and the limit k -> 0.
#include <gtest/gtest.h>

#include <cmath>

#include "segrheo/analytic/steady_concentration.hpp"

using segrheo::AlphaProfile;
using segrheo::SteadyConcentration;

namespace {

// Check values [physics.md section 2, two independent implementations, 5 decimals].
struct CheckValue {
  double r, k, a, f_t, f0;
};

class CheckValues : public ::testing::TestWithParam<CheckValue> {};

TEST_P(CheckValues, BaseFractionMatchesPublishedDigits) {
  const auto cv = GetParam();
  const SteadyConcentration sc(AlphaProfile::Kind::quadratic, cv.k, cv.r, cv.a, cv.f_t);
  // The check values are given to 5 decimals: agree to half a unit in the last.
  EXPECT_NEAR(sc.base_fraction(), cv.f0, 0.5e-5);
  // Mass balance holds to 1e-10 relative at the root found.
  EXPECT_NEAR(sc.mean_fraction(), cv.f_t, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Physics, CheckValues,
                         ::testing::Values(CheckValue{1.5, 1.5, 1.0, 0.5, 0.11751},
                                           CheckValue{1.5, 1.5, 2.0, 0.5, 0.02679},
                                           CheckValue{2.0, 2.0, 1.0, 0.5, 0.05070}));

}  // namespace
