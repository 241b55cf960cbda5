#include "ContactKernel.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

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
Jet<T> jet(const Profile& p, const T& x) {
  const double x0 = valueOf(x);
  const Profile::Value v = p.eval(x0);
  const T dx = x - x0;
  return {v.f + v.f1 * dx, v.f1 + v.f2 * dx, v.f2 + v.f3 * dx};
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
  T rho;                      ///< wheel roll relative to the rail-profile frame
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
  p.rho = m * u[3] - p.rhoR;
  const T cr = cos(rhoRail), sr = sin(rhoRail);
  p.Opl = m * p.Yr + cr * s.railOffset - sr * s.railTop;
  p.Opz = p.Zr + sr * s.railOffset + cr * s.railTop;
  const T dl = m * p.Yw - p.Opl, dz = p.Zw - p.Opz;
  const T cR = cos(p.rhoR), sR = sin(p.rhoR);
  p.c0l = cR * dl + sR * dz;
  p.c0z = -sR * dl + cR * dz;
  return p;
}

/// Penetration g(s) and its first two derivatives along the wheel parameter (double).
struct GapEval {
  double g, g1, g2, u;
  bool onRail;
};

GapEval gap(const ContactSetup& s, const Pose<double>& p, double cr, double sr, double sw) {
  const Profile::Value F = s.wheel->eval(sw);
  const double q1 = s.wheelOffset + sw, q2 = -(s.r0 + F.f), dq2 = -F.f1, ddq2 = -F.f2;
  const double uw = p.c0l + cr * q1 - sr * q2;
  const double zw = p.c0z + sr * q1 + cr * q2;
  GapEval e{0, 0, 0, uw, false};
  if (uw < s.rail->xmin || uw > s.rail->xmax) {
    e.g = -1.0;
    return e;
  }
  e.onRail = true;
  const Profile::Value h = s.rail->eval(uw);
  const double uw1 = cr - sr * dq2, zw1 = sr + cr * dq2;
  const double uw2 = -sr * ddq2, zw2 = cr * ddq2;
  e.g = h.f - zw;
  e.g1 = h.f1 * uw1 - zw1;
  e.g2 = h.f2 * uw1 * uw1 + h.f1 * uw2 - zw2;
  return e;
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
}

Eigen::Matrix<double, 6, 12> ContactKernel::shapeMatrix(const SegmentGeometry& g, const Vec18& u) const {
  return makePose<double>(s_, g, u, Vec18::Zero()).S;
}

int ContactKernel::search(const SegmentGeometry& g, const Vec18& u, double sStar[2]) const {
  const Vec18 zero = Vec18::Zero();
  const Pose<double> p = makePose<double>(s_, g, u, zero);
  const double cr = std::cos(p.rho), sr = std::sin(p.rho);
  const Profile& w = *s_.wheel;
  // Grid over the wheel profile, then Newton on g'(s) = 0 at every local maximum: the
  // S1002/UIC60 contact point jumps, so no warm start from the previous solution.
  const int n = std::max(8, static_cast<int>((w.xmax - w.xmin) / s_.searchStep) + 1);
  const double ds = (w.xmax - w.xmin) / (n - 1);
  struct Cand {
    double s, g;
    int idx;
  };
  std::array<Cand, 8> cands{};
  int nc = 0;
  double gPrev2 = -1e300, gPrev = -1e300;
  static thread_local std::vector<double> gv, gb;
  gv.resize(n);
  gb.resize(n);
  for (int i = 0; i < n; ++i) {
    const double sw = w.xmin + i * ds;
    GapEval e = gap(s_, p, cr, sr, sw);
    // A maximum between grid points exceeds the grid value by at most |g''| ds^2 / 8.
    gv[i] = e.onRail ? e.g : -1e300;
    gb[i] = e.onRail ? e.g + 0.125 * ds * ds * std::fabs(e.g2) : -1e300;
    if (i >= 2 && gPrev >= gPrev2 && gPrev > gv[i] && gb[i - 1] > 0.0 && nc < 8)
      cands[nc++] = {w.xmin + (i - 1) * ds, gPrev, i - 1};
    gPrev2 = gPrev;
    gPrev = gv[i];
  }
  if (n >= 2 && gv[n - 1] > gv[n - 2] && gb[n - 1] > 0.0 && nc < 8)
    cands[nc++] = {w.xmax, gv[n - 1], n - 1};
  if (gv[0] > gv[1] && gb[0] > 0.0 && nc < 8) cands[nc++] = {w.xmin, gv[0], 0};
  {
    double gmax = -1e300;
    for (int i = 0; i < n; ++i) gmax = std::max(gmax, gv[i]);
    lastClearance_ = gmax > -1e299 ? -gmax : std::numeric_limits<double>::infinity();
  }
  // Refine each candidate: safeguarded Newton on g' in [s - ds, s + ds].
  int found = 0;
  std::array<Cand, 8> best{};
  for (int c = 0; c < nc; ++c) {
    double lo = std::max(w.xmin, cands[c].s - ds), hi = std::min(w.xmax, cands[c].s + ds);
    double sw = cands[c].s;
    for (int it = 0; it < 60; ++it) {
      GapEval e = gap(s_, p, cr, sr, sw);
      if (!e.onRail) break;
      if (e.g1 > 0) lo = sw;
      else hi = sw;
      double next = (e.g2 < 0) ? sw - e.g1 / e.g2 : 0.5 * (lo + hi);
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
      if (std::fabs(next - sw) < 1e-15) {
        sw = next;
        break;
      }
      sw = next;
    }
    // Polish to round-off: the contact angle and curvatures depend on s*, and the
    // perturbation tangent differentiates them.
    for (int it = 0; it < 2; ++it) {
      GapEval e = gap(s_, p, cr, sr, sw);
      if (!e.onRail || !(e.g2 < 0)) break;
      const double next = sw - e.g1 / e.g2;
      if (next > lo && next < hi) sw = next;
    }
    GapEval e = gap(s_, p, cr, sr, sw);
    if (e.onRail && e.g > 0.0) best[found++] = {sw, e.g, cands[c].idx};
  }
  for (int i = 1; i < found; ++i)  // insertion sort, largest penetration first (<= 8 items)
    for (int j = i; j > 0 && best[j].g > best[j - 1].g; --j) std::swap(best[j], best[j - 1]);
  if (found == 0) return 0;
  sStar[0] = best[0].s;
  int np = 1;
  // A second patch only if the gap closes (g < 0) between the two maxima.
  for (int k = 1; k < found && np < 2; ++k) {
    int i0 = std::min(best[0].idx, best[k].idx), i1 = std::max(best[0].idx, best[k].idx);
    bool separated = false;
    for (int i = i0; i <= i1; ++i)
      if (gv[i] < 0.0) separated = true;
    if (separated && std::fabs(best[k].s - best[0].s) > 2 * ds) sStar[np++] = best[k].s;
  }
  return np;
}

template <class T>
void ContactKernel::core(const SegmentGeometry& g, const Eigen::Matrix<T, 18, 1>& u,
                         const Eigen::Matrix<T, 18, 1>& v, int n, const double* sStar,
                         ContactResult& out, Eigen::Matrix<T, 18, 1>& R, Eigen::Matrix<T, 6, 1>& Rw,
                         Eigen::Matrix<T, 6, 1>& Rr) const {
  using std::cos;
  using std::pow;
  using std::sin;
  using std::sqrt;
  const Pose<T> p = makePose<T>(s_, g, u, v);
  out.xi = valueOf(p.xi);
  out.outside = out.xi < -1e-9 || out.xi > 1.0 + 1e-9;
  out.nPatches = n;
  Rw.setZero();
  Rr.setZero();
  const double m = s_.side;
  const T cr = cos(p.rho), sr = sin(p.rho);
  const T cR = cos(p.rhoR), sR = sin(p.rhoR);
  const V3<T> Cw(p.x, p.Yw, p.Zw), Or(p.x, p.Yr, p.Zr);
  for (int k = 0; k < n; ++k) {
    // Contact parameter with its implicit dependence on the state (g'(s*) = 0).
    const double s0 = sStar[k];
    const Profile::Value F0 = s_.wheel->eval(s0);
    T sw;
    {
      const double q1 = s_.wheelOffset + s0, q2 = -(s_.r0 + F0.f), dq2 = -F0.f1, ddq2 = -F0.f2;
      const T uw = p.c0l + cr * q1 - sr * q2;
      const T uw1 = cr - sr * dq2, zw1 = sr + cr * dq2;
      const Jet<T> h = jet(*s_.rail, uw);
      const T g1 = h.f1 * uw1 - zw1;
      const double g2 = valueOf(h.f2) * valueOf(uw1) * valueOf(uw1) +
                        valueOf(h.f1) * valueOf(-sr * ddq2) - valueOf(cr) * ddq2;
      sw = s0 - (g1 - valueOf(g1)) / g2;  // value stays s0 (g'(s0) = 0 to round-off)
    }
    const Jet<T> F = jet(*s_.wheel, sw);
    const T q1 = s_.wheelOffset + sw, q2 = -(s_.r0 + F.f);
    const T uw = p.c0l + cr * q1 - sr * q2;
    const T zw = p.c0z + sr * q1 + cr * q2;
    const Jet<T> h = jet(*s_.rail, uw);
    const T gap = h.f - zw;
    const T cg = 1.0 / sqrt(1.0 + h.f1 * h.f1);  // cos of the contact angle in the rail frame
    const T delta = gap * cg;                    // approach along the normal
    // Contact point, normal and lateral tangent: rail frame -> side-local -> global.
    const T Pl = p.Opl + cR * uw - sR * h.f, Pz = p.Opz + sR * uw + cR * h.f;
    const T nl = cg * (-cR * h.f1 - sR), nz = cg * (-sR * h.f1 + cR);
    const T tl = cg * (cR - sR * h.f1), tz = cg * (sR + cR * h.f1);
    // (t1, t2, n) right-handed on both sides (t2 = n x t1), as Kalker's spin sign requires.
    const V3<T> P(p.x, m * Pl, Pz), nv(T(0.0), m * nl, nz), t2(T(0.0), tl, m * tz);
    const V3<T> t1(T(1.0), T(0.0), T(0.0));
    // Curvatures (contact-mechanics.md §1.1).
    const T rr = s_.r0 + F.f;
    const T cw = 1.0 / sqrt(1.0 + F.f1 * F.f1);
    const T A = 0.5 * cw / rr;
    T B = 0.5 * (-F.f2 * cw * cw * cw - h.f2 * cg * cg * cg);
    bool clamped = false;
    if (valueOf(B) < 1e-3 * valueOf(A)) {
      B = T(1e-3 * valueOf(A));
      clamped = true;
    }
    HertzResult<T> hz = hertzFromPenetration(A, B, delta, Estar_);
    T N = hz.N, a = hz.a, b = hz.b;
    if (s_.normal == NormalLaw::Zhai) {
      const double Gz = 4.57e-8 * std::pow(s_.r0, -0.149);
      const T Nz = pow(delta / Gz, 1.5);
      const T scale = pow(Nz / N, 1.0 / 3.0);
      a = a * scale;
      b = b * scale;
      N = Nz;
    }
    // Creepages from the relative velocity of the material points at P (§2.1).
    CreepForces<T> cf{T(0.0), T(0.0), T(0.0)};
    T xix(0.0), xiy(0.0), spin(0.0);
    if (s_.V > 0.0 && s_.creep != CreepLaw::None) {
      const V6<T> vw = v.template head<6>();
      const T Omega = s_.V / s_.r0 + vw[4];
      const T phw = u[3], psw = u[5];
      const V3<T> axle(-sin(psw) * cos(phw), cos(psw) * cos(phw), sin(phw));
      const V3<T> ww = Omega * axle + V3<T>(vw[3], T(0.0), vw[5]);
      const V3<T> vW = V3<T>(s_.V + vw[0], vw[1], vw[2]) + ww.cross(P - Cw);
      const V3<T> wr = p.vr.template tail<3>();
      const V3<T> vR = p.vr.template head<3>() + wr.cross(P - Or);
      const V3<T> dv = vW - vR;
      xix = dv.dot(t1) / s_.V;
      xiy = dv.dot(t2) / s_.V;
      spin = (ww - wr).dot(nv) / s_.V;
      const KalkerCoefficients<T> kc = kalker_.at(a, b);
      cf = creepForces(s_.creep, kc, N, a, b, G_, s_.mu, s_.polach2005, s_.V, xix, xiy, spin);
    }
    const V3<T> Fw = N * nv + cf.Fx * t1 + cf.Fy * t2;
    const V3<T> Mp = cf.Mz * nv;
    Rw.template head<3>() -= Fw;
    Rw.template tail<3>() -= (P - Cw).cross(Fw) + Mp;
    Rr.template head<3>() += Fw;
    Rr.template tail<3>() += (P - Or).cross(Fw) + Mp;
    PatchInfo& pi = out.patch[k];
    pi.penetration = valueOf(gap);
    pi.normalApproach = valueOf(delta);
    pi.N = valueOf(N);
    pi.Fx = valueOf(cf.Fx);
    pi.Fy = valueOf(cf.Fy);
    pi.Mz = valueOf(cf.Mz);
    pi.sWheel = s0;
    pi.uRail = valueOf(uw);
    pi.contactAngle = std::atan(valueOf(h.f1)) + valueOf(p.rhoR);
    pi.rollingRadius = valueOf(rr);
    pi.a = valueOf(a);
    pi.b = valueOf(b);
    pi.xi_x = valueOf(xix);
    pi.xi_y = valueOf(xiy);
    pi.spin = valueOf(spin);
    for (int i = 0; i < 3; ++i) {
      pi.point[i] = valueOf(P[i]);
      pi.normal[i] = valueOf(nv[i]);
    }
    pi.clampedB = clamped;
  }
  R.template head<6>() = Rw;
  R.template tail<12>() = p.S.transpose() * Rr;  // virtual work (Eq. 4)
}

ContactResult ContactKernel::evaluate(const SegmentGeometry& g, const Vec18& u, const Vec18& v) const {
  ContactResult out;
  double sStar[2];
  const int n = search(g, u, sStar);
  Vec18 R;
  Vec6 Rw, Rr;
  core<double>(g, u, v, n, sStar, out, R, Rw, Rr);
  out.R = R;
  out.Rw = Rw;
  out.Rr = Rr;
  return out;
}

ContactResult ContactKernel::evaluate(const SegmentGeometry& g, const Vec18& u, const Vec18& v,
                                      TangentMode mode, ContactTangent& t, double h) const {
  if (mode == TangentMode::CTS) {
    ContactResult out;
    double sStar[2];
    const int n = search(g, u, sStar);
    Eigen::Matrix<AD, 18, 1> ua, va, R;
    Eigen::Matrix<AD, 6, 1> Rw, Rr;
    for (int i = 0; i < 18; ++i) {
      ua[i] = AD(u[i], 36, i);
      va[i] = AD(v[i], 36, 18 + i);
    }
    core<AD>(g, ua, va, n, sStar, out, R, Rw, Rr);
    for (int i = 0; i < 18; ++i) {
      out.R[i] = R[i].value();
      t.K.row(i) = R[i].derivatives().head<18>().transpose();
      t.C.row(i) = R[i].derivatives().tail<18>().transpose();
    }
    for (int i = 0; i < 6; ++i) {
      out.Rw[i] = Rw[i].value();
      out.Rr[i] = Rr[i].value();
      t.dRw_du.row(i) = Rw[i].derivatives().head<18>().transpose();
      t.dRw_dv.row(i) = Rw[i].derivatives().tail<18>().transpose();
      t.dRr_du.row(i) = Rr[i].derivatives().head<18>().transpose();
      t.dRr_dv.row(i) = Rr[i].derivatives().tail<18>().transpose();
    }
    return out;
  }
  // Finite differences of the full evaluation (search included), docs/contact-theory.md §6.
  // Step rule: N ~ delta^1.5 has a third derivative ~ delta^-1.5, so a central difference
  // with h = 1e-3 * delta has truncation ~ (h/delta)^2/6 ~ 2e-7 relative, while round-off
  // stays ~ eps/1e-3. Velocities: creep forces vary on the scale of V * creepage.
  const bool central = mode == TangentMode::PerturbCentral;
  ContactResult base = evaluate(g, u, v);
  double dmax = 0.0;
  for (int k = 0; k < base.nPatches; ++k) dmax = std::max(dmax, base.patch[k].normalApproach);
  const double hu = h > 0 ? h : (dmax > 0 ? std::max(1e-11, (central ? 1e-3 : 1e-6) * dmax) : 1e-7);
  const double hv = (central ? 1e-6 : 1e-8) * std::max(1.0, s_.V);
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
