// wri_continuity_scan: looks for jumps in the contact kernel's resisting force R(u, v) of the
// S1002 / UIC60 1:40 pair (docs/results/contact-robustness.md).
//   wri_continuity_scan sweep [wheelLoad N = 5000] [yMax mm = 6]
//       quasi-static lateral sweep in 1 um steps at a constant vertical wheel load
//   wri_continuity_scan paths [nPaths = 1000] [seed = 1] [csv file or -] [yawMax mrad = 5]
//       random straight paths through the 18 displacement DOFs (1 um / 1 urad per step) from
//       tread, flange-root, flange, two-point and near-lift-off states; per path, the largest
//       |dR| of a step against the median of its 10 neighbouring steps in contact. A step
//       above 10x that median counts as a jump unless the exact tangent at one of its ends
//       explains it (|dR| <= 3 |K du|: steep but continuous, e.g. leaving contact).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "ContactKernel.h"

using namespace wri;

namespace {

ContactSetup pairSetup() {
  ContactSetup s;
  s.wheel = makeS1002();
  s.rail = makeUIC60();
  s.cant = std::atan(1.0 / 40);
  s.V = 20.0;
  return s;
}

SegmentGeometry pairGeometry() {  // standard gauge: tread datum 3.04 mm inside the rail centre line
  SegmentGeometry g;
  g.railI = {0.0, 0.75304, 0.0};
  g.railJ = {0.6, 0.75304, 0.0};
  g.wheel = {0.25, 0.75, 0.43};
  g.xStation = 0.25;
  return g;
}

int sweep(double W, double yMax) {
  ContactKernel k(pairSetup());
  const SegmentGeometry g = pairGeometry();
  Vec18 u = Vec18::Zero(), v = Vec18::Zero();
  u[2] = -1e-4;
  std::vector<double> fy;
  std::vector<int> patches;
  const int n = static_cast<int>(yMax / 1e-6);
  for (int i = 0; i <= n; ++i) {
    u[1] = i * 1e-6;
    // Vertical equilibrium |Fz| = W by Newton on the wheel height (Hertz: dF/dz = 1.5 F / delta).
    ContactResult r;
    for (int it = 0; it < 50; ++it) {
      r = k.evaluate(g, u, v);
      if (r.nPatches == 0) {
        u[2] -= 1e-5;
        continue;
      }
      const double f = std::fabs(r.Rw[2]), pen = std::max(r.patch[0].normalApproach, 1e-8);
      if (std::fabs(W - f) < 1e-9 * W) break;
      u[2] -= (W - f) / (1.5 * f / pen);
    }
    fy.push_back(r.Rw[1]);
    patches.push_back(r.nPatches);
  }
  std::printf("# S1002 / UIC60 1:40, wheel load %.0f N, lateral sweep 0 .. %.1f mm in 1 um steps\n", W, yMax * 1e3);
  std::printf("# y [mm]  patches before -> after  dFy [N]  (neighbouring steps)\n");
  int jumps = 0;
  for (std::size_t i = 2; i + 1 < fy.size(); ++i) {
    if (patches[i] == 0 || patches[i - 1] == 0) continue;  // equilibrium not found: not a kernel jump
    const double d = fy[i] - fy[i - 1], around = 0.5 * (std::fabs(fy[i - 1] - fy[i - 2]) + std::fabs(fy[i + 1] - fy[i]));
    if (std::fabs(d) > 20.0 * around + 5.0) {
      std::printf("%8.3f  %d -> %d  %9.1f  (%.2f)\n", i * 1e-3, patches[i - 1], patches[i], d, around);
      ++jumps;
    }
  }
  std::printf("# %d jumps\n", jumps);
  return 0;
}

const char* kRegimes[] = {"tread", "flange root", "flange", "two-point", "near lift-off"};

struct PathResult {
  int regime, steps, jumps, patchesMin, patchesMax;
  double worstRatio, worstJump, medianStep, maxR;
};

/// Straight path from a random state of the regime: nSteps steps of du (1 um / 1 urad
/// components of a random direction), each step's |dR| against its neighbours' median.
double gYawMax = 5e-3;  ///< the start states' yaw is uniform in +-gYawMax [rad]

PathResult runPath(const ContactKernel& k, const SegmentGeometry& g, int regime, std::mt19937& rng, int nSteps) {
  std::uniform_real_distribution<double> U(-1, 1);
  Vec18 u = Vec18::Zero(), v = Vec18::Zero();
  const double yRange[5][2] = {{-3e-3, 4.5e-3}, {5.0e-3, 6.3e-3}, {6.3e-3, 9.0e-3}, {5.5e-3, 7.5e-3}, {-3e-3, 8e-3}};
  u[0] = 0.2 * U(rng);
  u[1] = yRange[regime][0] + (yRange[regime][1] - yRange[regime][0]) * 0.5 * (1 + U(rng));
  u[3] = 2e-3 * U(rng);
  u[4] = 1e-2 * U(rng);
  u[5] = gYawMax * U(rng);
  for (int i = 6; i < 18; ++i) u[i] = (i % 6 < 3 ? 2e-4 : 1e-3) * U(rng);
  for (int i = 0; i < 18; ++i) v[i] = (i % 6 < 3 ? 0.05 : 0.02) * U(rng);
  // Wheel height: the largest overlap at the target (near lift-off: -2 .. +3 um).
  const double target = regime == 4 ? 0.5e-6 + 2.5e-6 * U(rng) : 2e-5 + 1.3e-4 * 0.5 * (1 + U(rng));
  u[2] = -0.01;
  for (int it = 0; it < 8; ++it) {
    const OverlapPeaks pk = k.search(g, u);
    if (!std::isfinite(pk.gMax)) break;
    u[2] += (pk.gMax - target) / std::cos(0.025);
  }
  Vec18 dir;
  for (int i = 0; i < 18; ++i) dir[i] = U(rng) * 1e-6;  // 1 um or 1 urad per step and component
  std::vector<double> d(nSteps), rn(nSteps);
  std::vector<int> np(nSteps);
  PathResult res{regime, nSteps, 0, 99, 0, 0, 0, 0, 0};
  ContactResult prev = k.evaluate(g, u, v);
  for (int s = 0; s < nSteps; ++s) {
    u += dir;
    const ContactResult r = k.evaluate(g, u, v);
    d[s] = (r.R - prev.R).norm();
    rn[s] = r.R.norm();
    np[s] = r.nPatches;
    res.maxR = std::max(res.maxR, r.R.norm());
    res.patchesMin = std::min(res.patchesMin, r.nPatches);
    res.patchesMax = std::max(res.patchesMax, r.nPatches);
    prev = r;
  }
  std::vector<double> all = d;
  std::nth_element(all.begin(), all.begin() + all.size() / 2, all.end());
  res.medianStep = all[all.size() / 2];
  const int w = 5;
  for (int s = 0; s < nSteps; ++s) {
    double nb[2 * w];
    int m = 0;
    for (int j = std::max(0, s - w); j <= std::min(nSteps - 1, s + w); ++j)
      if (j != s) nb[m++] = d[j];
    // Neighbours out of contact (dR = 0) say nothing about the scale of the steps in contact.
    int mp = 0;
    for (int j = 0; j < m; ++j)
      if (nb[j] > 0) nb[mp++] = nb[j];
    std::nth_element(nb, nb + mp / 2, nb + mp);
    const double med = mp ? nb[mp / 2] : 0.0;
    // Round-off floor: 1e-12 of the path's force (a ratio of two round-off steps means nothing).
    double ratio = d[s] / (med + 1e-12 * res.maxR + 1e-12);
    if (ratio > 10.0) {
      // A candidate: is the step explained by the exact tangent at either end (a steep but
      // continuous force, e.g. leaving contact within a few steps)? Then it is no jump.
      const Vec18 u0 = u - (nSteps - s) * dir, u1 = u0 + dir;
      ContactTangent t0, t1;
      k.evaluate(g, u0, v, TangentMode::CTS, t0);
      k.evaluate(g, u1, v, TangentMode::CTS, t1);
      const double slope = std::max((t0.K * dir).norm(), (t1.K * dir).norm());
      ratio = std::min(ratio, d[s] / (3.0 * slope + 1e-12 * res.maxR + 1e-12) * 10.0);
    }
    if (ratio > res.worstRatio) {
      res.worstRatio = ratio;
      res.worstJump = d[s];
    }
    if (ratio > 10.0) {
      ++res.jumps;
      if (std::getenv("WRI_SCAN_VERBOSE"))
      {
        std::printf("  jump: regime %s step %d |dR| %.4g median %.4g |R| %.4g patches %d -> %d\n", kRegimes[regime], s,
                    d[s], med, rn[s], s > 0 ? np[s - 1] : -1, np[s]);
        for (int q = s - 1; q <= s + 1; ++q) {
          const Vec18 uq = u - (nSteps - 1 - q) * dir;
          const OverlapPeaks pk = k.search(g, uq);
          const ContactResult r = k.evaluate(g, uq, v);
          std::printf("    step %d peaks %d:", q, pk.n);
          for (int i = 0; i < pk.n; ++i) std::printf(" [s %.4f mm g %.4g um%s]", pk.s[i] * 1e3, pk.g[i] * 1e6, pk.boundary[i] ? " B" : "");
          for (int i = 0; i + 1 < pk.n; ++i) std::printf(" valley %.4f%s", pk.sValley[i] * 1e3, pk.valleyOffRail[i] ? " off" : "");
          std::printf(" | patches %d:", r.nPatches);
          for (int i = 0; i < r.nPatches; ++i) std::printf(" (N %.4g s %.4f shared %.4g)", r.patch[i].N, r.patch[i].sWheel * 1e3, r.patch[i].sharedPenetration * 1e6);
          std::printf("\n");
          if (std::getenv("WRI_SCAN_FINE") && q == s) {
            for (int f = 0; f <= 20; ++f) {
              const Vec18 uf = uq - dir + dir * (f / 20.0);
              const ContactResult rf = k.evaluate(g, uf, v);
              std::printf("      %.2f:", f / 20.0);
              for (int i = 0; i < rf.nPatches; ++i)
                std::printf(" (N %.6g s %.5f shared %.5g a %.4g b %.4g)", rf.patch[i].N, rf.patch[i].sWheel * 1e3,
                            rf.patch[i].sharedPenetration * 1e6, rf.patch[i].a * 1e3, rf.patch[i].b * 1e3);
              std::printf("\n");
            }
          }
        }
      }
    }
  }
  return res;
}

int paths(int nPaths, unsigned seed, const char* csv) {
  const ContactKernel k(pairSetup());
  const SegmentGeometry g = pairGeometry();
  std::mt19937 rng(seed);
  std::vector<PathResult> all;
  FILE* f = csv ? std::fopen(csv, "w") : nullptr;
  if (csv && !f) {
    std::fprintf(stderr, "wri_continuity_scan: cannot write %s\n", csv);
    return 2;
  }
  if (f) std::fprintf(f, "# path regime patchesMin patchesMax worstRatio worstJump[N] medianStep[N] maxR[N]\n");
  for (int p = 0; p < nPaths; ++p) {
    const PathResult r = runPath(k, g, p % 5, rng, 400);
    all.push_back(r);
    if (f)
      std::fprintf(f, "%d %d %d %d %.4g %.4g %.4g %.4g\n", p, r.regime, r.patchesMin, r.patchesMax, r.worstRatio,
                   r.worstJump, r.medianStep, r.maxR);
  }
  if (f) std::fclose(f);
  std::printf("| start regime | paths | in contact throughout | with 2+ patches | largest step / neighbours' median | paths with a step > 10x |\n");
  std::printf("|---|---|---|---|---|---|\n");
  int total = 0;
  for (int reg = 0; reg < 5; ++reg) {
    int n = 0, contact = 0, multi = 0, bad = 0;
    double worst = 0;
    for (const PathResult& r : all) {
      if (r.regime != reg) continue;
      ++n;
      contact += r.patchesMin > 0;
      multi += r.patchesMax > 1;
      bad += r.jumps > 0;
      worst = std::max(worst, r.worstRatio);
    }
    total += bad;
    std::printf("| %s | %d | %d | %d | %.2f | %d |\n", kRegimes[reg], n, contact, multi, worst, bad);
  }
  std::printf("# %d of %d paths have a step above 10x its neighbours' median\n", total, nPaths);
  return total > 0 ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "sweep";
  if (mode == "sweep") {
    const double W = argc > 2 ? std::atof(argv[2]) : 5000.0;
    const double yMax = (argc > 3 ? std::atof(argv[3]) : 6.0) * 1e-3;
    if (!(W > 0) || !(yMax > 0)) {
      std::fprintf(stderr, "usage: wri_continuity_scan sweep [wheelLoad N > 0] [yMax mm > 0]\n");
      return 2;
    }
    return sweep(W, yMax);
  }
  if (mode == "paths") {
    const int n = argc > 2 ? std::atoi(argv[2]) : 1000;
    const unsigned seed = argc > 3 ? static_cast<unsigned>(std::atoi(argv[3])) : 1u;
    if (n < 1) {
      std::fprintf(stderr, "usage: wri_continuity_scan paths [nPaths >= 1] [seed] [csv file or -] [yawMax mrad >= 0]\n");
      return 2;
    }
    if (argc > 5) {
      char* end = nullptr;
      const double mrad = std::strtod(argv[5], &end);
      if (end == argv[5] || *end != '\0' || !(mrad >= 0.0) || !std::isfinite(mrad)) {
        std::fprintf(stderr, "wri_continuity_scan paths: yawMax must be a number of mrad >= 0, got '%s'\n", argv[5]);
        return 2;
      }
      gYawMax = mrad * 1e-3;
    }
    const bool csv = argc > 4 && std::string(argv[4]) != "-";
    return paths(n, seed, csv ? argv[4] : nullptr);
  }
  std::fprintf(stderr, "usage: wri_continuity_scan sweep|paths ...\n");
  return 2;
}
