#include "ContactKernel.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <cmath>
#include <limits>
#include <type_traits>

#include "Hertz.h"

namespace wri {

namespace {

template <class T>
using V18 = Eigen::Matrix<T, 18, 1>;
template <class T>
using V6 = Eigen::Matrix<T, 6, 1>;
template <class T>
using V3 = Eigen::Matrix<T, 3, 1>;

/// Profile value and derivatives at a (possibly AD) abscissa: the double derivatives at
/// x0 carry the first-order dependence on x (exact for first derivatives).
template <class T>
struct Jet {
  T f, f1, f2;
};
template <class T>
Jet<T> jetOf(const Profile::Value& v, const T& x) {
  const T dx = x - valueOf(x);
  return {v.f + v.f1 * dx, v.f1 + v.f2 * dx, v.f2 + v.f3 * dx};
}
template <class T>
Jet<T> jet(const Profile& p, const T& x) {
  return jetOf(p.eval(valueOf(x)), x);
}

/// Kinematics of the active portion (docs/contact-theory.md §2): virtual rail node by
/// linear (axial, torsion) and Hermite (bending) interpolation, and the pose of the wheel
/// in the canted rail-profile frame.
template <class T>
struct Pose {
  T x, xi, L;
  Eigen::Matrix<T, 6, 12> S;  ///< virtual rail node DOFs from the two rail nodes' DOFs
  V6<T> ur, vr;               ///< virtual rail node displacement / velocity
  T Yw, Zw, Yr, Zr;           ///< deformed wheel centre and rail axis (global y, z)
  T rhoR;                     ///< rail-profile frame angle in the side-local frame (incl. cant)
  /// Wheel body axes (forward, axle, up) in the rail-profile frame: Rx(-rhoR) Rz(psi) Rx(phi),
  /// psi the wheel's yaw relative to the rail's, phi its roll, both side-local (§3.5).
  Eigen::Matrix<T, 3, 3> M;
  T c0l, c0z;                 ///< wheel centre in the rail-profile frame
  T Opl, Opz;                 ///< rail-profile origin in the side-local frame
};

template <class T>
Pose<T> makePose(const ContactSetup& s, const SegmentGeometry& g, const V18<T>& u, const V18<T>& v) {
  using std::cos;
  using std::sin;
  Pose<T> p;
  const double XI = g.railI.x(), XJ = g.railJ.x();
  p.L = T(XJ - XI);
  p.x = g.xStation + u[0];
  p.xi = (p.x - XI) / (XJ - XI);
  const T& xi = p.xi;
  fillRailShape<T>(xi, p.L, p.S);
  p.ur = p.S * u.template segment<12>(6);
  p.vr = p.S * v.template segment<12>(6);
  const double m = s.side;
  p.Yw = g.wheel.y() + u[1];
  p.Zw = g.wheel.z() + u[2];
  p.Yr = (1.0 - xi) * g.railI.y() + xi * g.railJ.y() + p.ur[1];
  p.Zr = (1.0 - xi) * g.railI.z() + xi * g.railJ.z() + p.ur[2];
  const T rhoRail = m * p.ur[3];
  p.rhoR = rhoRail + s.cant;
  {
    const T psi = m * (u[5] - p.ur[5]), phi = m * u[3];
    const T cp = cos(psi), sp = sin(psi), cf = cos(phi), sf = sin(phi);
    const T cR = cos(p.rhoR), sR = sin(p.rhoR);
    p.M << cp, -sp * cf, sp * sf,
        cR * sp, cR * cp * cf + sR * sf, -cR * cp * sf + sR * cf,
        -sR * sp, -sR * cp * cf + cR * sf, sR * cp * sf + cR * cf;
  }
  const T cr = cos(rhoRail), sr = sin(rhoRail);
  // The irregularity moves the running surface, not the rail axis (the moment arm of the rail
  // forces stays the beam's): the profile origin at the moving station, exact in u_x through
  // the first derivative (docs/contact-theory.md §2.1).
  T Ys = p.Yr, Zs = p.Zr;
  if (s.irregularity) {
    const double x0 = valueOf(p.x);
    const RailIrregularity::Value d = s.irregularity->eval(x0);
    const T dx = p.x - x0;
    Ys += d.y + d.y1 * dx;
    Zs += d.z + d.z1 * dx;
  }
  p.Opl = m * Ys + cr * s.railOffset - sr * s.railTop;
  p.Opz = Zs + sr * s.railOffset + cr * s.railTop;
  const T dl = m * p.Yw - p.Opl, dz = p.Zw - p.Opz;
  const T cR = cos(p.rhoR), sR = sin(p.rhoR);
  p.c0l = cR * dl + sR * dz;
  p.c0z = -sR * dl + cR * dz;
  return p;
}

/// The overlap of one lateral strip of the wheel (the circle of radius r0 + F(s) at wheel
/// parameter s) with the rail, maximised over the angular position theta on the circle: the
/// yawed wheel's envelope (docs/contact-theory.md §3.5). theta = 0 is the lowest point in the
/// axle plane; the wheel point in body axes is b = (-r sin theta, wheelOffset + s, -r cos theta).
struct Envelope {
  GapSample e;           ///< G(s) = max_theta g(s, theta) and its s-derivatives (G'' with theta following)
  double theta = 0.0;    ///< the maximiser theta*(s)
  double gtt = -1.0;     ///< d2g/dtheta2 there (< 0)
  double gst = 0.0;      ///< d2g/ds dtheta there
  Profile::Value h;      ///< rail profile at the wheel point (last evaluation)
};

/// Newton on dg/dtheta = 0, always from theta = 0, so that theta*(s) is one function of the
/// strip and the state wherever it is asked for (search, peaks, region nodes). Safeguarded, as
/// g(theta) is far from quadratic where the rail is steep (a flange against the gauge face: its
/// maximum 25-40 mm ahead at 20 mrad): steps at most kThetaTrust, a step that lowers g or leaves
/// the rail profile is halved, a convex stretch is climbed by kThetaTrust. The last step, below
/// kThetaStep, is applied through the quadratic model, so that the values belong to theta* to
/// round-off without another rail evaluation. Without yaw theta* = 0 exactly and this is the
/// axle-plane search of earlier versions (one rail evaluation). A strip whose maximum lies
/// beyond kThetaMax (more than ~r0 kThetaMax = 92 mm ahead or behind) or that Newton cannot keep
/// on the rail profile is treated as off the rail.
constexpr double kThetaStep = 1e-9;
constexpr double kThetaMax = 0.2;
constexpr double kThetaTrust = 0.03;
constexpr double kEnterDepth = 0.5e-3;
constexpr double kThetaModel = 1e-3;
constexpr double kFarBelow = -1e-5;
constexpr int kThetaIterations = 30;
Envelope envelopeAt(const ContactSetup& s, const Pose<double>& p, double sw, const Profile::Value& F) {
  const Eigen::Matrix3d& M = p.M;
  const double q1 = s.wheelOffset + sw, r = s.r0 + F.f, r1 = F.f1, r2 = F.f2;
  Envelope out;
  double th = 0.0, thPrev = 0.0, gPrev = -std::numeric_limits<double>::infinity();
  bool havePrev = false;
  // Rows 1 (lateral) and 2 (vertical) of M; every body vector is (-a sin, b, -a cos) or its
  // theta-derivatives, so each coordinate is a combination of these with sin and cos.
  const double L0 = M(1, 0), L1 = M(1, 1), L2 = M(1, 2), Z0 = M(2, 0), Z1 = M(2, 1), Z2 = M(2, 2);
  for (int it = 0; it < kThetaIterations; ++it) {
    const double c = th == 0.0 ? 1.0 : std::cos(th), sn = th == 0.0 ? 0.0 : std::sin(th);
    // L(b) for b = (-a sn, q, -a c) and for its theta-derivative (-a c, 0, a sn):
    const double Lsc = L0 * sn + L2 * c, Zsc = Z0 * sn + Z2 * c;  // the (sin, cos) part
    const double Lcs = L0 * c - L2 * sn, Zcs = Z0 * c - Z2 * sn;  // its theta-derivative part
    const double l = p.c0l + L1 * q1 - r * Lsc, z = p.c0z + Z1 * q1 - r * Zsc;
    out.theta = th;
    if (l < s.rail->xmin || l > s.rail->xmax) {
      if (havePrev) {  // overshot off the profile: back towards the last on-rail iterate
        th = 0.5 * (th + thPrev);
        continue;
      }
      // The axle-plane point hangs beside the rail profile (a flange tip beside the gauge
      // face): with yaw the strip's points ahead or behind move across it, so Newton starts
      // where the strip enters the profile, kEnterDepth inside (lateral position linear in
      // theta there to ~r theta^2 |M12|).
      const double Lt0 = -r * L0;
      const double target = l < s.rail->xmin ? s.rail->xmin + kEnterDepth : s.rail->xmax - kEnterDepth;
      const double th1 = Lt0 != 0.0 ? (target - l) / Lt0 : 0.0;
      if (it == 0 && Lt0 != 0.0 && std::fabs(th1) < kThetaMax) {
        th = th1;
        continue;
      }
      break;
    }
    const Profile::Value h = s.rail->eval(l);
    const double g = h.f - z;
    if (havePrev && g < gPrev && std::fabs(th - thPrev) > 1e-7) {  // overshot: halve the step
      th = 0.5 * (th + thPrev);
      continue;
    }
    out.h = h;
    // b_s = (-r1 sn, 1, -r1 c), b_ss = (-r2 sn, 0, -r2 c), b_t = (-r c, 0, r sn),
    // b_tt = (r sn, 0, r c), b_st = (-r1 c, 0, r1 sn).
    const double Ls = L1 - r1 * Lsc, Zs = Z1 - r1 * Zsc, Lt = -r * Lcs, Zt = -r * Zcs;
    GapSample& e = out.e;
    e.onRail = true;
    e.g = g;
    e.g1 = h.f1 * Ls - Zs;
    e.g2 = h.f2 * Ls * Ls - r2 * (h.f1 * Lsc - Zsc);
    const double gt = h.f1 * Lt - Zt;
    out.gtt = h.f2 * Lt * Lt + r * (h.f1 * Lsc - Zsc);
    out.gst = h.f2 * Ls * Lt - r1 * (h.f1 * Lcs - Zcs);
    const double dth = out.gtt < 0.0 ? std::clamp(-gt / out.gtt, -kThetaTrust, kThetaTrust)
                                     : std::copysign(kThetaTrust, gt);
    // Converged; or far below any patch (the search's floor is -1.7 um) with a step small enough
    // for the quadratic model to be exact to ~1e-9 m: that strip's overlap only has to be known
    // to be low (most strips of the profile; it saves the second rail evaluation there).
    if (out.gtt < 0.0 && (std::fabs(dth) < kThetaStep ||
                          (std::fabs(dth) < kThetaModel && g + 0.5 * gt * dth < kFarBelow))) {
      e.g += 0.5 * gt * dth;
      e.g1 += out.gst * dth;
      out.theta = th + dth;
      e.g2 -= out.gst * out.gst / out.gtt;  // G'' = g_ss - g_st^2 / g_tt (theta follows s)
      return out;
    }
    if (!(std::fabs(th + dth) < kThetaMax)) break;  // no maximum within reach
    thPrev = th;
    gPrev = g;
    havePrev = true;
    th += dth;
  }
  out.e = GapSample{};
  out.e.g = -1.0;
  return out;
}

/// A wheel point at parameter sw (double or AD) and the double theta* of its strip, with the
/// state dependence of theta* from one Newton step in AD (implicit function theorem): its
/// rail-frame coordinates (x ahead of the wheel centre, lateral l, height z) follow theta*; the
/// overlap g is taken at theta* fixed (envelope theorem: dg/dtheta = 0 there).
template <class T>
struct WheelPoint {
  T x, l, z;   ///< rail-frame position relative to the rail-profile origin (x: to the wheel centre)
  T g;         ///< overlap h(l) - z
  T gs;        ///< dG/ds with theta* following the state
  T theta;     ///< theta* with its derivatives
  Jet<T> h;    ///< rail profile at l
  bool onRail = false;
};
/// The common part of both forms: given the point at theta* fixed (l0, z0, the rail there and
/// the theta-derivatives Lt, Zt of its coordinates), theta* with its AD step, the point moved
/// with it, the overlap at theta* fixed and the rail at the moved point; slope0, the rail's
/// slope at the fixed point (for the overlap's s-derivative). Returns theta* - value.
template <class T>
T followTheta(WheelPoint<T>& w, const Profile::Value& hv, const T& l0, const T& z0, const T& Lt, const T& Zt,
              const Envelope& ev, T& slope0) {
  const Jet<T> h0 = jetOf(hv, l0);
  slope0 = h0.f1;
  const T gt = h0.f1 * Lt - Zt;
  w.theta = ev.theta - (gt - valueOf(gt)) / ev.gtt;
  const T dth = w.theta - ev.theta;  // value 0: only its derivatives matter
  w.l = l0 + valueOf(Lt) * dth;
  w.z = z0 + valueOf(Zt) * dth;
  w.g = h0.f - z0;
  w.h = jetOf(hv, w.l);
  return dth;
}

template <class T, class S>
WheelPoint<T> wheelPointAt(const ContactSetup& s, const Pose<T>& p, const S& sw, const Jet<T>& F,
                           const Envelope& ev) {
  WheelPoint<T> w;
  const double th = ev.theta, c = std::cos(th), sn = std::sin(th);
  const T q1 = s.wheelOffset + sw, r = s.r0 + F.f;
  const Eigen::Matrix<T, 3, 1> b(-r * sn, q1, -r * c), bs(-F.f1 * sn, T(1.0), -F.f1 * c), bt(-r * c, T(0.0), r * sn);
  const T l0 = p.c0l + p.M.row(1).dot(b), z0 = p.c0z + p.M.row(2).dot(b), x0 = p.M.row(0).dot(b);
  if (valueOf(l0) < s.rail->xmin || valueOf(l0) > s.rail->xmax) {
    w.x = x0;
    w.l = l0;
    w.z = z0;
    w.g = T(-1.0);
    w.gs = T(0.0);
    w.theta = T(th);
    return w;
  }
  w.onRail = true;
  const Profile::Value hv = s.rail->eval(valueOf(l0));
  T slope0;
  const T dth = followTheta(w, hv, l0, z0, T(p.M.row(1).dot(bt)), T(p.M.row(2).dot(bt)), ev, slope0);
  w.x = x0 + valueOf(p.M.row(0).dot(bt)) * dth;
  w.gs = slope0 * p.M.row(1).dot(bs) - p.M.row(2).dot(bs) + ev.gst * dth;
  return w;
}

/// The same at a fixed (double) wheel parameter: the body vectors are constants, so each
/// coordinate is three AD-by-double products (the region nodes, peaks and valleys; half the
/// AD work of the general form). withSlope: also dG/ds (peaks).
template <class T>
WheelPoint<T> wheelPointFixed(const ContactSetup& s, const Pose<T>& p, double sw, const Profile::Value& F,
                              const Envelope& ev, bool withSlope) {
  WheelPoint<T> w;
  const double th = ev.theta, c = std::cos(th), sn = std::sin(th);
  const double r = s.r0 + F.f;
  const double b[3] = {-r * sn, s.wheelOffset + sw, -r * c}, bt[3] = {-r * c, 0.0, r * sn};
  auto row = [&](int i, const double* v) { return T(p.M(i, 0) * v[0] + p.M(i, 1) * v[1] + p.M(i, 2) * v[2]); };
  const T l0 = p.c0l + row(1, b), z0 = p.c0z + row(2, b);
  w.l = l0;
  w.z = z0;
  if (valueOf(l0) < s.rail->xmin || valueOf(l0) > s.rail->xmax) {
    w.g = T(-1.0);
    w.gs = T(0.0);
    w.theta = T(th);
    return w;
  }
  w.onRail = true;
  const Profile::Value hv = s.rail->eval(valueOf(l0));
  T slope0;
  const T dth = followTheta(w, hv, l0, z0, row(1, bt), row(2, bt), ev, slope0);
  if (withSlope) {
    const double bs[3] = {-F.f1 * sn, 1.0, -F.f1 * c};
    w.gs = slope0 * row(1, bs) - row(2, bs) + ev.gst * dth;
  } else {
    w.gs = T(0.0);
  }
  return w;
}

/// The overlap at a region node s (fixed) and the curvature sum B (docs/contact-theory.md §3)
/// with the rail's curvature at the moving rail point.
template <class T>
struct StripValue {
  T g, B;
  bool onRail;
};
template <class T>
StripValue<T> stripAt(const ContactSetup& s, const Pose<T>& p, double sw, const Profile::Value& F,
                      const Envelope& ev) {
  if (!ev.e.onRail) return {T(-1.0), T(0.0), false};
  T g;
  Jet<T> h;
  if constexpr (std::is_same_v<T, double>) {
    // The double pose is the envelope's own: its values, no second rail evaluation.
    (void)p;
    g = ev.e.g;
    h = {ev.h.f, ev.h.f1, ev.h.f2};
  } else {
    const WheelPoint<T> w = wheelPointFixed<T>(s, p, sw, F, ev, false);
    if (!w.onRail) return {T(-1.0), T(0.0), false};
    g = w.g;
    h = w.h;
  }
  const double cw = 1.0 / std::sqrt(1.0 + F.f1 * F.f1);
  using std::sqrt;
  const T cg = 1.0 / sqrt(1.0 + h.f1 * h.f1);
  return {g, 0.5 * (-F.f2 * cw * cw * cw - h.f2 * cg * cg * cg), true};
}

/// Patch region (docs/contact-theory.md §3.3): the part of a peak above g_peak - eps e (eps = 1/2
/// makes it the Hertz contact width of a circular patch), sampled on fixed nodes kNodeStep
/// apart within kWindow of the peak (weight 1 up to kFlatWindow, then a C1 taper to 0); the
/// patch sits at the weights' centroid and takes their mean curvature B.
constexpr double kRegionFraction = 0.5;
constexpr double kNodeStep = 0.5e-3;
constexpr double kFlatWindow = 5e-3;
constexpr double kWindow = 7e-3;
/// A patch's lateral curvature sum is held above this fraction of the one its region's width
/// implies (conformal contact: Hertz would make the ellipse wider than the region).
constexpr double kConformalCap = 0.5;
/// Below about this many nodes' worth of weight the peak point itself takes over (a patch
/// smaller than the node spacing is the point of Hertz's theory).
constexpr double kPointNodes = 3.0;

template <class T>
T windowTaper(const T& t) {
  const double a = std::fabs(valueOf(t));
  if (a <= kFlatWindow) return T(1.0);
  if (a >= kWindow) return T(0.0);
  const T x = ((valueOf(t) < 0 ? T(-t) : t) - kFlatWindow) / (kWindow - kFlatWindow);
  const T y = 1.0 - x * x;
  return y * y;
}

/// Conformal contact: B below this fraction of A is held there (Hertz needs B > 0).
constexpr double kMinCurvatureRatio = 1e-3;
/// Peaks kept by the search: at most this far below touching (with the steepest flank's
/// cos of the contact angle, no kept peak below it can reach the first-touch margin).
constexpr double kPeakFloor = -10.0 * kTouchMargin;

template <class T>
struct Region {
  T sBar, B;      ///< centroid and mean lateral curvature sum
  bool regional;  ///< false: no weight at all (the peak point's values are used)
};

/// A patch's region (docs/contact-theory.md §3.3) for peak k with share e_k > 0: weights on
/// the fixed nodes (wheel profile tabulated in nodeF_ from index nodeM0_), centroid, mean
/// curvature and the conformal cap.
template <class T>
Region<T> patchRegion(const ContactSetup& s_, const std::vector<Profile::Value>& nodeF_, int nodeM0_,
                      const Pose<T>& p, const Pose<double>& pd, const OverlapPeaks& peaks, int k,
                      const T* gPeak, const T* gValley, const T* e, const T* sw, const Envelope& evPeak) {
  // docs/contact-theory.md §3.3. Called only for e_k > 0.
  using std::sqrt;
  const int np = peaks.n;
  Region<T> out{sw[k], T(0.0), false};
    const T cut = gPeak[k] - kRegionFraction * e[k];
    const double cutd = valueOf(cut), s0 = peaks.s[k];
    const Profile& w = *s_.wheel;
    const int m0 = static_cast<int>(std::ceil((std::max(w.xmin, s0 - kWindow)) / kNodeStep));
    const int m1 = static_cast<int>(std::floor((std::min(w.xmax, s0 + kWindow)) / kNodeStep));
    T sumW(0.0), sumWs(0.0), sumWss(0.0), sumWB(0.0);
    // Walk out from the peak on both sides: past a node at or below the cut, the overlap
    // reachable from the peak stays below it (the valley rule below), so the walk stops.
    const int mc = static_cast<int>(std::lround(s0 / kNodeStep));
    for (int dir = -1; dir <= 1; dir += 2) {
      for (int m = dir < 0 ? std::min(mc, m1) : std::max(mc + 1, m0); dir < 0 ? m >= m0 : m <= m1; m += dir) {
        const double sm = m * kNodeStep;
        const Profile::Value& Fm = nodeF_[m - nodeM0_];
        const Envelope ev = envelopeAt(s_, pd, sm, Fm);
        const StripValue<double> sd = stripAt<double>(s_, pd, sm, Fm, ev);
        // The overlap reachable from the peak without going below it: a neighbour's region
        // beyond a valley counts only up to the valley's level (continuous as valleys move).
        double reachd = sd.g;
        int limiting = -1;
        for (int j = 0; j + 1 < np; ++j) {
          const bool between = sm < s0 ? (j < k && peaks.sValley[j] > sm) : (j >= k && peaks.sValley[j] < sm);
          if (between && valueOf(gValley[j]) < reachd) {
            reachd = valueOf(gValley[j]);
            limiting = j;
          }
        }
        if (!(reachd > cutd)) break;
        T reach, B;
        if constexpr (std::is_same_v<T, double>) {
          reach = limiting < 0 ? sd.g : gValley[limiting];
          B = sd.B;
        } else {
          const StripValue<T> st = stripAt<T>(s_, p, sm, Fm, ev);
          reach = limiting < 0 ? st.g : gValley[limiting];
          B = st.B;
        }
        // Squared, so that a node entering the region does so with zero slope (C1 sum).
        const T over = reach - cut;
        const T wm = over * over / (kRegionFraction * e[k]) * windowTaper<T>(T(sm - sw[k]));
        sumW += wm;
        sumWs += wm * sm;
        sumWss += wm * (sm - s0) * (sm - s0);
        sumWB += wm * B;
      }
    }
    const T full = kPointNodes * kRegionFraction * e[k];
    const T lack = valueOf(sumW) < valueOf(full) ? T(1.0 - sumW / full) : T(0.0);
    const T W0 = kRegionFraction * e[k] * lack * lack;
    // The point's own curvature, for the share W0.
    const Jet<T> F0 = jet(*s_.wheel, sw[k]);
    const Jet<T> h0 = wheelPointAt<T>(s_, p, sw[k], F0, evPeak).h;
    const T cw0 = 1.0 / sqrt(1.0 + F0.f1 * F0.f1), cg0 = 1.0 / sqrt(1.0 + h0.f1 * h0.f1);
    const T B0 = 0.5 * (-F0.f2 * cw0 * cw0 * cw0 - h0.f2 * cg0 * cg0 * cg0);
    const T total = W0 + sumW;
    if (valueOf(total) > 0.0) {
      out.sBar = (W0 * sw[k] + sumWs) / total;
      out.B = (W0 * B0 + sumWB) / total;
      out.regional = true;
      // Conformal patches: the ellipse is no wider than the region (docs/contact-theory.md
      // §3.3). A parabolic overlap of depth e whose top eps e spans +-l has the s-curvature
      // eps e / l^2, and with these weights l^2 = 7 var(s); the node spacing's own h^2/12
      // keeps small regions' variance honest. Below kConformalCap of that, B rises smoothly to it.
      const T ds0 = out.sBar - s0;
      const T var = (W0 * (sw[k] - s0) * (sw[k] - s0) + sumWss) / total - ds0 * ds0 + kNodeStep * kNodeStep / 12.0;
      const T Breg = kConformalCap * 0.5 * kRegionFraction * e[k] / (7.0 * var) * cg0 * cg0 * cg0;
      if (valueOf(out.B) < valueOf(Breg)) out.B = out.B + (Breg - out.B) * (Breg - out.B) / Breg;
    }
  return out;
}

}  // namespace

double railOriginForGauge(const Profile& rail, double cant, double gauge, double depth) {
  double zmax = -1e9;
  for (double u = rail.xmin; u <= rail.xmax; u += 1e-6) {
    const Profile::Value h = rail.eval(u);
    zmax = std::max(zmax, u * std::sin(cant) + h.f * std::cos(cant));
  }
  for (double u = rail.xmin; u <= 0.0; u += 1e-7) {
    const Profile::Value h = rail.eval(u);
    if (u * std::sin(cant) + h.f * std::cos(cant) >= zmax - depth)
      return 0.5 * gauge - (u * std::cos(cant) - h.f * std::sin(cant));
  }
  return 0.5 * gauge;
}

ContactKernel::ContactKernel(ContactSetup s) : s_(std::move(s)), kalker_(s_.nu) {
  Estar_ = s_.E / (2.0 * (1.0 - s_.nu * s_.nu));
  G_ = s_.E / (2.0 * (1.0 + s_.nu));
  // The wheel profile at the search grid and at the region nodes does not depend on the
  // state: evaluated once (half the cost of a search).
  const Profile& w = *s_.wheel;
  const int n = std::max(8, static_cast<int>((w.xmax - w.xmin) / s_.searchStep) + 1);
  const double ds = (w.xmax - w.xmin) / (n - 1);
  gridF_.resize(n);
  for (int i = 0; i < n; ++i) gridF_[i] = w.eval(i == n - 1 ? w.xmax : w.xmin + i * ds);
  nodeM0_ = static_cast<int>(std::ceil(w.xmin / kNodeStep));
  const int m1 = static_cast<int>(std::floor(w.xmax / kNodeStep));
  nodeF_.resize(std::max(0, m1 - nodeM0_ + 1));
  for (int m = nodeM0_; m <= m1; ++m) nodeF_[m - nodeM0_] = w.eval(m * kNodeStep);
}

Eigen::Matrix<double, 6, 12> ContactKernel::shapeMatrix(const SegmentGeometry& g, const Vec18& u) const {
  return makePose<double>(s_, g, u, Vec18::Zero()).S;
}

Eigen::Matrix<double, 6, 12> ContactKernel::shapeSlope(const SegmentGeometry& g, const Vec18& u,
                                                       Eigen::Matrix<double, 6, 12>* S) const {
  using Dual = Eigen::AutoDiffScalar<Eigen::Matrix<double, 1, 1>>;
  const Pose<double> p = makePose<double>(s_, g, u, Vec18::Zero());
  const Dual xi(p.xi, 1, 0);
  Eigen::Matrix<Dual, 6, 12> Sd;
  fillRailShape<Dual>(xi, Dual(p.L), Sd);
  Eigen::Matrix<double, 6, 12> dS;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 12; ++j) {
      dS(i, j) = Sd(i, j).derivatives()[0] / p.L;
      if (S) (*S)(i, j) = Sd(i, j).value();
    }
  return dS;
}

OverlapPeaks ContactKernel::search(const SegmentGeometry& g, const Vec18& u) const {
  const Pose<double> p = makePose<double>(s_, g, u, Vec18::Zero());
  const Profile& w = *s_.wheel;
  // Grid over the whole wheel profile, no warm start: the S1002/UIC60 contact point jumps
  // (docs/contact-geometry.md), and a new patch may appear anywhere. Each strip is the yawed
  // wheel's envelope (§3.5).
  const int n = static_cast<int>(gridF_.size());
  auto strip = [&](double sw, const Profile::Value& F) { return envelopeAt(s_, p, sw, F).e; };
  auto gapAt = [&](double sw) { return strip(sw, s_.wheel->eval(sw)); };
  auto gridAt = [&](int i, double sw) { return strip(sw, gridF_[i]); };
  OverlapPeaks peaks = findOverlapPeaks(gapAt, gridAt, w.xmin, w.xmax, n, kPeakFloor);
  lastClearance_ = std::isfinite(peaks.gMax) ? -peaks.gMax : std::numeric_limits<double>::infinity();
  return peaks;
}

double ContactKernel::touchingShift(const SegmentGeometry& g) const {
  // Newton on the wheel's vertical displacement until the largest overlap is zero: g moves
  // with the wheel height by -cos(angle of the rail frame) at every s, so 2-3 steps suffice.
  Vec18 u = Vec18::Zero();
  const Pose<double> p0 = makePose<double>(s_, g, u, u);
  const double slope = std::cos(p0.rhoR);
  for (int it = 0; it < 20; ++it) {
    const OverlapPeaks pk = search(g, u);
    if (!std::isfinite(pk.gMax)) return 0.0;  // nowhere over the rail: nothing to seat on
    const double dz = pk.gMax / slope;
    u[2] += dz;
    if (std::fabs(dz) < 1e-13) break;
  }
  return -u[2];
}

namespace {

// Each peak's wheel parameter s* with its implicit dependence on the state (G'(s*) = 0: one
// Newton step in AD; a peak at the end of the range stays there), the overlaps at the peaks and
// valleys, and the overlap e shared out between neighbouring peaks (docs/contact-theory.md §3.2).
template <class T>
void peakOverlaps(const ContactSetup& s_, const Pose<T>& p, const Pose<double>& pd, const OverlapPeaks& peaks,
                  T* sw, T* gPeak, T* gValley, T* e, Envelope* evPeak) {
  const int np = peaks.n;
  for (int k = 0; k < np; ++k) {
    const double s0 = peaks.s[k];
    const Profile::Value F0 = s_.wheel->eval(s0);
    evPeak[k] = envelopeAt(s_, pd, s0, F0);
    const WheelPoint<T> wp = wheelPointFixed<T>(s_, p, s0, F0, evPeak[k], !peaks.boundary[k]);
    gPeak[k] = wp.onRail ? wp.g : T(-1.0);
    // value stays s0 (G'(s0) = 0 to round-off)
    sw[k] = peaks.boundary[k] || !wp.onRail ? T(s0) : T(s0 - (wp.gs - valueOf(wp.gs)) / evPeak[k].e.g2);
    if (k + 1 < np) {
      if (peaks.valleyOffRail[k]) {
        gValley[k] = T(-1.0);
      } else {
        const double sv = peaks.sValley[k];
        const Profile::Value Fv = s_.wheel->eval(sv);
        const Envelope ev = envelopeAt(s_, pd, sv, Fv);
        const WheelPoint<T> wv = wheelPointFixed<T>(s_, p, sv, Fv, ev, false);
        gValley[k] = wv.onRail ? wv.g : T(-1.0);
      }
    }
  }
  shareOverlap(0, np - 1, gPeak, gValley, peaks.valleyOffRail, T(0.0), T(0.0), e);
}

// The pose in double (the pose itself when T is double).
template <class T>
Pose<double> poseInDouble(const ContactSetup& s_, const SegmentGeometry& g, const Pose<T>& p,
                          const Eigen::Matrix<T, 18, 1>& u, const Eigen::Matrix<T, 18, 1>& v) {
  if constexpr (std::is_same_v<T, double>) {
    return p;
  } else {
    Vec18 ud, vd;
    for (int i = 0; i < 18; ++i) {
      ud[i] = valueOf(u[i]);
      vd[i] = valueOf(v[i]);
    }
    return makePose<double>(s_, g, ud, vd);
  }
}

template <class T>
struct PatchGeometry {
  V3<T> P, nv, t1, t2;  ///< contact point, normal, longitudinal and lateral tangents (global)
  T rr;                 ///< rolling radius at the patch
  NormalForce<T> nf;
};

// A patch's point and frame, rail frame -> side-local -> global, its curvature sums
// (docs/contact-theory.md §3, the region's lateral one when it has a region) and its normal force.
template <class T>
PatchGeometry<T> patchGeometry(const ContactSetup& s_, double Estar_, const Pose<T>& p, double m, const T& cR,
                               const T& sR, const T& wx, const T& uw, const Jet<T>& h, const T& cg, const Jet<T>& F,
                               bool regional, const T& Bbar, const T& delta) {
  using std::sqrt;
  // Contact point, normal and lateral tangent: rail frame -> side-local -> global.
  const T Pl = p.Opl + cR * uw - sR * h.f, Pz = p.Opz + sR * uw + cR * h.f;
  const T nl = cg * (-cR * h.f1 - sR), nz = cg * (-sR * h.f1 + cR);
  const T tl = cg * (cR - sR * h.f1), tz = cg * (sR + cR * h.f1);
  // (t1, t2, n) right-handed on both sides (t2 = n x t1), as Kalker's spin sign requires.
  const V3<T> P(p.x + wx, m * Pl, Pz), nv(T(0.0), m * nl, nz), t2(T(0.0), tl, m * tz);
  const V3<T> t1(T(1.0), T(0.0), T(0.0));
  // Curvature sums (docs/contact-theory.md §3).
  const T rr = s_.r0 + F.f;
  const T cw = 1.0 / sqrt(1.0 + F.f1 * F.f1);
  const T A = 0.5 * cw / rr;
  T B = regional ? Bbar : T(0.5 * (-F.f2 * cw * cw * cw - h.f2 * cg * cg * cg));
  if (valueOf(B) < kMinCurvatureRatio * valueOf(A)) B = kMinCurvatureRatio * A;
  return PatchGeometry<T>{P, nv, t1, t2, rr, normalForce(s_.normal, A, B, delta, Estar_, s_.r0)};
}

template <class T>
struct PatchCreepState {
  CreepForces<T> cf{T(0.0), T(0.0), T(0.0)};
  T xix{0.0}, xiy{0.0}, spin{0.0};
};

// A patch's creepages from the relative velocity of the wheel's and the rail's material points
// at P, and its creep forces (docs/contact-theory.md §4); with `damping` (double only) the
// exact damping of the creep law added (§4.1). Nothing when not rolling or not loaded.
template <class T>
PatchCreepState<T> patchCreep(const ContactSetup& s_, const KalkerTable& kalker_, double G_, const SegmentGeometry& g,
                              const Eigen::Matrix<T, 18, 1>& u, const Eigen::Matrix<T, 18, 1>& v, const V6<T>& vr,
                              const V3<T>& Cw, const V3<T>& Or, const V3<T>& P, const V3<T>& t1, const V3<T>& t2,
                              const V3<T>& nv, const NormalForce<T>& nf, DampingBlocks* damping) {
  using std::cos;
  using std::sin;
  PatchCreepState<T> r;
  if (g.rolling && s_.V > 0.0 && s_.creep != CreepLaw::None && valueOf(nf.N) > 0.0) {
    const V6<T> vw = v.template head<6>();
    const T Omega = s_.V / s_.r0 + vw[4];
    const T phw = u[3], psw = u[5];
    const V3<T> axle(-sin(psw) * cos(phw), cos(psw) * cos(phw), sin(phw));
    const V3<T> ww = Omega * axle + V3<T>(vw[3], T(0.0), vw[5]);
    const V3<T> vW = V3<T>(s_.V + vw[0], vw[1], vw[2]) + ww.cross(P - Cw);
    const V3<T> wr = vr.template tail<3>();
    const V3<T> vR = vr.template head<3>() + wr.cross(P - Or);
    const V3<T> dv = vW - vR;
    r.xix = dv.dot(t1) / s_.V;
    r.xiy = dv.dot(t2) / s_.V;
    r.spin = (ww - wr).dot(nv) / s_.V;
    const KalkerCoefficients<T> kc = kalker_.at(nf.a, nf.b);
    r.cf = creepForces(s_.creep, kc, nf.N, nf.a, nf.b, G_, s_.mu, s_.polach2005, s_.V, r.xix, r.xiy, r.spin);
    if constexpr (std::is_same_v<T, double>) {
      if (damping) {
        const PatchFrame fr{P, Cw, Or, t1, t2, nv, axle};
        PatchCreep pc;
        pc.law = s_.creep;
        pc.kc = kc;
        pc.N = nf.N;
        pc.a = nf.a;
        pc.b = nf.b;
        pc.G = G_;
        pc.mu = s_.mu;
        pc.polach2005 = s_.polach2005;
        pc.V = s_.V;
        pc.xix = r.xix;
        pc.xiy = r.xiy;
        pc.spin = r.spin;
        addPatchDamping(fr, pc, damping->dRw, damping->dRr);
      }
    }
  }
  return r;
}

// A geometry quantity in the creep's scalar type: the same value and displacement derivatives,
// zero rate derivatives (directions kGeometryDirections.. of AD, Scalar.h) — the numbers the
// wider type would have carried, computed once.
template <class TC, class TG>
TC widen(const TG& x) {
  if constexpr (std::is_same_v<TC, TG>) {
    return x;
  } else {
    typename TC::DerType d = TC::DerType::Zero();
    d.template head<kGeometryDirections>() = x.derivatives();
    return TC(x.value(), d);
  }
}
template <class TC, class TG, int R, int C>
Eigen::Matrix<TC, R, C> widen(const Eigen::Matrix<TG, R, C>& x) {
  if constexpr (std::is_same_v<TC, TG>) {
    return x;
  } else {
    Eigen::Matrix<TC, R, C> out;
    for (int i = 0; i < R; ++i)
      for (int j = 0; j < C; ++j) out(i, j) = widen<TC>(x(i, j));
    return out;
  }
}

// A patch into the result's table. Every patch acts; more than kMaxPatches (not met on the
// built-in profiles) are not all reported: the one with the smallest force gives way.
void storePatch(ContactResult& out, const PatchInfo& pi) {
  int slot = out.nPatches < kMaxPatches ? out.nPatches++ : -1;
  if (slot < 0) {
    slot = 0;
    for (int j = 1; j < kMaxPatches; ++j)
      if (out.patch[j].N < out.patch[slot].N) slot = j;
    if (out.patch[slot].N >= pi.N) return;
  }
  out.patch[slot] = pi;
}

}  // namespace

template <class TG, class TC>
void ContactKernel::core(const SegmentGeometry& g, const Eigen::Matrix<TG, 18, 1>& uG,
                         const Eigen::Matrix<TG, 18, 1>& vG, const Eigen::Matrix<TC, 18, 1>& uC,
                         const Eigen::Matrix<TC, 18, 1>& vC, const OverlapPeaks& peaks, ContactResult& out,
                         Eigen::Matrix<TC, 18, 1>& R, Eigen::Matrix<TC, 6, 1>& Rw, Eigen::Matrix<TC, 6, 1>& Rr,
                         DampingBlocks* damping) const {
  using std::cos;
  using std::sin;
  using std::sqrt;
  using T = TG;  // the geometry's scalar; the creepages and forces below are in TC
  const Pose<T> p = makePose<T>(s_, g, uG, vG);
  // The rail's shape matrix and the virtual rail node's velocity in TC (its rate directions).
  const Eigen::Matrix<TC, 6, 12> SC = widen<TC>(p.S);
  V6<TC> vrC;
  if constexpr (std::is_same_v<TC, TG>) vrC = p.vr;
  else vrC = SC * vC.template segment<12>(6);
  out.xi = valueOf(p.xi);
  out.arm = Eigen::Vector3d(0.0, valueOf(p.Yw - p.Yr), valueOf(p.Zw - p.Zr));
  out.nPatches = 0;
  Rw.setZero();
  Rr.setZero();
  const double m = s_.side;
  const T cR = cos(p.rhoR), sR = sin(p.rhoR);
  const V3<T> Cw(p.x, p.Yw, p.Zw), Or(p.x, p.Yr, p.Zr);
  const V3<TC> CwC = widen<TC>(Cw), OrC = widen<TC>(Or);
  const int np = peaks.n;
  if (np == 0) {
    R.template head<6>() = Rw;
    R.template tail<12>() = SC.transpose() * Rr;
    return;
  }
  // The same pose in double: the strips' theta* and the region's nodes are found on it.
  const Pose<double> pd = poseInDouble(s_, g, p, uG, vG);
  // Contact parameters with their implicit dependence on the state (G'(s*) = 0, one Newton
  // step in AD; a peak at the end of the range stays there), and the overlap at each.
  T sw[kMaxPeaks], gPeak[kMaxPeaks], gValley[kMaxPeaks], e[kMaxPeaks];
  Envelope evPeak[kMaxPeaks];
  peakOverlaps(s_, p, pd, peaks, sw, gPeak, gValley, e, evPeak);
  for (int k = 0; k < np; ++k) {
    // No filter on e here: the normal approach delta = e cos(angle) is nearer zero than e when
    // e < 0, so a steep patch (a flange, cos 0.34) is within the first-touch continuation for
    // e down to -kTouchMargin / cos; the search's floor keeps every such peak, and the law's
    // approach (delta, less the shared-touch shift below) decides.
    // Patch position and lateral curvature from its region (docs/contact-theory.md §3.3).
    T sBar = sw[k], Bbar(0.0);
    bool regional = false;
    if (valueOf(e[k]) > 0.0) {
      const Region<T> reg = patchRegion(s_, nodeF_, nodeM0_, p, pd, peaks, k, gPeak, gValley, e, sw, evPeak[k]);
      sBar = reg.sBar;
      Bbar = reg.B;
      regional = reg.regional;
    }
    // The contact point on the wheel's envelope at s-bar: theta* there, off the axle plane by the
    // lead when the wheel yaws (§3.5).
    const Jet<T> F = jet(*s_.wheel, sBar);
    // (without a region, s-bar is the peak's own parameter: its envelope is the peak's)
    const Envelope evBar = regional ? envelopeAt(s_, pd, valueOf(sBar), s_.wheel->eval(valueOf(sBar))) : evPeak[k];
    const WheelPoint<T> wb = wheelPointAt<T>(s_, p, sBar, F, evBar);
    if (!wb.onRail) continue;  // the centroid of an on-rail region is on the rail (not met)
    const T uw = wb.l;
    const Jet<T> h = wb.h;
    const T cg = 1.0 / sqrt(1.0 + h.f1 * h.f1);  // cos of the contact angle in the rail frame
    const T delta = e[k] * cg;                   // approach along the normal (CM: not the vertical overlap)
    // A small share of a peak in a shared region starts its continuation lower, so that a patch
    // born inside the region starts from zero force (docs/contact-theory.md §3.2).
    const T shift = sharedTouchShift(e[k], gPeak[k]);
    const T lawDelta = valueOf(shift) > 0.0 ? T(delta - shift) : delta;
    if (!(valueOf(lawDelta) > -kTouchMargin)) continue;
    const PatchGeometry<T> pg = patchGeometry(s_, Estar_, p, m, cR, sR, wb.x, uw, h, cg, F, regional, Bbar, lawDelta);
    const V3<T> &P = pg.P, &nv = pg.nv;
    const T& rr = pg.rr;
    const NormalForce<T>& nf = pg.nf;
    // Creepages from the relative velocity of the material points at P (§4), in TC.
    const V3<TC> PC = widen<TC>(P), nvC = widen<TC>(nv), t1C = widen<TC>(pg.t1), t2C = widen<TC>(pg.t2);
    const NormalForce<TC> nfC{widen<TC>(nf.N), widen<TC>(nf.a), widen<TC>(nf.b)};
    const PatchCreepState<TC> pcs =
        patchCreep(s_, kalker_, G_, g, uC, vC, vrC, CwC, OrC, PC, t1C, t2C, nvC, nfC, damping);
    const CreepForces<TC>& cf = pcs.cf;
    const TC &xix = pcs.xix, &xiy = pcs.xiy, &spin = pcs.spin;
    const V3<TC> Fw = nfC.N * nvC + cf.Fx * t1C + cf.Fy * t2C;
    const V3<TC> Mp = cf.Mz * nvC;
    Rw.template head<3>() -= Fw;
    Rw.template tail<3>() -= (PC - CwC).cross(Fw) + Mp;
    Rr.template head<3>() += Fw;
    Rr.template tail<3>() += (PC - OrC).cross(Fw) + Mp;
    PatchInfo pi;
    pi.penetration = valueOf(gPeak[k]);
    pi.sharedPenetration = valueOf(e[k]);
    pi.normalApproach = valueOf(delta);
    pi.N = valueOf(nf.N);
    pi.Fx = valueOf(cf.Fx);
    pi.Fy = valueOf(cf.Fy);
    pi.Mz = valueOf(cf.Mz);
    pi.sWheel = valueOf(sBar);
    pi.lead = -valueOf(s_.r0 + F.f) * std::sin(valueOf(wb.theta));
    pi.uRail = valueOf(uw);
    pi.contactAngle = std::atan(valueOf(h.f1)) + valueOf(p.rhoR);
    pi.rollingRadius = valueOf(rr);
    pi.a = valueOf(nf.a);
    pi.b = valueOf(nf.b);
    pi.p0 = pi.a > 0 && pi.b > 0 ? 1.5 * pi.N / (M_PI * pi.a * pi.b) : 0.0;
    pi.xi_x = valueOf(xix);
    pi.xi_y = valueOf(xiy);
    pi.spin = valueOf(spin);
    for (int i = 0; i < 3; ++i) {
      pi.point[i] = valueOf(P[i]);
      pi.normal[i] = valueOf(nv[i]);
    }
    storePatch(out, pi);
  }
  // Largest normal force first (what the single-patch responses report).
  std::sort(out.patch, out.patch + out.nPatches, [](const PatchInfo& x, const PatchInfo& y) { return x.N > y.N; });
  R.template head<6>() = Rw;
  R.template tail<12>() = SC.transpose() * Rr;  // virtual work (Eq. 4)
}

ContactResult ContactKernel::evaluateForce(const SegmentGeometry& g, const Vec18& u, const Vec18& v,
                                           DampingBlocks* damping) const {
  ContactResult out;
  out.peaks = search(g, u);
  Vec18 R;
  Vec6 Rw, Rr;
  if (damping) *damping = DampingBlocks();
  core<double, double>(g, u, v, u, v, out.peaks, out, R, Rw, Rr, damping);
  out.R = R;
  out.Rw = Rw;
  out.Rr = Rr;
  return out;
}

ContactResult ContactKernel::evaluate(const SegmentGeometry& g, const Vec18& u, const Vec18& v) const {
  return evaluateForce(g, u, v, nullptr);
}

ContactResult ContactKernel::evaluate(const SegmentGeometry& g, const Vec18& u, const Vec18& v,
                                      DampingBlocks& damping) const {
  return evaluateForce(g, u, v, &damping);
}

ContactResult ContactKernel::evaluate(const SegmentGeometry& g, const Vec18& u, const Vec18& v,
                                      TangentMode mode, ContactTangent& t, double h,
                                      const OverlapPeaks* known) const {
  if (mode == TangentMode::CTS) {
    ContactResult out;
    out.peaks = known ? *known : search(g, u);
    const OverlapPeaks& peaks = out.peaks;
    // Directions q = [u_w; u_r; v_w; v_r] (Scalar.h). The rail nodes are seeded with
    // du_rail/dq_r = S⁺ = Sᵀ(S Sᵀ)⁻¹, so that u_r = S(xi) u_rail moves by e_k along q_r,k
    // (S S⁺ = I) while the wheel's directions keep u_rail fixed and carry the xi-dependence of
    // S(xi) themselves. The rail enters the contact only through u_r, so ∂R/∂u_rail =
    // (∂R/∂q_r) S: exact, with 24 directions instead of 36.
    const Eigen::Matrix<double, 6, 12> S = shapeMatrix(g, u);
    const Eigen::Matrix<double, 12, 6> Sp = S.transpose() * (S * S.transpose()).inverse();
    Eigen::Matrix<AD, 18, 1> ua, va, R;
    Eigen::Matrix<AD, 6, 1> Rw, Rr;
    for (int i = 0; i < 6; ++i) {
      ua[i] = AD(u[i], kDirections, i);
      va[i] = AD(v[i], kDirections, 12 + i);
    }
    for (int j = 0; j < 12; ++j) {
      Deriv du = Deriv::Zero(), dv = Deriv::Zero();
      du.segment<6>(6) = Sp.row(j).transpose();
      dv.segment<6>(18) = Sp.row(j).transpose();
      ua[6 + j] = AD(u[6 + j], du);
      va[6 + j] = AD(v[6 + j], dv);
    }
    // The geometry on the 12 displacement directions (their rates' are zero there).
    Eigen::Matrix<ADg, 18, 1> ug, vg;
    for (int i = 0; i < 18; ++i) {
      ug[i] = ADg(ua[i].value(), ua[i].derivatives().head<kGeometryDirections>());
      vg[i] = ADg(va[i].value());
    }
    core<ADg, AD>(g, ug, vg, ua, va, peaks, out, R, Rw, Rr);
    // Row of ∂/∂[u; v] (1 × 18 each) from the 24 directional derivatives.
    auto rows = [&S](const Deriv& d, auto&& du, auto&& dv) {
      du.template head<6>() = d.segment<6>(0).transpose();
      du.template tail<12>() = d.segment<6>(6).transpose() * S;
      dv.template head<6>() = d.segment<6>(12).transpose();
      dv.template tail<12>() = d.segment<6>(18).transpose() * S;
    };
    for (int i = 0; i < 18; ++i) {
      out.R[i] = R[i].value();
      rows(R[i].derivatives(), t.K.row(i), t.C.row(i));
    }
    for (int i = 0; i < 6; ++i) {
      out.Rw[i] = Rw[i].value();
      out.Rr[i] = Rr[i].value();
      rows(Rw[i].derivatives(), t.dRw_du.row(i), t.dRw_dv.row(i));
      rows(Rr[i].derivatives(), t.dRr_du.row(i), t.dRr_dv.row(i));
    }
    return out;
  }
  // Finite differences of the full evaluation (search included), docs/contact-theory.md §6.
  // Step rule: N ~ delta^1.5 has a third derivative ~ delta^-1.5, so a central difference
  // with h = 1e-3 * delta (the smallest patch's) has truncation ~ (h/delta)^2/6 ~ 2e-7 relative, while round-off
  // stays ~ eps/1e-3.
  const bool central = mode == TangentMode::PerturbCentral;
  ContactResult base = evaluate(g, u, v);
  // The step follows the smallest patch in contact: a second patch just past first touch
  // (approach ~1 um beside a 40 um one) is as nonlinear as its own approach says, while the
  // round-off of the large one stays ~eps |R| / (h |K|) ~ 1e-9 relative.
  double dmin = 0.0;
  for (int k = 0; k < base.nPatches; ++k)
    if (base.patch[k].normalApproach > 0.0 && (dmin == 0.0 || base.patch[k].normalApproach < dmin))
      dmin = base.patch[k].normalApproach;
  const double hu = h > 0 ? h : (dmin > 0 ? std::max(1e-11, (central ? 1e-3 : 1e-6) * dmin) : 1e-7);
  // Velocities: creep forces saturate within a creepage ~ 3 mu N / (G a b c) ~ N^(1/3) (a b ~
  // N^(2/3)), so the step shrinks with the patch below 10 kN (a 2 N patch needs 1/17 of it).
  // (the smallest patch's, as for the displacement step)
  double nmin = 0.0;
  for (int k = 0; k < base.nPatches; ++k)
    if (base.patch[k].N > 0.0 && (nmin == 0.0 || base.patch[k].N < nmin)) nmin = base.patch[k].N;
  const double creepScale = std::clamp(std::cbrt(nmin / 1e4), 1e-3, 1.0);
  const double hv = (central ? 1e-6 : 1e-8) * std::max(1.0, s_.V) * creepScale;
  for (int j = 0; j < 36; ++j) {
    const double step = j < 18 ? hu : hv;
    Vec18 up = u, vp = v;
    (j < 18 ? up[j] : vp[j - 18]) += step;
    ContactResult rp = evaluate(g, up, vp);
    Vec18 dR;
    Vec6 dRw, dRr;
    if (central) {
      Vec18 um = u, vm = v;
      (j < 18 ? um[j] : vm[j - 18]) -= step;
      ContactResult rm = evaluate(g, um, vm);
      dR = (rp.R - rm.R) / (2 * step);
      dRw = (rp.Rw - rm.Rw) / (2 * step);
      dRr = (rp.Rr - rm.Rr) / (2 * step);
    } else {
      dR = (rp.R - base.R) / step;
      dRw = (rp.Rw - base.Rw) / step;
      dRr = (rp.Rr - base.Rr) / step;
    }
    if (j < 18) {
      t.K.col(j) = dR;
      t.dRw_du.col(j) = dRw;
      t.dRr_du.col(j) = dRr;
    } else {
      t.C.col(j - 18) = dR;
      t.dRw_dv.col(j - 18) = dRw;
      t.dRr_dv.col(j - 18) = dRr;
    }
  }
  return base;
}

}  // namespace wri
