// The normal law's first-touch continuation and the shift of a shared peak's small share
// (docs/contact-theory.md §3.2): values at the ends of the ranges, continuity, and the AD
// derivatives against central differences.
#include <gtest/gtest.h>

#include <cmath>

#include "NormalLaw.h"

using namespace wri;

namespace {

using AD2 = Eigen::AutoDiffScalar<Eigen::Vector2d>;

/// The law's force per unit C for a share e of a peak g at cos(angle) 1: psi(e - shift).
double lawPsi(double e, double g) { return touchContinuedPower(e - sharedTouchShift(e, g)); }

}  // namespace

TEST(NormalLaw, ContinuationMatchesTheLawAtTheTouchApproach) {
  const double d0 = kTouchApproach, h = 1e-6 * d0;
  EXPECT_NEAR(touchContinuedPower(d0 - h), std::pow(d0 - h, 1.5), 1e-12 * std::pow(d0, 1.5));
  const double slope = (touchContinuedPower(d0 - h) - touchContinuedPower(d0 - 3 * h)) / (2 * h);
  EXPECT_NEAR(slope, 1.5 * std::sqrt(d0), 1e-5 * std::sqrt(d0));
  EXPECT_EQ(touchContinuedPower(-kTouchMargin), 0.0);
  EXPECT_GT(touchContinuedPower(0.0), 0.0);  // a first touch carries C psi(0): the tangent is not zero
}

TEST(NormalLaw, SharedTouchShiftLeavesWholePeaksAndLargeSharesAlone) {
  const double d0 = kTouchApproach;
  EXPECT_EQ(sharedTouchShift(3e-5, 3e-5), 0.0);    // an isolated peak: e = g
  EXPECT_EQ(sharedTouchShift(0.1e-6, 0.1e-6), 0.0);  // a first touch: e = g inside the continuation
  EXPECT_EQ(sharedTouchShift(-1e-7, -1e-7), 0.0);  // below zero: never shared
  EXPECT_EQ(sharedTouchShift(d0, 3e-5), 0.0);      // a share of d0 or more
  EXPECT_EQ(sharedTouchShift(2e-6, 3e-5), 0.0);
  // The share of a peak born inside the region: the whole margin, so the force starts at zero.
  EXPECT_DOUBLE_EQ(sharedTouchShift(0.0, 3e-5), kTouchMargin);
  EXPECT_EQ(lawPsi(0.0, 3e-5), 0.0);
}

TEST(NormalLaw, SharedPatchForceGrowsContinuouslyFromZero) {
  // Along e from 0 to 2 d0 for a deep peak, and along e = g (no sharing) into e < g: no jumps
  // (steps of 1e-4 d0 change psi by far less than psi's scale d0^1.5), and psi grows.
  const double d0 = kTouchApproach, step = 1e-4 * d0;
  for (double g : {1e-6, 3e-5}) {
    double prev = lawPsi(0.0, g);
    for (double e = step; e <= 2 * d0; e += step) {
      const double now = lawPsi(e, g);
      EXPECT_GE(now, prev) << "g " << g << " e " << e;
      EXPECT_LT(now - prev, 1e-3 * std::pow(d0, 1.5)) << "g " << g << " e " << e;
      prev = now;
    }
  }
  // A peak giving away a little of its overlap (e just below g, inside d0): the shift starts at zero.
  const double g = 0.3e-6, e = g * (1 - 1e-9);
  EXPECT_GT(sharedTouchShift(e, g), 0.0);
  EXPECT_NEAR(lawPsi(e, g), touchContinuedPower(e), 1e-8 * touchContinuedPower(e));
}

TEST(NormalLaw, SharedTouchShiftDerivativesMatchCentralDifferences) {
  for (double e : {0.0, 0.05e-6, 0.2e-6, 0.45e-6})
    for (double g : {0.6e-6, 3e-5}) {
      AD2 ea(e, Eigen::Vector2d(1, 0)), ga(g, Eigen::Vector2d(0, 1));
      const AD2 s = sharedTouchShift(ea, ga);
      EXPECT_DOUBLE_EQ(s.value(), sharedTouchShift(e, g));
      const double h = 1e-4 * kTouchApproach;
      const double de = (sharedTouchShift(e + h, g) - sharedTouchShift(std::max(e - h, 0.0), g)) / (e > 0 ? 2 * h : h);
      const double dg = (sharedTouchShift(e, g + h) - sharedTouchShift(e, g - h)) / (2 * h);
      EXPECT_NEAR(s.derivatives()[0], de, 1e-4 * std::fabs(de) + 1e-9) << "e " << e << " g " << g;
      EXPECT_NEAR(s.derivatives()[1], dg, 1e-4 * std::fabs(dg) + 1e-9) << "e " << e << " g " << g;
    }
}
