// Hertz relations against the sphere closed form and Table H1 (computed from the exact
// elliptic-integral relations), and the implicit derivatives against finite differences.
#include <gtest/gtest.h>

#include <cmath>

#include "Hertz.h"

using namespace wri;

TEST(Hertz, EllipticIntegralsKnownValues) {
  double K, E;
  ellipticKE(0.0, K, E);
  EXPECT_NEAR(K, M_PI / 2, 1e-15);
  EXPECT_NEAR(E, M_PI / 2, 1e-15);
  ellipticKE(0.5, K, E);  // Abramowitz & Stegun Table 17.1
  EXPECT_NEAR(K, 1.8540746773013719, 1e-14);
  EXPECT_NEAR(E, 1.3506438810476755, 1e-14);
}

TEST(Hertz, SphereOnFlat) {
  const double R = 0.45, Estar = 2.06e11 / (2 * (1 - 0.3 * 0.3)), N = 1e5;
  // delta = (9 N^2 / (16 E*^2 R))^(1/3); invert with the kernel's law
  const double delta = std::cbrt(9 * N * N / (16 * Estar * Estar * R));
  auto h = hertzFromPenetration(1 / (2 * R), 1 / (2 * R), delta, Estar);
  EXPECT_NEAR(h.N, N, 1e-9 * N);
  const double a = std::cbrt(3 * N * R / (4 * Estar));
  EXPECT_NEAR(h.a, a, 1e-9 * a);
  EXPECT_NEAR(h.b, a, 1e-9 * a);
}

TEST(Hertz, TableH1Coefficients) {
  // theta, m, n, r from Hertz's table of the ellipse coefficients (Johnson 1985; docs/contact-theory.md
  // §6): cos(theta) = (B - A)/(A + B).
  const double rows[][4] = {{10, 6.6115, 0.3110, 0.4280}, {30, 2.7306, 0.4931, 0.7263},
                            {60, 1.4858, 0.7171, 0.9376}, {85, 1.0609, 0.9442, 0.9983}};
  const double Estar = 1.0e11, N = 5e4;
  for (auto& r : rows) {
    const double th = r[0] * M_PI / 180;
    const double A = 1.0, B = (1 + std::cos(th)) / (1 - std::cos(th));  // A < B
    const double L = std::cbrt(3 * N / (4 * Estar * (A + B)));
    const double delta = r[3] * std::cbrt(std::pow(3 * N / (4 * Estar), 2) * (A + B));
    auto h = hertzFromPenetration(A, B, delta, Estar);
    EXPECT_NEAR(h.N / N, 1.0, 2e-4 * 1.5) << r[0];
    EXPECT_NEAR(h.a / L, r[1], 1e-3 * r[1]) << r[0];
    EXPECT_NEAR(h.b / L, r[2], 1e-3 * r[2]) << r[0];
    // A > B swaps the axes
    auto hs = hertzFromPenetration(B, A, delta, Estar);
    EXPECT_NEAR(hs.a, h.b, 1e-12 * h.b);
    EXPECT_NEAR(hs.N, h.N, 1e-9 * h.N);
  }
}

TEST(Hertz, ADDerivativesMatchFiniteDifferences) {
  const double Estar = 1.13e11;
  const double A0 = 1.16, B0 = 3.7, d0 = 8e-5;
  // As many derivatives as the kernel's scalar carries (a fixed size: another count is an
  // out-of-range write, caught by Eigen's assertions in the sanitizer build).
  constexpr int nDer = AD::DerType::SizeAtCompileTime;
  AD A(A0, nDer, 0), B(B0, nDer, 1), d(d0, nDer, 2);
  auto h = hertzFromPenetration(A, B, d, Estar);
  const double hA = 1e-6 * A0, hB = 1e-6 * B0, hd = 1e-6 * d0;
  auto f = [&](double a, double b, double dd) { return hertzFromPenetration(a, b, dd, Estar); };
  auto c = [](double p, double m, double h) { return (p - m) / (2 * h); };
  EXPECT_NEAR(h.N.derivatives()[0], c(f(A0 + hA, B0, d0).N, f(A0 - hA, B0, d0).N, hA), 1e-6 * std::fabs(h.N.derivatives()[0]));
  EXPECT_NEAR(h.N.derivatives()[1], c(f(A0, B0 + hB, d0).N, f(A0, B0 - hB, d0).N, hB), 1e-6 * std::fabs(h.N.derivatives()[1]));
  EXPECT_NEAR(h.N.derivatives()[2], c(f(A0, B0, d0 + hd).N, f(A0, B0, d0 - hd).N, hd), 1e-6 * std::fabs(h.N.derivatives()[2]));
  EXPECT_NEAR(h.a.derivatives()[0], c(f(A0 + hA, B0, d0).a, f(A0 - hA, B0, d0).a, hA), 1e-6 * std::fabs(h.a.derivatives()[0]));
  EXPECT_NEAR(h.b.derivatives()[1], c(f(A0, B0 + hB, d0).b, f(A0, B0 - hB, d0).b, hB), 1e-6 * std::fabs(h.b.derivatives()[1]));
}
