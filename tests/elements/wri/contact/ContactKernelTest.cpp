// The contact kernel: Hertz closed form through the geometry, equilibrium of wheel and rail
// forces, left/right mirror symmetry, CTS against central differences (K and C), lift-off.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>
#include <random>

#include "ContactKernel.h"
#include "Hertz.h"
#include "S1002Case.h"

using namespace wri;

namespace {

SegmentGeometry geometry(int side) { return s1002Geometry(side); }

bool nearJoint(const Profile& p, double x, double tol) {
  auto* pw = dynamic_cast<const PiecewiseProfile*>(&p);
  if (!pw) return false;
  for (double j : pw->joints())
    if (std::fabs(x - j) < tol) return true;
  return false;
}

/// Kalker's coefficients are linear between table rows (row coordinate a/b, or 2 - b/a, in
/// steps of 0.1): a difference straddling a row differentiates across the kink.
bool nearKalkerRow(double a, double b, double tol) {
  const double row = a <= b ? a / b : 2.0 - b / a;
  return std::fabs(10.0 * row - std::round(10.0 * row)) < 10.0 * tol;
}

}  // namespace

TEST(ContactKernel, CylinderOnCircularCrownIsHertz) {
  ContactSetup s;
  s.wheel = makeConicalWheel(0.0);
  s.rail = makeCircleRail(0.3);
  s.cant = 0.0;
  s.r0 = 0.45;
  s.creep = CreepLaw::None;
  ContactKernel k(s);
  SegmentGeometry g;
  g.railI = {0, 0.75, 0};
  g.railJ = {1.0, 0.75, 0};
  g.wheel = {0.4, 0.75, 0.45};
  g.xStation = 0.4;
  Vec18 u = Vec18::Zero(), v = Vec18::Zero();
  const double delta = 1.0e-4;
  u[2] = -delta;
  ContactResult r = k.evaluate(g, u, v);
  ASSERT_EQ(r.nPatches, 1);
  const double Estar = s.E / (2 * (1 - s.nu * s.nu));
  auto h = hertzFromPenetration(1 / (2 * 0.45), 1 / (2 * 0.3), delta, Estar);
  EXPECT_NEAR(r.patch[0].penetration, delta, 1e-15);
  EXPECT_NEAR(r.patch[0].N, h.N, 1e-9 * h.N);
  EXPECT_NEAR(r.patch[0].a, h.a, 1e-9 * h.a);
  EXPECT_NEAR(r.patch[0].b, h.b, 1e-9 * h.b);
  EXPECT_NEAR(r.Rw[2], -h.N, 1e-9 * h.N);  // the element resists the wheel's descent
  EXPECT_NEAR(r.Rw[1], 0.0, 1e-9 * h.N);
  EXPECT_NEAR(r.Rw[3], 0.0, 1e-9 * h.N);
  // Consistent nodal loads of the point load at xi = 0.4 (Hermite): force and moment.
  const double xi = 0.4, L = 1.0;
  EXPECT_NEAR(r.R[6 + 2], h.N * (1 - 3 * xi * xi + 2 * xi * xi * xi), 1e-9 * h.N);
  EXPECT_NEAR(r.R[6 + 4], -h.N * L * (xi - 2 * xi * xi + xi * xi * xi), 1e-9 * h.N);  // theta_y = -dw/dx
  EXPECT_NEAR(r.R[12 + 2], h.N * (3 * xi * xi - 2 * xi * xi * xi), 1e-9 * h.N);
}

TEST(ContactKernel, LiftOffGivesExactZeros) {
  ContactKernel k(s1002Setup(+1));
  Vec18 u = Vec18::Zero(), v = Vec18::Random();
  u[2] = 2e-3;  // wheel 2 mm above the rail
  ContactTangent t;
  ContactResult r = k.evaluate(geometry(+1), u, v, TangentMode::CTS, t);
  EXPECT_EQ(r.nPatches, 0);
  EXPECT_EQ(r.R.cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(t.K.cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(t.C.cwiseAbs().maxCoeff(), 0.0);
  EXPECT_TRUE(r.R.allFinite());
}

TEST(ContactKernel, WheelAndRailForcesAreInEquilibrium) {
  ContactKernel k(s1002Setup(+1));
  SegmentGeometry g = geometry(+1);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-1, 1);
  int checked = 0;
  for (int n = 0; n < 100; ++n) {
    Vec18 u = Vec18::Zero(), v = Vec18::Zero();
    u[0] = 0.2 * U(rng);
    u[1] = 4e-3 + 4e-3 * U(rng);
    u[2] = -1e-4 + 1e-4 * U(rng);
    u[3] = 2e-3 * U(rng);
    u[5] = 2e-3 * U(rng);
    for (int i = 0; i < 6; ++i) v[i] = 0.05 * U(rng);
    ContactResult r = k.evaluate(g, u, v);
    if (r.nPatches == 0) continue;
    ++checked;
    // Forces and moments about the origin (rail nodes undisplaced: reference = current).
    Eigen::Vector3d F = Eigen::Vector3d::Zero(), M = Eigen::Vector3d::Zero();
    const Eigen::Vector3d X[3] = {g.wheel + u.head<3>(), g.railI, g.railJ};
    for (int node = 0; node < 3; ++node) {
      Eigen::Vector3d f = r.R.segment<3>(6 * node), m = r.R.segment<3>(6 * node + 3);
      Eigen::Vector3d pos = X[node];
      if (node == 0) pos.x() = g.xStation + u[0];  // the wheel node sits at the moving station
      F += f;
      M += pos.cross(f) + m;
    }
    const double scale = r.R.head<3>().norm();
    EXPECT_LT(F.norm(), 1e-9 * scale);
    EXPECT_LT(M.norm(), 1e-9 * scale);
  }
  EXPECT_GT(checked, 50);
}

TEST(ContactKernel, LeftRightMirrorSymmetry) {
  ContactKernel left(s1002Setup(+1)), right(s1002Setup(-1));
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> U(-1, 1);
  // Mirror y -> -y: (ux, uy, uz, rx, ry, rz) -> (ux, -uy, uz, -rx, ry, -rz) per node.
  Eigen::Matrix<double, 18, 1> flip;
  for (int node = 0; node < 3; ++node) flip.segment<6>(6 * node) << 1, -1, 1, -1, 1, -1;
  int checked = 0;
  for (int n = 0; n < 50; ++n) {
    Vec18 u = 1e-4 * Vec18::NullaryExpr([&](Eigen::Index) { return U(rng); });
    Vec18 v = 0.02 * Vec18::NullaryExpr([&](Eigen::Index) { return U(rng); });
    u[1] = 3e-3 * (1 + U(rng));
    u[2] = -1e-4;
    ContactResult rl = left.evaluate(geometry(+1), u, v);
    ContactResult rr = right.evaluate(geometry(-1), flip.cwiseProduct(u), flip.cwiseProduct(v));
    ASSERT_EQ(rl.nPatches, rr.nPatches);
    if (rl.nPatches == 0) continue;
    ++checked;
    EXPECT_LT((rr.R - flip.cwiseProduct(rl.R)).norm(), 1e-9 * rl.R.norm());
  }
  EXPECT_GT(checked, 20);
}

TEST(ContactKernel, CTSAgreesWithCentralDifferences) {
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> U(-1, 1);
  int tread = 0, flange = 0, refined = 0;
  double worstK = 0, worstC = 0;
  for (CreepLaw law : {CreepLaw::Polach, CreepLaw::Kalker, CreepLaw::Polach2005, CreepLaw::ShenHedrickElkins}) {
    ContactKernel k(s1002Setup(+1, law));
    const SegmentGeometry g = geometry(+1);
    for (int n = 0; n < 150; ++n) {
      const bool wantFlange = n % 3 == 0;
      Vec18 u = Vec18::Zero(), v = Vec18::Zero();
      u[0] = 0.2 * U(rng);
      u[1] = wantFlange ? 6.5e-3 + 1.0e-3 * U(rng) : 1e-3 + 2e-3 * U(rng);
      u[2] = -1.2e-4 + 8e-5 * U(rng);
      u[3] = 1e-3 * U(rng);
      u[4] = 1e-2 * U(rng);
      u[5] = 1e-3 * U(rng);
      for (int i = 6; i < 18; ++i) u[i] = (i % 6 < 3 ? 2e-4 : 1e-4) * U(rng);
      for (int i = 0; i < 18; ++i) v[i] = (i % 6 < 3 ? 0.05 : 0.02) * U(rng);
      ContactResult r = k.evaluate(g, u, v);
      if (r.nPatches != 1) continue;
      // Lower or raise the wheel to a realistic penetration (30-200 um, N ~ 10-300 kN): the
      // random pose alone can overlap the flange by millimetres. (Below ~20 um the central
      // difference itself is limited to ~2e-6 by round-off; see docs/contact-theory.md §7.)
      const double target = 3e-5 + 1.7e-4 * 0.5 * (1 + U(rng));
      for (int it = 0; it < 3 && r.nPatches == 1; ++it) {
        u[2] += r.patch[0].penetration - target;
        r = k.evaluate(g, u, v);
      }
      if (r.nPatches != 1) continue;
      // Away from profile joints, where curvatures jump and a difference straddles them.
      if (nearJoint(*k.setup().wheel, r.patch[0].sWheel, 3e-4) ||
          nearJoint(*k.setup().rail, r.patch[0].uRail, 3e-4) ||
          nearKalkerRow(r.patch[0].a, r.patch[0].b, 1e-3))
        continue;
      ContactTangent cts, fd;
      k.evaluate(g, u, v, TangentMode::CTS, cts);
      k.evaluate(g, u, v, TangentMode::PerturbCentral, fd);
      // Central differences with the kernel's step rule h = 1e-3 * delta: truncation
      // ~ (h/delta)^2/6 ~ 2e-7 relative, round-off ~ eps/1e-3. Where the contact point moves
      // fast (near-conformal flange root) the truncation constant is larger: then the
      // difference must converge to the CTS as h shrinks (Taylor test, as MFEM does).
      double eK = (cts.K - fd.K).norm() / cts.K.norm();
      double eC = (cts.C - fd.C).norm() / std::max(cts.C.norm(), 1e-30);
      if (eK > 1e-6 || eC > 1e-6) {
        // Richardson extrapolation of two central differences removes the h^2 term.
        ContactTangent fa, fb;
        const double h = 2e-3 * r.patch[0].normalApproach;
        k.evaluate(g, u, v, TangentMode::PerturbCentral, fa, h);
        k.evaluate(g, u, v, TangentMode::PerturbCentral, fb, 0.5 * h);
        const Mat18 Kr = (4 * fb.K - fa.K) / 3, Cr = (4 * fb.C - fa.C) / 3;
        eK = std::min(eK, (cts.K - Kr).norm() / cts.K.norm());
        eC = std::min(eC, (cts.C - Cr).norm() / std::max(cts.C.norm(), 1e-30));
        // A patch-region node entering within the step makes R only C1 there (a jump of the
        // second derivative, docs/contact-theory.md §3.3): then a ten times smaller step must
        // bring the difference to the CTS.
        ContactTangent fs;
        k.evaluate(g, u, v, TangentMode::PerturbCentral, fs, 0.05 * h);
        eK = std::min(eK, (cts.K - fs.K).norm() / cts.K.norm());
        eC = std::min(eC, (cts.C - fs.C).norm() / std::max(cts.C.norm(), 1e-30));
        ++refined;
      }
      worstK = std::max(worstK, eK);
      worstC = std::max(worstC, eC);
      EXPECT_LT(eK, 1e-6) << "law " << int(law) << " u_y = " << u[1] << " s " << r.patch[0].sWheel
                          << " u " << r.patch[0].uRail << " a/b " << r.patch[0].a / r.patch[0].b;
      EXPECT_LT(eC, 1e-6) << "u_y = " << u[1];
      // The recorded BPTS blocks are rows of the same derivative.
      EXPECT_LT((cts.dRw_du - cts.K.topRows<6>()).norm(), 1e-12 * cts.K.norm());
      (std::fabs(r.patch[0].contactAngle) > 0.3 ? flange : tread)++;
    }
  }
  EXPECT_GT(tread, 130);
  EXPECT_GT(flange, 40);
  std::printf("CTS vs central differences: %d tread and %d flange states (%d needed Richardson), "
              "worst |dK|/|K| %.2e, |dC|/|C| %.2e\n", tread, flange, refined, worstK, worstC);
}

TEST(ContactKernel, TwoPointContactIsReportedWithBothPatches) {
  ContactKernel k(s1002Setup(+1));
  const SegmentGeometry g = geometry(+1);
  // Sweep the lateral position with the wheel lowered to a 0.1 mm maximum penetration:
  // where the largest overlap jumps from the tread to the flange root both patches touch.
  int twoPoint = 0, separate = 0;
  for (double dy = 0.0; dy < 10e-3; dy += 2e-5) {
    Vec18 u = Vec18::Zero(), v = Vec18::Zero();
    u[1] = dy;
    u[2] = -0.02;
    ContactResult r = k.evaluate(g, u, v);
    for (int it = 0; it < 4 && r.nPatches > 0; ++it) {
      u[2] += r.patch[0].penetration - 1e-4;
      r = k.evaluate(g, u, v);
    }
    if (r.nPatches == 2) {
      ++twoPoint;
      EXPECT_GT(r.patch[0].N, 0.0);
      EXPECT_GT(r.patch[1].N, 0.0);
      // Separate patches (the overlap closes between them) sit apart; peaks sharing one
      // overlap region may have nearby centroids (docs/contact-theory.md §3.1).
      const OverlapPeaks pk = k.search(g, u);
      if (pk.n == 2 && (pk.valleyOffRail[0] || pk.gValley[0] < 0.0)) {
        ++separate;
        EXPECT_GT(std::fabs(r.patch[0].sWheel - r.patch[1].sWheel), 2e-3);
      }
      // The resisting force is the sum of both patches' contributions.
      EXPECT_GT(std::fabs(r.R[2]), r.patch[0].N * std::fabs(r.patch[0].normal.z()));
    }
  }
  std::printf("two-point contact found at %d of 500 lateral positions (%d separate)\n", twoPoint, separate);
  EXPECT_GT(twoPoint, 0);
  EXPECT_GT(separate, 0);
}

TEST(ContactKernel, ZhaiNormalLawAndForwardDifferences) {
  ContactSetup s = s1002Setup(+1, CreepLaw::Polach);
  s.normal = NormalLaw::Zhai;
  ContactKernel k(s);
  Vec18 u = Vec18::Zero(), v = Vec18::Zero();
  u[1] = 2e-3;
  u[2] = -0.02;
  ContactResult r = k.evaluate(geometry(+1), u, v);
  for (int it = 0; it < 4; ++it) {
    u[2] += r.patch[0].penetration - 1e-4;
    r = k.evaluate(geometry(+1), u, v);
  }
  ASSERT_EQ(r.nPatches, 1);
  // OpenSees WheelRail: delta = G N^(2/3), G = 4.57e-8 R^-0.149 (R the wheel radius, m).
  const double G = 4.57e-8 * std::pow(0.43, -0.149);
  EXPECT_NEAR(r.patch[0].N, std::pow(r.patch[0].normalApproach / G, 1.5), 1e-9 * r.patch[0].N);
  ContactTangent cts, fwd;
  k.evaluate(geometry(+1), u, v, TangentMode::CTS, cts);
  k.evaluate(geometry(+1), u, v, TangentMode::PerturbForward, fwd);
  // Forward differences with h = 1e-6 delta: error ~ h |R''| / |R'| ~ 1e-6.
  EXPECT_LT((cts.K - fwd.K).norm() / cts.K.norm(), 1e-5);
  EXPECT_LT((cts.C - fwd.C).norm() / cts.C.norm(), 1e-5);
}

namespace {

/// Relative error of the CTS against central differences (Taylor test over steps, below).
double ctsError(const ContactKernel& k, const SegmentGeometry& g, const Vec18& u, const Vec18& v, double hBase) {
  ContactTangent cts, fd;
  k.evaluate(g, u, v, TangentMode::CTS, cts);
  k.evaluate(g, u, v, TangentMode::PerturbCentral, fd, hBase);
  // C separately: the kernel's velocity step (1e-6 V) is too large for a patch of a few
  // newtons, whose creep force saturates within a far smaller relative velocity.
  double eC = (cts.C - fd.C).norm() / std::max(cts.C.norm(), 1e-30);
  for (double hv : {2e-6, 2e-7}) {
    if (eC <= 1e-6) break;
    Mat18 C;
    for (int j = 0; j < 18; ++j) {
      Vec18 vp = v, vm = v;
      vp[j] += hv;
      vm[j] -= hv;
      C.col(j) = (k.evaluate(g, u, vp).R - k.evaluate(g, u, vm).R) / (2 * hv);
    }
    eC = std::min(eC, (cts.C - C).norm() / std::max(cts.C.norm(), 1e-30));
  }
  auto err = [&](const ContactTangent& t) { return std::max((cts.K - t.K).norm() / cts.K.norm(), eC); };
  double e = err(fd);
  // A Taylor test where the default step is not good enough: near conformal contact the
  // truncation constant is large, near first touch round-off (forces of a few newtons) is:
  // central differences and their Richardson extrapolation over two decades of steps, the
  // best of which must meet the CTS.
  for (double f : {10.0, 1.0, 0.3, 0.1, 0.03, 0.01}) {
    if (e <= 1e-6) break;
    ContactTangent fa, fb, r;
    k.evaluate(g, u, v, TangentMode::PerturbCentral, fa, 2 * f * hBase);
    k.evaluate(g, u, v, TangentMode::PerturbCentral, fb, f * hBase);
    r.K = (4 * fb.K - fa.K) / 3;
    r.C = (4 * fb.C - fa.C) / 3;
    e = std::min({e, err(fb), err(r)});
  }
  return e;
}

}  // namespace

TEST(ContactKernel, CTSAgreesNearPatchMergeAndFirstTouch) {
  // The states where the robust-contact kernel differs most from a plain Hertz point:
  // two peaks sharing one overlap region (valley above zero, both carrying load), and first
  // touch (largest overlap within the normal law's continuation, -0.17 .. 0.5 um).
  ContactKernel k(s1002Setup(+1));
  const SegmentGeometry g = geometry(+1);
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> U(-1, 1);
  int shared = 0, touch = 0;
  double worstShared = 0, worstTouch = 0;
  for (int n = 0; n < 4000 && (shared < 40 || touch < 40); ++n) {
    Vec18 u = Vec18::Zero(), v = Vec18::Zero();
    const bool wantTouch = n % 2 == 1;
    u[0] = 0.2 * U(rng);
    u[1] = wantTouch ? 4e-3 + 4e-3 * U(rng) : 6.2e-3 + 1.2e-3 * U(rng);
    u[3] = 2e-3 * U(rng);
    u[5] = 3e-3 * U(rng);
    for (int i = 6; i < 18; ++i) u[i] = (i % 6 < 3 ? 1e-4 : 5e-4) * U(rng);
    for (int i = 0; i < 18; ++i) v[i] = (i % 6 < 3 ? 0.05 : 0.02) * U(rng);
    const double target = wantTouch ? 0.15e-6 + 0.3e-6 * U(rng) : 3e-5 + 2e-5 * (1 + U(rng));
    u[2] = -0.01;
    for (int it = 0; it < 8; ++it) {
      const OverlapPeaks pk = k.search(g, u);
      if (!std::isfinite(pk.gMax)) break;
      u[2] += (pk.gMax - target) / std::cos(0.025);
    }
    const ContactResult r = k.evaluate(g, u, v);
    if (r.nPatches == 0) continue;
    const OverlapPeaks pk = k.search(g, u);
    if (wantTouch) {
      if (touch >= 40 || !(pk.gMax < 0.5e-6)) continue;
      const double e = ctsError(k, g, u, v, 1e-10);
      worstTouch = std::max(worstTouch, e);
      EXPECT_LT(e, 1e-6) << "first touch, u_y " << u[1] << " overlap " << pk.gMax;
      ++touch;
    } else {
      bool sharing = false;
      for (int j = 0; j + 1 < pk.n; ++j) sharing |= !pk.valleyOffRail[j] && pk.gValley[j] > 1e-6;
      if (shared >= 40 || !sharing || r.nPatches < 2) continue;
      const double e = ctsError(k, g, u, v, 1e-3 * r.patch[0].normalApproach);
      worstShared = std::max(worstShared, e);
      EXPECT_LT(e, 1e-6) << "shared overlap, u_y " << u[1];
      ++shared;
    }
  }
  std::printf("CTS vs central differences: %d states with a shared overlap (worst %.2e), %d at first touch (worst %.2e)\n",
              shared, worstShared, touch, worstTouch);
  EXPECT_GE(shared, 40);
  EXPECT_GE(touch, 40);
}

namespace {

/// One kernel state of a replay file (data/states/*.txt): tag, then `eleResponse $tag state`.
struct ReplayState {
  int tag = 0;
  ContactSetup setup;
  SegmentGeometry g;
  Vec18 u, v;
};

/// The states of a replay file; a left wheel's tag ends in 1 (both fixtures' elements).
std::vector<ReplayState> readReplay(const std::string& name) {
  std::ifstream in(std::string(WRISEES_DATA_DIR) + "/states/" + name);
  EXPECT_TRUE(in.good()) << name;
  std::vector<ReplayState> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ss(line);
    ReplayState r;
    ss >> r.tag;
    std::vector<double> x;
    for (double d; ss >> d;) x.push_back(d);
    EXPECT_EQ(x.size(), 1u + 9u + 36u + 2u) << name;
    if (x.size() != 48u) break;
    r.setup = s1002Setup(r.tag % 10 == 1 ? +1 : -1);
    r.setup.E = 2.06e11;
    r.setup.nu = 0.296;
    r.setup.railOffset = x[47];
    r.g.xStation = x[0];
    r.g.wheel = {x[1], x[2], x[3]};
    r.g.railI = {x[4], x[5], x[6]};
    r.g.railJ = {x[7], x[8], x[9]};
    r.g.rolling = x[46] != 0.0;
    for (int i = 0; i < 18; ++i) {
      r.u[i] = x[10 + i];
      r.v[i] = x[28 + i];
    }
    out.push_back(r);
  }
  return out;
}

/// Steps of R along the straight path a + (b - a) t, t in [0, 1], n steps: how many exceed 3x
/// the exact tangent's prediction at either end of the step (+ 1e-6 N of round-off).
int unexplainedSteps(const ContactKernel& k, const SegmentGeometry& g, const Vec18& a, const Vec18& b,
                     const Vec18& v, int n, double* worst = nullptr) {
  int bad = 0;
  const Vec18 du = (b - a) / n;
  ContactTangent t0, t1;
  ContactResult r0 = k.evaluate(g, a, v, TangentMode::CTS, t0);
  for (int i = 1; i <= n; ++i) {
    const ContactResult r1 = k.evaluate(g, a + i * du, v, TangentMode::CTS, t1);
    const double d = (r1.R - r0.R).norm(), pred = std::max((t0.K * du).norm(), (t1.K * du).norm());
    if (worst) *worst = std::max(*worst, d / (pred + 1e-6));
    if (d > 3 * pred + 1e-6) ++bad;
    r0 = r1;
    t0 = t1;
  }
  return bad;
}

}  // namespace

TEST(ContactKernel, SlenderPatchCrossingTheKalkerTablesEndIsContinuous) {
  // data/states/train8_kalker_join_t7414.txt: a wheel of the eight-car train whose second patch
  // has a/b = 0.1 (to 1e-7), where the Kalker coefficients hand over from the table to the
  // asymptotes (docs/contact-theory.md §4). Before they were joined its creep force moved by
  // 0.25 N between states 2.5e-11 m apart and Newton two-cycled at 0.33 N; now R along the
  // vertical through the state, and along random directions, is explained by the tangent.
  const std::vector<ReplayState> st = readReplay("train8_kalker_join_t7414.txt");
  ASSERT_EQ(st.size(), 1u);
  const ContactKernel k(st[0].setup);
  const ContactResult r = k.evaluate(st[0].g, st[0].u, st[0].v);
  ASSERT_EQ(r.nPatches, 2);
  EXPECT_NEAR(r.patch[1].a / r.patch[1].b, 0.1, 1e-6);
  Vec18 d = Vec18::Zero();
  d[2] = 2e-9;
  EXPECT_EQ(unexplainedSteps(k, st[0].g, st[0].u - d, st[0].u + d, st[0].v, 160), 0);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> U(-1, 1);
  for (int path = 0; path < 20; ++path) {
    for (int i = 0; i < 18; ++i) d[i] = 2e-9 * U(rng);
    EXPECT_EQ(unexplainedSteps(k, st[0].g, st[0].u - d, st[0].u + d, st[0].v, 40), 0) << "path " << path;
  }
}

TEST(ContactKernel, ReplayOfTheWheelsetsHardestFlangeStep) {
  // data/states/wheelset_flange_t1849.txt: the states of both wheels before and after the
  // step of the wheelset regression that needs the most Newton iterations. At each: the CTS
  // agrees with central differences, and 50 random straight paths through it (1 um / 1 urad
  // steps) have no step above 10x its neighbours that the exact tangent does not explain.
  int states = 0;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> U(-1, 1);
  for (const ReplayState& rs : readReplay("wheelset_flange_t1849.txt")) {
    const ContactKernel k(rs.setup);
    const SegmentGeometry& g = rs.g;
    const Vec18 &u = rs.u, &v = rs.v;
    const int tag = rs.tag;
    const ContactResult r = k.evaluate(g, u, v);
    ASSERT_GT(r.nPatches, 0);
    ++states;
    EXPECT_LT(ctsError(k, g, u, v, 1e-3 * r.patch[0].normalApproach), 1e-6) << "element " << tag;
    int jumps = 0;
    for (int path = 0; path < 50; ++path) {
      Vec18 dir;
      for (int i = 0; i < 18; ++i) dir[i] = 1e-6 * U(rng);
      std::vector<double> d;
      Vec18 up = u - 100 * dir;
      ContactResult prev = k.evaluate(g, up, v);
      for (int st = 0; st < 200; ++st) {
        up += dir;
        const ContactResult rq = k.evaluate(g, up, v);
        d.push_back((rq.R - prev.R).norm());
        prev = rq;
      }
      for (int st = 0; st < 200; ++st) {
        std::vector<double> nb;
        for (int j = std::max(0, st - 5); j <= std::min(199, st + 5); ++j)
          if (j != st && d[j] > 0) nb.push_back(d[j]);
        if (nb.empty()) continue;
        std::nth_element(nb.begin(), nb.begin() + nb.size() / 2, nb.end());
        if (d[st] <= 10 * nb[nb.size() / 2] + 1e-9) continue;
        const Vec18 u0 = u - 100 * dir + st * dir;
        ContactTangent t0, t1;
        k.evaluate(g, u0, v, TangentMode::CTS, t0);
        k.evaluate(g, u0 + dir, v, TangentMode::CTS, t1);
        if (d[st] > 3 * std::max((t0.K * dir).norm(), (t1.K * dir).norm())) ++jumps;
      }
    }
    EXPECT_EQ(jumps, 0) << "element " << tag;
  }
  EXPECT_EQ(states, 4);
}


TEST(ContactKernel, PatchBornInsideAnOverlapRegionStartsFromZeroForce) {
  // data/states/train8_second_patch_t0732.txt: one wheel of the eight-car train in two Newton
  // iterates 1e-9 m apart; in the first a peak of the overlap has just been born inside the
  // main patch's region (its share e ~ 1e-13 m), in the second it has merged into its valley.
  // docs/contact-theory.md §3.2: such a patch starts from zero force, so R is continuous along
  // the path between them (before the shared-touch shift it jumped by the first-touch
  // continuation's 24.8 N there and Newton two-cycled). The CTS holds at both ends.
  const std::vector<ReplayState> st = readReplay("train8_second_patch_t0732.txt");
  ASSERT_EQ(st.size(), 2u);
  const ContactKernel k(st[0].setup);
  const ContactResult born = k.evaluate(st[0].g, st[0].u, st[0].v), merged = k.evaluate(st[1].g, st[1].u, st[1].v);
  ASSERT_EQ(born.nPatches, 2);
  EXPECT_EQ(merged.nPatches, 1);
  const PatchInfo& small = born.patch[1];
  EXPECT_LT(small.sharedPenetration, 1e-12);
  EXPECT_GT(small.penetration, 1e-5);  // its peak is deep in the overlap: not a first touch
  EXPECT_LT(small.N, 1e-6);
  // Back along the path the share grows, and the patch's force with it from zero; the CTS
  // (the shift's AD included) agrees with central differences there. (At the two states
  // themselves, 1e-9 m from the fold where the peak is born, every central difference straddles
  // the fold and meets the CTS only to ~1e-6.)
  double lastN = 0.0;
  int inShift = 0;
  for (double t : {-10.0, -100.0, -1000.0, -3000.0, -10000.0}) {
    const Vec18 u = st[0].u + t * (st[1].u - st[0].u);
    const ContactResult r = k.evaluate(st[0].g, u, st[0].v);
    ASSERT_EQ(r.nPatches, 2) << "t " << t;
    EXPECT_GT(r.patch[1].N, lastN) << "t " << t;
    lastN = r.patch[1].N;
    inShift += r.patch[1].sharedPenetration < kTouchApproach;
    EXPECT_LT(ctsError(k, st[0].g, u, st[0].v, 1e-3 * r.patch[0].normalApproach), 1e-6) << "t " << t;
  }
  EXPECT_GE(inShift, 3);  // the shift's range (shares below kTouchApproach) is checked
  double worst = 0;
  EXPECT_EQ(unexplainedSteps(k, st[0].g, st[0].u, st[1].u, st[0].v, 400, &worst), 0) << "worst " << worst;
  // The region's total normal force is continuous through the merge: the two patches' sum
  // before equals the one patch after, to the change the path makes (~1.4 N over it).
  EXPECT_NEAR(born.patch[0].N + born.patch[1].N, merged.patch[0].N, 20.0);
}

namespace {

/// Overlap of the wheel surface point (s, theta) with the rail, computed directly in global
/// axes (not through the kernel's side-local frame or its rotation matrix): the wheel point is
/// C_w + Rz(yaw) Rx(roll) (-r sin theta, side (wheelOffset + s), -r cos theta), the rail is
/// prismatic along x with its profile canted about its origin (rigid rails, zero rail DOFs).
double bruteOverlap(const ContactSetup& s, const SegmentGeometry& g, const Vec18& u, double sw, double th,
                    double* lead = nullptr) {
  const double m = s.side;
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(u[5], Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(u[3], Eigen::Vector3d::UnitX())).toRotationMatrix();
  const double r = s.r0 + s.wheel->eval(sw).f;
  const Eigen::Vector3d body(-r * std::sin(th), m * (s.wheelOffset + sw), -r * std::cos(th));
  const Eigen::Vector3d P = Eigen::Vector3d(g.wheel.x() + u[0], g.wheel.y() + u[1], g.wheel.z() + u[2]) + R * body;
  if (lead) *lead = body.x();
  // Rail frame: lateral towards this rail's field side, rotated by the cant about the origin.
  const double dl = m * (P.y() - g.railI.y()), dz = P.z() - g.railI.z();
  const double c = std::cos(s.cant), sn = std::sin(s.cant);
  const double l = c * dl + sn * dz, z = -sn * dl + c * dz;
  if (l < s.rail->xmin || l > s.rail->xmax) return -1.0;
  return s.rail->eval(l).f - z;
}

/// Golden-section maximum of f on [a, b] (f unimodal there).
template <class F>
double goldenMax(const F& f, double a, double b, double tol, double* xBest) {
  const double gr = 0.5 * (std::sqrt(5.0) - 1.0);
  double c = b - gr * (b - a), d = a + gr * (b - a), fc = f(c), fd = f(d);
  while (b - a > tol) {
    if (fc > fd) {
      b = d; d = c; fd = fc; c = b - gr * (b - a); fc = f(c);
    } else {
      a = c; c = d; fc = fd; d = a + gr * (b - a); fd = f(d);
    }
  }
  *xBest = 0.5 * (a + b);
  return f(*xBest);
}

/// A yawed flange state (yaw 10-25 mrad, lateral 6.6-7.4 mm, the wheel riding up the flange):
/// the wheel lowered to a given largest overlap.
Vec18 yawedFlangeState(const ContactKernel& k, const SegmentGeometry& g, std::mt19937& rng, double target) {
  std::uniform_real_distribution<double> U(-1, 1);
  Vec18 u = Vec18::Zero();
  const int side = k.setup().side;
  u[0] = 0.1 * U(rng);
  u[1] = side * (7.0e-3 + 0.4e-3 * U(rng));
  u[3] = 1e-3 * U(rng);
  u[4] = 1e-2 * U(rng);
  u[5] = (U(rng) < 0 ? -1 : 1) * (17.5e-3 + 7.5e-3 * U(rng));
  u[2] = -1e-3;
  for (int it = 0; it < 10; ++it) {
    const OverlapPeaks pk = k.search(g, u);
    if (!std::isfinite(pk.gMax)) break;
    u[2] += (pk.gMax - target) / std::cos(0.025);
  }
  return u;
}

}  // namespace

TEST(ContactKernel, YawedFlangeContactMatchesABruteForceSurfaceSearch) {
  // docs/contact-theory.md §3.5: the largest overlap over the whole wheel surface (s and the
  // angular position theta), found by nested golden sections on a direct global-axes
  // computation, against the kernel's peak; and at the kernel's patch parameter s-bar, the
  // brute-force theta* gives the kernel's lead.
  int states = 0, atRailEnd = 0;
  double worstG = 0, worstLead = 0, minLead = 1, maxLead = 0;
  for (int side : {+1, -1}) {
    ContactSetup s = s1002Setup(side);
    const ContactKernel k(s);
    const SegmentGeometry g = geometry(side);
    std::mt19937 rng(31 + side);
    std::uniform_real_distribution<double> U(0, 1);
    for (int n = 0; n < 30; ++n) {
      const Vec18 u = yawedFlangeState(k, g, rng, 2e-5 + 6e-5 * U(rng));
      const ContactResult r = k.evaluate(g, u, Vec18::Zero());
      ASSERT_GT(r.nPatches, 0);
      int f = 0;  // the flange patch
      for (int j = 1; j < r.nPatches; ++j)
        if (std::fabs(r.patch[j].contactAngle) > std::fabs(r.patch[f].contactAngle)) f = j;
      const PatchInfo& p = r.patch[f];
      if (std::fabs(p.contactAngle) < 0.5) continue;  // still on the flange root
      // Its peak; one at the end of the rail profile (the flange tip past the lowest point of
      // the gauge face, docs/contact-theory.md §7) would not be a stationary point: counted.
      const OverlapPeaks pk = k.search(g, u);
      int kp = -1;
      for (int j = 0; j < pk.n; ++j)
        if (std::fabs(pk.g[j] - p.penetration) < 1e-15) kp = j;
      ASSERT_GE(kp, 0);
      if (pk.boundary[kp]) {
        ++atRailEnd;
        continue;
      }
      // theta* at a strip: golden section over +-0.2 rad (the kernel's reach).
      auto stripMax = [&](double sw, double* th) {
        return goldenMax([&](double t) { return bruteOverlap(s, g, u, sw, t); }, -0.2, 0.2, 1e-10, th);
      };
      double sBest, th;
      const double gBrute = goldenMax([&](double sw) { return stripMax(sw, &th); }, pk.s[kp] - 1e-3,
                                      pk.s[kp] + 1e-3, 1e-9, &sBest);
      EXPECT_NEAR(p.penetration, gBrute, 1e-9) << "side " << side << " state " << n;
      EXPECT_NEAR(pk.s[kp], sBest, 2e-6);
      stripMax(p.sWheel, &th);
      double lead;
      bruteOverlap(s, g, u, p.sWheel, th, &lead);
      EXPECT_NEAR(p.lead, lead, 1e-7) << "side " << side << " state " << n;
      worstG = std::max(worstG, std::fabs(p.penetration - gBrute));
      worstLead = std::max(worstLead, std::fabs(p.lead - lead));
      minLead = std::min(minLead, std::fabs(lead));
      maxLead = std::max(maxLead, std::fabs(lead));
      ++states;
    }
  }
  EXPECT_GT(maxLead, 15e-3);  // states where the lead matters
  EXPECT_GE(states, 50);
  EXPECT_LE(atRailEnd, 2);
  std::printf("yawed flange, %d states (%d more with the peak at the rail profile's end): largest overlap "
              "within %.1e m of the brute-force surface search, lead within %.1e m (leads %.1f-%.1f mm)\n",
              states, atRailEnd, worstG, worstLead, minLead * 1e3, maxLead * 1e3);
}

TEST(ContactKernel, CTSAgreesWithCentralDifferencesOnYawedFlangeStates) {
  // The 3D search's implicit theta*(s, state) in the CTS (docs/contact-theory.md §5), at flange
  // contact with 10-25 mrad of yaw, both sides, with creep (K and C).
  int states = 0;
  double worst = 0;
  for (int side : {+1, -1}) {
    const ContactKernel k(s1002Setup(side));
    const SegmentGeometry g = geometry(side);
    std::mt19937 rng(77 + side);
    std::uniform_real_distribution<double> U(-1, 1);
    for (int n = 0; n < 80 && states < 60; ++n) {
      Vec18 u = yawedFlangeState(k, g, rng, 3e-5 + 1.5e-4 * 0.5 * (1 + U(rng)));
      for (int i = 6; i < 18; ++i) u[i] = (i % 6 < 3 ? 1e-4 : 5e-4) * U(rng) * (i % 6 == 2 ? 0 : 1);
      Vec18 v;
      for (int i = 0; i < 18; ++i) v[i] = (i % 6 < 3 ? 0.05 : 0.02) * U(rng);
      const ContactResult r = k.evaluate(g, u, v);
      if (r.nPatches == 0 || std::fabs(r.patch[0].lead) < 2e-3) continue;
      bool nearKink = false;
      for (int j = 0; j < r.nPatches; ++j)
        nearKink |= nearJoint(*k.setup().wheel, r.patch[j].sWheel, 3e-4) ||
                    nearJoint(*k.setup().rail, r.patch[j].uRail, 3e-4) ||
                    nearKalkerRow(r.patch[j].a, r.patch[j].b, 1e-3);
      if (nearKink) continue;
      const double e = ctsError(k, g, u, v, 1e-3 * r.patch[0].normalApproach);
      EXPECT_LT(e, 1e-6) << "side " << side << " u_y " << u[1] << " yaw " << u[5];
      worst = std::max(worst, e);
      ++states;
    }
  }
  EXPECT_GE(states, 40);
  std::printf("CTS vs central differences on %d yawed flange states: worst %.2e\n", states, worst);
}

TEST(ContactKernel, SteepPatchAtFirstTouchIsContinuousInTheVerticalOverlap) {
  // docs/contact-theory.md §3.2: the first-touch continuation is in the normal approach
  // delta = e cos(angle). On a flange (cos ~ 0.35) a peak whose vertical overlap e is just below
  // -kTouchMargin still has delta well inside the continuation: its force must not switch on
  // when e crosses -kTouchMargin (found by the continuity scan with 25 mrad of yaw: 0.72 N).
  const ContactKernel k(s1002Setup(+1));
  const SegmentGeometry g = geometry(+1);
  Vec18 u = Vec18::Zero();
  u[1] = 7.0e-3;
  u[5] = 0.02;
  auto at = [&](double target) {
    Vec18 w = u;
    w[2] = -1e-3;
    for (int it = 0; it < 30; ++it) {
      const OverlapPeaks pk = k.search(g, w);
      w[2] += (pk.gMax - target) / std::cos(0.025);
    }
    return k.evaluate(g, w, Vec18::Zero());
  };
  const ContactResult below = at(-kTouchMargin * 1.001), above = at(-kTouchMargin * 0.999);
  ASSERT_EQ(below.nPatches, 1);
  ASSERT_EQ(above.nPatches, 1);
  EXPECT_GT(std::fabs(below.patch[0].contactAngle), 1.0);  // a flange patch
  EXPECT_GT(below.patch[0].N, 0.0);
  EXPECT_NEAR(below.patch[0].N, above.patch[0].N, 0.01 * above.patch[0].N);
}
