// wri_continuity_scan: sweeps the lateral wheel displacement of the S1002 / UIC60 1:40 pair in
// 1 um steps at a constant vertical wheel load and lists where the lateral contact force jumps
// (docs/wri-element.md, Known behaviour): the evidence for the kernel's residual discontinuity.
//   wri_continuity_scan [wheelLoad N = 5000] [yMax mm = 6]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "ContactKernel.h"

using namespace wri;

int main(int argc, char** argv) {
  const double W = argc > 1 ? std::atof(argv[1]) : 5000.0;
  const double yMax = (argc > 2 ? std::atof(argv[2]) : 6.0) * 1e-3;
  if (!(W > 0) || !(yMax > 0)) {
    std::fprintf(stderr, "usage: wri_continuity_scan [wheelLoad N > 0] [yMax mm > 0]\n");
    return 2;
  }
  ContactSetup s;
  s.wheel = makeS1002();
  s.rail = makeUIC60();
  s.cant = std::atan(1.0 / 40);
  s.V = 20.0;
  ContactKernel k(s);
  SegmentGeometry g;  // standard gauge: tread datum 3.04 mm inside the rail centre line
  g.railI = {0.0, 0.75304, 0.0};
  g.railJ = {0.6, 0.75304, 0.0};
  g.wheel = {0.25, 0.75, 0.43};
  g.xStation = 0.25;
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
