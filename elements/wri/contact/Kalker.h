// Kalker's linear creep coefficients C11, C22, C23, C33 (Kalker 1990 Table E.3 via
// docs/contact-theory.md §4): table for 0.1 <= g <= 1, asymptotes beyond (joined to the table
// without a jump), Poisson interpolation.
#pragma once
#include <array>
#include <cmath>

#include "Scalar.h"

namespace wri {

template <class T>
struct KalkerCoefficients {
  T C11, C22, C23, C33;
};

class KalkerTable {
 public:
  explicit KalkerTable(double nu);
  double nu() const { return nu_; }
  /// Coefficients for semi-axes a (rolling direction) and b (lateral).
  template <class T>
  KalkerCoefficients<T> at(const T& a, const T& b) const;
  /// Table row coordinate: x = a/b for a <= b, x = 2 - b/a for a > b (rows 0.1 ... 1.9).
  static constexpr int kRows = 19;

 private:
  /// Kalker's slender-ellipse asymptotes C11, C22, C23 at g = min(a/b, b/a) < 0.1; aAlongSmaller:
  /// a <= b, so g = a/b (C33 is held at the end row).
  template <class T>
  static void asymptotes(const T& g, bool aAlongSmaller, double nu, T& C11, T& C22, T& C23);

  double nu_;
  std::array<std::array<double, 4>, kRows> c_;  ///< at this nu, rows x = 0.1 ... 1.9
  /// table / asymptote at g = 0.1 (C11, C22, C23; [0] a <= b, [1] a > b): the asymptotes are
  /// scaled by 1 + (r - 1) g / 0.1, so they meet the table at g = 0.1 and are Kalker's own as
  /// g -> 0 (CONTACT keeps the jump of a few per cent there; a force that jumps stalls Newton)
  std::array<std::array<double, 3>, 2> join_;
};

template <class T>
void KalkerTable::asymptotes(const T& g, bool aAlongSmaller, double nu, T& C11, T& C22, T& C23) {
  using std::log;
  using std::pow;
  using std::sqrt;
  if (aAlongSmaller) {
    C11 = T(M_PI * M_PI / (4 * (1 - nu)));
    C22 = T(M_PI * M_PI / 4);
    C23 = M_PI * sqrt(g) / (3 * (1 - nu)) * (1.0 + nu * (log(16.0 / g) - 5.0));
  } else {
    T Lam = log(16.0 / (g * g));
    C11 = 2 * M_PI / ((Lam - 2 * nu) * g) * (1.0 + (3 - std::log(4.0)) / (Lam - 2 * nu));
    T den = (1 - nu) * Lam + 2 * nu;
    C22 = (2 * M_PI / g) * (1.0 + (1 - nu) * (3 - std::log(4.0)) / den) / den;
    C23 = 2 * M_PI / (3.0 * pow(g, 1.5) * ((1 - nu) * Lam - 2 + 4 * nu));
  }
}

template <class T>
KalkerCoefficients<T> KalkerTable::at(const T& a, const T& b) const {
  KalkerCoefficients<T> k;
  const double a0 = valueOf(a), b0 = valueOf(b);
  const double g0 = a0 <= b0 ? a0 / b0 : b0 / a0;
  if (g0 < 0.1) {
    // Asymptotes joined to the table at g = 0.1 (docs/contact-theory.md §4); C33 from the end row.
    const bool side = a0 <= b0;
    const T g = side ? T(a / b) : T(b / a);
    asymptotes(g, side, nu_, k.C11, k.C22, k.C23);
    const std::array<double, 3>& r = join_[side ? 0 : 1];
    const T f = g / 0.1;
    k.C11 *= 1.0 + (r[0] - 1.0) * f;
    k.C22 *= 1.0 + (r[1] - 1.0) * f;
    k.C23 *= 1.0 + (r[2] - 1.0) * f;
    k.C33 = T(c_[side ? 0 : kRows - 1][3]);
    return k;
  }
  const T x = a0 <= b0 ? T(a / b) : T(2.0 - b / a);
  const double x0 = valueOf(x);
  int i = static_cast<int>((x0 - 0.1) / 0.1);
  if (i < 0) i = 0;
  if (i > kRows - 2) i = kRows - 2;
  const T w = (x - (0.1 + 0.1 * i)) / 0.1;
  auto lerp = [&](int col) -> T { return T(c_[i][col]) + w * (c_[i + 1][col] - c_[i][col]); };
  k.C11 = lerp(0);
  k.C22 = lerp(1);
  k.C23 = lerp(2);
  k.C33 = lerp(3);
  return k;
}

}  // namespace wri
