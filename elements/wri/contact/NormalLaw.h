// The normal force of one contact patch from its approach: Hertz (exact elliptic integrals)
// or Zhai's empirical law, both with the first-touch continuation of docs/contact-theory.md §3.2.
#pragma once
#include <cmath>

#include "Hertz.h"
#include "Scalar.h"

namespace wri {

enum class NormalLaw { Hertz, Zhai };

/// Approach below which the exact law is continued by a parabola down to -kTouchApproach/3
/// [m]: the tangent at first touch is then a quarter of the law's tangent at kTouchApproach
/// instead of zero. 0.5 um is the Hertz approach of the circular-crown test pair (cylinder
/// r0 0.45 m on a 0.3 m crown) under 32 N, so loads of 100 N and more see the exact law
/// (docs/contact-theory.md §3.2; tests/tcl/test_first_touch.tcl).
constexpr double kTouchApproach = 0.5e-6;
/// Where the continuation reaches zero force: patches further apart than this carry nothing.
constexpr double kTouchMargin = kTouchApproach / 3.0;

/// psi(delta) with N = C psi: delta^1.5 for delta >= d0, the C1 parabola
/// (9/16) d0^-1/2 (delta + d0/3)^2 on (-d0/3, d0) (value and slope matched at d0), else 0.
template <class T>
T touchContinuedPower(const T& delta, double d0 = kTouchApproach) {
  using std::pow;
  using std::sqrt;
  const double d = valueOf(delta);
  if (d >= d0) return pow(delta, 1.5);
  if (d <= -d0 / 3.0) return T(0.0);
  const T t = delta + d0 / 3.0;
  return (9.0 / 16.0) / std::sqrt(d0) * t * t;
}

/// How far a patch's first-touch continuation is moved down when its peak shares an overlap
/// region (docs/contact-theory.md §3.2, "Patches born inside an overlap region"): phi kTouchMargin
/// with phi = (1 - e/g)(1 - e/d0)^2 for a share 0 <= e < d0 of a peak g > 0 of the overlap, else 0.
/// A peak born inside a region (or merging into its valley) has e -> 0 while g > 0: phi -> 1 and
/// its force starts from zero instead of the continuation's C psi(0); a peak that shares nothing
/// (e = g) and every share of d0 or more are left exactly as they were. Both factors are
/// continuous in the shares (§3.1), so phi is too wherever g > 0.
template <class T>
T sharedTouchShift(const T& e, const T& g, double d0 = kTouchApproach) {
  const double ev = valueOf(e), gv = valueOf(g);
  if (!(gv > 0.0) || !(ev < d0) || !(ev < gv)) return T(0.0);
  const T eShare = ev >= 0.0 ? e : T(0.0);
  const T fade = 1.0 - eShare / d0;
  return (1.0 - eShare / g) * fade * fade * (d0 / 3.0);
}

template <class T>
struct NormalForce {
  T N, a, b;  ///< force and semi-axes along x (rolling) and lateral
};

/// Normal force and contact ellipse for curvature sums A (rolling direction), B (lateral) and
/// normal approach delta; r0 is the nominal wheel radius (Zhai's coefficient). delta must
/// exceed -kTouchMargin (the caller skips patches beyond the margin).
template <class T>
NormalForce<T> normalForce(NormalLaw law, const T& A, const T& B, const T& delta, double Estar,
                           double r0) {
  using std::pow;
  const HertzShape<T> hs = hertzShape(A, B, Estar);
  const T psi = touchContinuedPower(delta);
  NormalForce<T> f;
  if (law == NormalLaw::Zhai) {
    // OpenSees WheelRail: delta = G N^(2/3), G = 4.57e-8 r0^-0.149 (m, N); the ellipse is
    // the Hertz ellipse of that force.
    const double Gz = 4.57e-8 * std::pow(r0, -0.149);
    f.N = psi * std::pow(Gz, -1.5);
  } else {
    f.N = hs.CH * psi;
  }
  const T L = pow(3.0 * f.N / (4.0 * Estar * (A + B)), 1.0 / 3.0);
  f.a = hs.aFactor * L;
  f.b = hs.bFactor * L;
  return f;
}

}  // namespace wri
