#include "Hertz.h"

namespace wri {

void ellipticKE(double m, double& K, double& E) {
  // Arithmetic-geometric mean with the Legendre sum for E.
  double a = 1.0, b = std::sqrt(1.0 - m), c2sum = 0.5 * m, pow2 = 0.5;
  for (int i = 0; i < 40; ++i) {
    double an = 0.5 * (a + b), bn = std::sqrt(a * b), cn = 0.5 * (a - b);
    pow2 *= 2.0;
    c2sum += pow2 * cn * cn;
    a = an;
    b = bn;
    if (std::fabs(cn) < 1e-17) break;
  }
  K = M_PI / (2.0 * a);
  E = K * (1.0 - c2sum);
}

namespace {

double ratioOfM(double m) {
  if (m < 1e-8) return 1.0 - 0.75 * m;
  double K, E;
  ellipticKE(m, K, E);
  return (1 - m) * (K - E) / (E - (1 - m) * K);
}

}  // namespace

void hertzEccentricity(double q, double& m, double& dqdm) {
  if (q >= 1.0 - 1e-10) {
    m = std::max(0.0, 4.0 * (1.0 - q) / 3.0);
    dqdm = -0.75;
    return;
  }
  // q(m) decreases from 1 (m = 0) to 0 (m -> 1): bisection in m, then two Newton polishes.
  double lo = 0.0, hi = 1.0 - 1e-16;
  for (int i = 0; i < 200 && hi - lo > 1e-16; ++i) {
    double mid = 0.5 * (lo + hi);
    if (ratioOfM(mid) > q) lo = mid;
    else hi = mid;
  }
  m = 0.5 * (lo + hi);
  double K, E;
  ellipticKE(m, K, E);
  const double dK = (E - (1 - m) * K) / (2 * m * (1 - m));
  const double dE = (E - K) / (2 * m);
  const double num = (1 - m) * (K - E), den = E - (1 - m) * K;
  const double dnum = -(K - E) + (1 - m) * (dK - dE);
  const double dden = dE + K - (1 - m) * dK;
  dqdm = (dnum * den - num * dden) / (den * den);
}

}  // namespace wri
