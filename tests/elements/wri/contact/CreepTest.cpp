// Kalker coefficients at table points, interpolation and monotonicity; Polach against
// Kalker's slope at small creepage and mu*N saturation, monotone in between.
#include <gtest/gtest.h>

#include <cmath>

#include "Creep.h"

using namespace wri;

TEST(Kalker, TablePointsAndPoissonInterpolation) {
  KalkerTable t25(0.25), t30(0.3);
  auto c = t25.at(0.5, 1.0);  // a/b = 0.5
  EXPECT_NEAR(c.C11, 3.62, 1e-12);
  EXPECT_NEAR(c.C22, 3.01, 1e-12);
  EXPECT_NEAR(c.C23, 0.929, 1e-12);
  auto d = t25.at(1.0, 0.5);  // b/a = 0.5
  EXPECT_NEAR(d.C11, 5.10, 1e-12);
  EXPECT_NEAR(d.C23, 2.62, 1e-12);
  // nu = 0.3 values computed with CONTACT's rule (docs/contact-theory.md §4: 1/C quadratic in nu)
  auto e = t30.at(0.5, 1.0);
  EXPECT_NEAR(e.C11, 3.813, 2e-3);
  EXPECT_NEAR(e.C22, 3.036, 2e-3);
  EXPECT_NEAR(e.C23, 0.953, 2e-3);
  auto f = t30.at(1.0, 0.3);
  EXPECT_NEAR(f.C11, 6.519, 2e-3);
  // Linear between rows: a/b = 0.55 is the mean of the 0.5 and 0.6 rows.
  auto g = t25.at(0.55, 1.0);
  EXPECT_NEAR(g.C11, 0.5 * (3.62 + 3.72), 1e-12);
  // C11, C22, C23 increase monotonically with a/b across the whole table.
  double prev[3] = {0, 0, 0};
  for (double x = 0.1; x <= 1.895; x += 0.01) {
    double a = x <= 1 ? x : 1.0, b = x <= 1 ? 1.0 : 2.0 - x;
    auto k = t25.at(a, b);
    EXPECT_GE(k.C11, prev[0] - 1e-12);
    EXPECT_GE(k.C22, prev[1] - 1e-12);
    EXPECT_GE(k.C23, prev[2] - 1e-12);
    prev[0] = k.C11; prev[1] = k.C22; prev[2] = k.C23;
  }
}

TEST(Kalker, AsymptotesJoinTheTableWithoutAJump) {
  // docs/contact-theory.md §4: below min(a/b, b/a) = 0.1 Kalker's slender-ellipse asymptotes,
  // scaled to meet the table there (a force that jumps by a few per cent where a patch's a/b
  // crosses 0.1 stalled Newton in the eight-car train) and Kalker's own as the ratio -> 0.
  for (double nu : {0.0, 0.25, 0.28, 0.296, 0.5}) {
    KalkerTable t(nu);
    for (bool slenderAlong : {false, true}) {  // a/b < 0.1, and b/a < 0.1
      auto at = [&](double g) { return slenderAlong ? t.at(1.0, g) : t.at(g, 1.0); };
      const auto in = at(0.1), out = at(0.1 * (1 - 1e-12));
      EXPECT_NEAR(out.C11, in.C11, 1e-9 * in.C11) << "nu " << nu << " side " << slenderAlong;
      EXPECT_NEAR(out.C22, in.C22, 1e-9 * in.C22) << "nu " << nu << " side " << slenderAlong;
      EXPECT_NEAR(out.C23, in.C23, 1e-9 * in.C23) << "nu " << nu << " side " << slenderAlong;
      EXPECT_NEAR(out.C33, in.C33, 1e-9 * in.C33);
    }
    // a/b -> 0: C11 -> pi^2 / (4 (1 - nu)), C22 -> pi^2 / 4 (Kalker's limits for a thin strip
    // rolling across its length), within the fading join's g / 0.1 share of the table's offset
    const auto thin = t.at(1e-5, 1.0);
    EXPECT_NEAR(thin.C11, M_PI * M_PI / (4 * (1 - nu)), 1e-3 * thin.C11);
    EXPECT_NEAR(thin.C22, M_PI * M_PI / 4, 1e-3 * thin.C22);
  }
}

TEST(Polach, KalkerSlopeSaturationMonotone) {
  KalkerTable t(0.28);
  const double a = 6e-3, b = 4e-3, G = 8.2e10, mu = 0.3, Q = 1e5;
  auto c = t.at(a, b);
  Polach2005Params p;
  // Small creepage -> Kalker
  const double xi = 1e-7;
  auto f = creepForces(CreepLaw::Polach, c, Q, a, b, G, mu, p, 20.0, xi, 0.0, 0.0);
  EXPECT_NEAR(f.Fx, -G * a * b * c.C11 * xi, 1e-4 * G * a * b * c.C11 * xi);
  auto fy = creepForces(CreepLaw::Polach, c, Q, a, b, G, mu, p, 20.0, 0.0, xi, 0.0);
  EXPECT_NEAR(fy.Fy, -G * a * b * c.C22 * xi, 1e-4 * G * a * b * c.C22 * xi);
  // Pure spin -> Kalker's spin term
  const double phi = 1e-6;
  auto fs = creepForces(CreepLaw::Polach, c, Q, a, b, G, mu, p, 20.0, 1e-12, 0.0, phi);
  EXPECT_NEAR(fs.Fy, -G * std::pow(a * b, 1.5) * c.C23 * phi, 2e-3 * G * std::pow(a * b, 1.5) * c.C23 * phi);
  // Saturation and monotonicity
  double prev = 0;
  for (double x = 1e-5; x < 0.5; x *= 1.3) {
    auto g = creepForces(CreepLaw::Polach, c, Q, a, b, G, mu, p, 20.0, x, 0.5 * x, 0.0);
    double F = std::hypot(g.Fx, g.Fy);
    EXPECT_GT(F, prev);
    EXPECT_LE(F, mu * Q * (1 + 1e-12));
    prev = F;
  }
  EXPECT_GT(prev, 0.99 * mu * Q);
  // Polach 2005 with kA = kS = 1 and constant friction equals Polach 1999.
  Polach2005Params same{1.0, 1.0, 1.0, 0.0};
  auto h1 = creepForces(CreepLaw::Polach, c, Q, a, b, G, mu, p, 20.0, 2e-3, 1e-3, 0.5);
  auto h2 = creepForces(CreepLaw::Polach2005, c, Q, a, b, G, mu, same, 20.0, 2e-3, 1e-3, 0.5);
  EXPECT_NEAR(h1.Fx, h2.Fx, 1e-9 * std::fabs(h1.Fx));
  EXPECT_NEAR(h1.Fy, h2.Fy, 1e-9 * std::fabs(h1.Fy));
  // Falling friction lowers the force at large slip.
  auto h3 = creepForces(CreepLaw::Polach2005, c, Q, a, b, G, mu, p, 20.0, 0.05, 0.0, 0.0);
  EXPECT_LT(std::fabs(h3.Fx), mu * Q * 0.9);
}

TEST(ShenHedrickElkins, KalkerLimitCubicSaturationAndSpin) {
  // docs/contact-theory.md §4: Kalker's linear force (spin included) saturated in magnitude by
  // F = mu Q (beta - beta^2/3 + beta^3/27), beta = |F_lin| / (mu Q), mu Q beyond beta = 3.
  KalkerTable t(0.28);
  const double a = 6e-3, b = 4e-3, G = 8.2e10, mu = 0.3, Q = 1e5;
  const auto c = t.at(a, b);
  const Polach2005Params p;
  const double ab = a * b;
  // Small creepage: Kalker's forces and spin moment to first order.
  const double xi = 1e-8, phi = 1e-6;
  const auto f = creepForces(CreepLaw::ShenHedrickElkins, c, Q, a, b, G, mu, p, 20.0, xi, xi, phi);
  const auto k = creepForces(CreepLaw::Kalker, c, Q, a, b, G, mu, p, 20.0, xi, xi, phi);
  EXPECT_NEAR(f.Fx, k.Fx, 1e-4 * std::fabs(k.Fx));
  EXPECT_NEAR(f.Fy, k.Fy, 1e-4 * std::fabs(k.Fy));
  EXPECT_NEAR(f.Mz, k.Mz, 1e-4 * std::fabs(k.Mz));
  // Along a ray of creepages: the magnitude follows the cubic exactly, the direction is Kalker's,
  // and it is mu Q beyond beta = 3, monotone throughout.
  double prev = 0.0;
  for (double x = 1e-6; x < 0.1; x *= 1.25) {
    const auto s = creepForces(CreepLaw::ShenHedrickElkins, c, Q, a, b, G, mu, p, 20.0, x, 0.5 * x, 20 * x);
    const auto l = creepForces(CreepLaw::Kalker, c, Q, a, b, G, mu, p, 20.0, x, 0.5 * x, 20 * x);
    const double Fl = std::hypot(l.Fx, l.Fy), beta = Fl / (mu * Q);
    const double want = beta < 3 ? mu * Q * (beta - beta * beta / 3 + beta * beta * beta / 27) : mu * Q;
    const double F = std::hypot(s.Fx, s.Fy);
    EXPECT_NEAR(F, want, 1e-12 * mu * Q);
    EXPECT_NEAR(s.Fx * l.Fy - s.Fy * l.Fx, 0.0, 1e-9 * F * Fl);  // parallel to Kalker's
    EXPECT_GE(F, prev * (1 - 1e-14));
    EXPECT_LE(F, mu * Q * (1 + 1e-12));
    prev = F;
  }
  EXPECT_NEAR(prev, mu * Q, 1e-12 * mu * Q);
  // Smooth at beta = 3 (value, slope and curvature of the cubic meet mu Q there): the
  // magnitude's second difference across beta = 3 is as small as on either side.
  const double x3 = 3 * mu * Q / (G * ab * c.C11);
  auto mag = [&](double x) {
    const auto s = creepForces(CreepLaw::ShenHedrickElkins, c, Q, a, b, G, mu, p, 20.0, x, 0.0, 0.0);
    return std::fabs(s.Fx);
  };
  const double h = 1e-3 * x3;
  EXPECT_LT(std::fabs(mag(x3 + h) - 2 * mag(x3) + mag(x3 - h)), 1e-6 * mu * Q);
  // Zero creepage: zero force, no NaN.
  const auto z = creepForces(CreepLaw::ShenHedrickElkins, c, Q, a, b, G, mu, p, 20.0, 0.0, 0.0, 0.0);
  EXPECT_EQ(z.Fx, 0.0);
  EXPECT_EQ(z.Fy, 0.0);
  EXPECT_EQ(z.Mz, 0.0);
}
