// Contact geometry of a rigid S1002 wheelset on UIC60 1:40 rails (standard gauge 1435 mm
// at 14 mm below the rail top, flange backs 1360 mm): rolling-radius difference, contact
// angles and positions for lateral displacements 0..10 mm, and the EN 15302 equivalent
// conicity. Writes a CSV table and a summary; docs/contact-geometry.md shows the result.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "ContactKernel.h"

using namespace wri;

namespace {

struct Wheelset {
  ContactKernel left, right;
  SegmentGeometry gL, gR;
};

/// Both wheels touch: solve roll and height for a lateral displacement y (2x2 Newton).
bool equilibrium(const Wheelset& w, double y, double& z, double& phi, ContactResult& rl,
                 ContactResult& rr) {
  auto gaps = [&](double zz, double pp, double& gl, double& gr) {
    Vec18 u = Vec18::Zero(), v = Vec18::Zero();
    u[1] = y;
    u[3] = pp;
    // Rigid wheelset: the wheel centres move with the axle roll about the axle centre.
    u[2] = zz + 0.75 * std::sin(pp);
    rl = w.left.evaluate(w.gL, u, v);
    u[2] = zz - 0.75 * std::sin(pp);
    rr = w.right.evaluate(w.gR, u, v);
    gl = rl.nPatches ? rl.patch[0].penetration : -1.0;
    gr = rr.nPatches ? rr.patch[0].penetration : -1.0;
  };
  const double target = 1e-6;  // touching: 1 um of overlap keeps the patch under the difference steps
  for (int it = 0; it < 60; ++it) {
    double gl, gr;
    gaps(z, phi, gl, gr);
    if (gl < 0 || gr < 0) {
      z -= 1e-4;
      continue;
    }
    const double fl = gl - target, fr = gr - target;
    if (std::fabs(fl) < 1e-12 && std::fabs(fr) < 1e-12) return true;
    const double hz = 1e-9, hp = 1e-9;
    double gl1, gr1, gl2, gr2;
    gaps(z + hz, phi, gl1, gr1);
    gaps(z, phi + hp, gl2, gr2);
    const double a = (gl1 - gl) / hz, b = (gl2 - gl) / hp, c = (gr1 - gr) / hz, d = (gr2 - gr) / hp;
    const double det = a * d - b * c;
    z -= (d * fl - b * fr) / det;
    phi -= (-c * fl + a * fr) / det;
  }
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string out = argc > 1 ? argv[1] : "contact_geometry.csv";
  const double cant = std::atan(1.0 / 40);
  ContactSetup s;
  s.wheel = makeS1002();
  s.rail = makeUIC60();
  s.cant = cant;
  s.r0 = 0.46;  // Manchester benchmark wheel (920 mm)
  s.creep = CreepLaw::None;
  ContactSetup sl = s, sr = s;
  sl.side = +1;
  sr.side = -1;
  const double Yr = railOriginForGauge(*s.rail, cant);
  Wheelset w{ContactKernel(sl), ContactKernel(sr), {}, {}};
  w.gL.railI = {0, Yr, 0};
  w.gL.railJ = {1, Yr, 0};
  w.gL.wheel = {0.5, 0.75, s.r0};
  w.gL.xStation = 0.5;
  w.gR = w.gL;
  w.gR.railI.y() = w.gR.railJ.y() = -Yr;
  w.gR.wheel.y() = -0.75;
  std::printf("rail-profile origin at %.4f mm from the track centre (gauge point 717.5 mm)\n", Yr * 1e3);
  FILE* f = std::fopen(out.c_str(), "w");
  std::fprintf(f, "# S1002 / UIC60 1:40, gauge 1435 mm (14 mm), flange backs 1360 mm, r0 = 460 mm; "
                  "y > 0 moves the wheelset towards the left rail\n");
  std::fprintf(f, "y_mm,dr_mm,rL_mm,rR_mm,gammaL_rad,gammaR_rad,sL_mm,sR_mm,uL_mm,uR_mm,roll_rad,nL,nR\n");
  std::vector<double> ys, drs;
  double z = 0.0, phi = 0.0;
  for (double y = 0.0; y <= 10.0e-3 + 1e-12; y += 0.05e-3) {
    ContactResult rl, rr;
    if (!equilibrium(w, y, z, phi, rl, rr)) {
      std::fprintf(stderr, "no equilibrium at y = %.2f mm\n", y * 1e3);
      continue;
    }
    const double dr = rl.patch[0].rollingRadius - rr.patch[0].rollingRadius;
    std::fprintf(f, "%.2f,%.5f,%.5f,%.5f,%.5f,%.5f,%.3f,%.3f,%.3f,%.3f,%.6f,%d,%d\n", y * 1e3, dr * 1e3,
                 rl.patch[0].rollingRadius * 1e3, rr.patch[0].rollingRadius * 1e3,
                 rl.patch[0].contactAngle, rr.patch[0].contactAngle, rl.patch[0].sWheel * 1e3,
                 rr.patch[0].sWheel * 1e3, rl.patch[0].uRail * 1e3, rr.patch[0].uRail * 1e3, phi,
                 rl.nPatches, rr.nPatches);
    ys.push_back(y);
    drs.push_back(dr);
  }
  std::fclose(f);
  // EN 15302: integrate y'' = -dr(y)/(2 e0 r0) for amplitude yhat; tan(gamma_e) = (2 pi / lambda)^2 e0 r0.
  auto drAt = [&](double y) {
    double a = std::fabs(y);
    std::size_t i = 1;
    while (i + 1 < ys.size() && ys[i] < a) ++i;
    double t = (a - ys[i - 1]) / (ys[i] - ys[i - 1]);
    double d = drs[i - 1] + t * (drs[i] - drs[i - 1]);
    return y < 0 ? -d : d;
  };
  const double e0 = 0.75, r0 = s.r0;
  std::printf("amplitude_mm equivalent_conicity\n");
  std::string conFile = out + ".conicity";
  FILE* fc = std::fopen(conFile.c_str(), "w");
  std::fprintf(fc, "amplitude_mm,tan_gamma_e\n");
  for (double yhat = 0.5e-3; yhat <= 8e-3 + 1e-12; yhat += 0.5e-3) {
    double y = yhat, yp = 0.0, x = 0.0, dx = 2e-3;
    double xPrevCross = -1, period = 0;
    int crossings = 0;
    auto acc = [&](double yy) { return -drAt(yy) / (2 * e0 * r0); };
    while (x < 2000.0 && crossings < 3) {
      // RK4 on (y, y')
      double k1y = yp, k1v = acc(y);
      double k2y = yp + 0.5 * dx * k1v, k2v = acc(y + 0.5 * dx * k1y);
      double k3y = yp + 0.5 * dx * k2v, k3v = acc(y + 0.5 * dx * k2y);
      double k4y = yp + dx * k3v, k4v = acc(y + dx * k3y);
      double yn = y + dx / 6 * (k1y + 2 * k2y + 2 * k3y + k4y);
      double vn = yp + dx / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
      if (y > 0 && yn <= 0) {  // downward zero crossing, interpolated
        double xc = x + dx * y / (y - yn);
        if (xPrevCross >= 0) period = xc - xPrevCross;
        xPrevCross = xc;
        ++crossings;
      }
      y = yn;
      yp = vn;
      x += dx;
    }
    const double lam = period;
    const double tg = std::pow(2 * M_PI / lam, 2) * e0 * r0;
    std::printf("%.1f %.4f\n", yhat * 1e3, tg);
    std::fprintf(fc, "%.1f,%.5f\n", yhat * 1e3, tg);
  }
  std::fclose(fc);
  return 0;
}
