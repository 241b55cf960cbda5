// The Manchester contact benchmark, case, through the WRI contact kernel: 21 wheelset
// positions x 2 wheels against CONTACT's exact results; writes docs/results/manchester-benchmark.md.
//
// Usage: manchester_a22 <reference_a22.csv> <out.md> [--check] [--csv ours.csv]
// --check: exit non-zero unless the medians meet the levels in checkLevels() (the CTest).
// --csv: also write every case's results, one row per creep law, wheel and case (the Tcl model
// examples/benchmarks/manchester_a22/manchester_a22.tcl is compared with them).
// Each wheel is its own problem, as in the benchmark: lateral position, roll, yaw and pitch
// rate prescribed, the wheel height found so that the vertical force is 10 kN.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "BoundedFile.h"
#include "ContactKernel.h"

using namespace wri;

namespace {

/// One row of the reference (CONTACT's frame: x forward, y towards the right rail, z down; mm).
struct Ref {
  std::string wheel;
  int kase = 0;
  double y, z, roll, yaw, vx, vpitch, ftx, fty, ftz, xtr, ytr, ztr, delta, yr, zr, xw, yw, zw, veloc,
      cksi, ceta, cphi, fn, fx, fs, approach, pmax;
};

std::vector<Ref> readReference(const std::string& path) {
  // A regular file of bounded size (a directory read as empty, /dev/zero until memory ran out).
  try {
    checkInputFile(path, "reference", 16u << 20);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "manchester_a22: %s\n", e.what());
    std::exit(2);
  }
  std::ifstream in(path);
  if (!in) {
    std::fprintf(stderr, "manchester_a22: cannot read '%s'\n", path.c_str());
    std::exit(2);
  }
  std::vector<Ref> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream is(line);
    Ref r;
    is >> r.wheel >> r.kase >> r.y >> r.z >> r.roll >> r.yaw >> r.vx >> r.vpitch >> r.ftx >> r.fty >> r.ftz >>
        r.xtr >> r.ytr >> r.ztr >> r.delta >> r.yr >> r.zr >> r.xw >> r.yw >> r.zw >> r.veloc >> r.cksi >>
        r.ceta >> r.cphi >> r.fn >> r.fx >> r.fs >> r.approach >> r.pmax;
    if (!is) {
      std::fprintf(stderr, "manchester_a22: bad row in '%s': %s\n", path.c_str(), line.c_str());
      std::exit(2);
    }
    // Only the benchmark's two wheels ("middle" used to be taken as the right one).
    if (r.wheel != "left" && r.wheel != "right") {
      std::fprintf(stderr, "manchester_a22: '%s': wheel '%s' in row '%s': expected left or right\n", path.c_str(),
                   r.wheel.c_str(), line.c_str());
      std::exit(2);
    }
    out.push_back(r);
  }
  if (out.empty()) {
    std::fprintf(stderr, "manchester_a22: '%s' holds no reference rows\n", path.c_str());
    std::exit(2);
  }
  return out;
}

/// The same quantities from wrisees, already in CONTACT's frame and units.
struct Ours {
  bool ok = false;
  int patches = 0;
  double zWheel, delta, yr, xw, yw, cksi, ceta, cphi, fn, fnTotal, fx, fs, approach, pmax;
};

constexpr double kE0 = 0.75;        // half the distance between the tread datums [m]
constexpr double kLoad = 10000.0;   // vertical force per wheel [N]
constexpr double kSpeed = 2.0;      // VX_WS [m/s]

struct Bench {
  std::vector<ContactKernel> kernel;  // [0]: CONTACT's left wheel (wrisees side +1), [1]: right (side -1)
  SegmentGeometry geo[2];
  double yHigh = 0.0;     // track-frame lateral position of the canted head's highest point [m]
};

Bench makeBench(CreepLaw law) {
  Bench b;
  const double cant = std::atan(1.0 / 40);
  ContactSetup s;
  s.wheel = makeS1002();
  s.rail = makeUIC60();
  s.cant = cant;
  s.r0 = 0.46;
  s.nu = 0.28;
  s.E = 2.0 * 82e9 * (1.0 + s.nu);
  s.mu = 0.3;
  s.V = kSpeed;
  s.creep = law;
  const double Yr = railOriginForGauge(*s.rail, cant);
  for (int k = 0; k < 2; ++k) {
    const int side = k == 0 ? +1 : -1;
    ContactSetup sk = s;
    sk.side = side;
    b.kernel.emplace_back(sk);
    SegmentGeometry g;
    g.railI = {-0.3, side * Yr, 0.0};
    g.railJ = {0.3, side * Yr, 0.0};
    g.wheel = {0.0, side * kE0, s.r0};
    g.xStation = 0.0;
    b.geo[k] = g;
  }
  // Highest point of the canted head, in the rail's side-local lateral coordinate.
  double best = -1e9, uBest = 0.0;
  for (double u = s.rail->xmin; u <= s.rail->xmax; u += 1e-6) {
    const double z = u * std::sin(cant) + s.rail->eval(u).f * std::cos(cant);
    if (z > best) {
      best = z;
      uBest = u * std::cos(cant) - s.rail->eval(u).f * std::sin(cant);
    }
  }
  b.yHigh = Yr + uBest;
  return b;
}

/// CONTACT's frame -> ours is a half turn about x: (x, y, z) -> (x, -y, -z), rotations alike.
Ours solve(const Bench& b, const Ref& r) {
  const int k = r.wheel == "left" ? 0 : 1;
  const int side = k == 0 ? +1 : -1;
  const ContactKernel& kernel = b.kernel[k];
  const SegmentGeometry& g = b.geo[k];
  const double y = -r.y * 1e-3, phi = r.roll, psi = -r.yaw;
  const double e = side * kE0;
  Vec18 u = Vec18::Zero(), v = Vec18::Zero();
  // Wheel centre of a rigid wheelset: centre + Rz(psi) Rx(phi) (0, e, 0).
  u[0] = -std::sin(psi) * std::cos(phi) * e;
  u[1] = y + e * (std::cos(psi) * std::cos(phi) - 1.0);
  u[3] = phi;
  u[5] = psi;
  v[4] = -r.vpitch - kSpeed / kernel.setup().r0;  // pitch rate on top of the nominal V / r0
  // Seat the wheel, then Newton on its height for the vertical force.
  kernel.search(g, u);
  u[2] = -std::max(0.0, kernel.lastClearance()) - 20e-6;
  Ours o;
  ContactResult res;
  for (int it = 0; it < 50; ++it) {
    ContactTangent t;
    res = kernel.evaluate(g, u, v, TangentMode::CTS, t);
    const double f = -res.Rw[2] - kLoad;
    if (res.nPatches == 0 || t.K(2, 2) <= 0) {
      u[2] -= 10e-6;
      continue;
    }
    const double dz = f / t.K(2, 2);  // d(-Rw_z)/du_z = -K(2,2) < 0
    u[2] += dz;
    if (std::fabs(f) < 1e-6 * kLoad) {
      o.ok = true;
      break;
    }
  }
  if (!o.ok) return o;
  res = kernel.evaluate(g, u, v);
  const PatchInfo& p = res.patch[0];
  o.patches = res.nPatches;
  o.zWheel = -(g.wheel.z() + u[2]) * 1e3;  // z down, as CONTACT
  o.delta = side > 0 ? p.contactAngle : -p.contactAngle;
  const double lateral = std::fabs(p.point[1]);
  o.yr = (k == 1 ? 1.0 : -1.0) * (lateral - b.yHigh) * 1e3;
  o.xw = p.lead * 1e3;
  o.yw = (k == 1 ? 1.0 : -1.0) * p.sWheel * 1e3;
  if (std::getenv("MANCHESTER_DEBUG"))
    std::fprintf(stderr, "%s %d: a %.3f b %.3f mm N %.0f Fx %.0f Fy %.0f xi %.4g %.4g %.4g\n", r.wheel.c_str(), r.kase,
                 p.a * 1e3, p.b * 1e3, p.N, p.Fx, p.Fy, p.xi_x, p.xi_y, p.spin);
  o.cksi = -p.xi_x;
  o.ceta = p.xi_y;
  o.cphi = p.spin * 1e-3;  // CONTACT: rad/mm
  o.fn = p.N;
  o.fnTotal = 0.0;
  for (int j = 0; j < res.nPatches; ++j) o.fnTotal += res.patch[j].N;
  o.fx = -p.Fx;
  o.fs = p.Fy;
  o.approach = p.normalApproach * 1e3;
  o.pmax = p.p0 * 1e-6;
  return o;
}

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}
double maxOf(const std::vector<double>& v) { return v.empty() ? NAN : *std::max_element(v.begin(), v.end()); }

/// Regimes by the reference's contact angle; "flange" is the y >= 6.5 mm on the flanging wheel.
std::string regime(const Ref& r) {
  const double a = std::fabs(r.delta);
  if (a >= 0.6) return "flange";
  if (a >= 0.2) return "flange root (conformal)";
  return "tread";
}

}  // namespace

int main(int argc, char** argv) {
  const char* usage = "usage: manchester_a22 <reference_a22.csv> <out.md> [--check] [--csv ours.csv]\n";
  if (argc < 3) {
    std::fprintf(stderr, "%s", usage);
    return 2;
  }
  bool check = false;
  std::string csvPath;
  for (int i = 3; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--check") check = true;
    else if (a == "--csv" && i + 1 < argc) csvPath = argv[++i];
    else {
      std::fprintf(stderr, "manchester_a22: unknown argument '%s'\n%s", a.c_str(), usage);
      return 2;
    }
  }
  const std::vector<Ref> refs = readReference(argv[1]);
  struct Law {
    CreepLaw law;
    const char* name;
    std::vector<Ours> ours;
  };
  std::vector<Law> laws = {{CreepLaw::Polach, "Polach (the default)", {}},
                           {CreepLaw::ShenHedrickElkins, "Shen-Hedrick-Elkins (-creep she)", {}}};
  for (Law& L : laws) {
    const Bench bench = makeBench(L.law);
    L.ours.reserve(refs.size());
    for (const Ref& r : refs) L.ours.push_back(solve(bench, r));
  }

  FILE* f = std::fopen(argv[2], "w");
  if (!f) {
    std::fprintf(stderr, "manchester_a22: cannot write '%s'\n", argv[2]);
    return 2;
  }
  std::fprintf(f, "# Manchester contact benchmark, case A-2.2\n\n");
  std::fprintf(f, "Written by `build/manchester_a22 examples/benchmarks/manchester_a22/reference_a22.csv "
                  "docs/results/manchester-benchmark.md` (the setup and conventions: docs/contact-theory.md §8).\n\n");
  std::fprintf(f, "Reference: CONTACT's exact non-Hertzian results (eve70a/CONTACT `examples/mbench_a22_*.ref_out`, "
                  "extracted to `examples/benchmarks/manchester_a22/reference_a22.csv`). Ours: the WRI kernel "
                  "(3D contact search, Hertz per patch) with the same positions, roll, yaw, pitch rate and 10 kN "
                  "vertical force per wheel, with two creep force laws. All in CONTACT's frame (x forward, y towards "
                  "the right rail, z down; mm, rad, N, MPa). dz: wheel-centre height change from case 1 (up positive).\n\n");
  auto wheelZref = [](const Ref& r) {  // CONTACT's wheel centre: z_ws + e_y sin(roll), e_y = -+750 mm
    const double ey = r.wheel == "left" ? -750.0 : 750.0;
    return r.z + ey * std::sin(r.roll);
  };
  // Case 1's wheel-centre heights, ours and CONTACT's, per wheel: the datum of dz.
  auto caseOneHeights = [&](const std::vector<Ours>& ours, double* z1, double* z1ref) {
    for (std::size_t i = 0; i < refs.size(); ++i)
      if (refs[i].kase == 1) {
        const int k = refs[i].wheel == "left" ? 0 : 1;
        z1[k] = ours[i].zWheel;
        z1ref[k] = wheelZref(refs[i]);
      }
  };
  struct Medians {
    double pos, fn, fs, dz;
  };
  std::vector<std::vector<std::pair<std::string, Medians>>> medians(laws.size());
  // Summaries first (what a reader looks for), then the cases.
  std::fprintf(f, "## Summary per regime (median / max of the deviation)\n\n");
  for (std::size_t li = 0; li < laws.size(); ++li) {
    const std::vector<Ours>& ours = laws[li].ours;
    double z1[2] = {NAN, NAN}, z1ref[2] = {NAN, NAN};
    caseOneHeights(ours, z1, z1ref);
    std::fprintf(f, "### %s\n\n", laws[li].name);
    std::fprintf(f, "| regime | cases | lead [mm] | wheel pos. [mm] | rail pos. [mm] | angle [rad] | approach | FN | FX [N] | FS | dz [mm] |\n"
                    "|---|---|---|---|---|---|---|---|---|---|---|\n");
    for (const char* reg : {"tread", "flange root (conformal)", "flange"}) {
      std::vector<double> dl, dyw, dyr, dd, da, dn, dfx, dfs, dz;
      for (std::size_t i = 0; i < refs.size(); ++i) {
        const Ref& r = refs[i];
        const Ours& o = ours[i];
        if (regime(r) != reg || !o.ok) continue;
        const int k = r.wheel == "left" ? 0 : 1;
        dl.push_back(std::fabs(o.xw - r.xw));
        dyw.push_back(std::fabs(o.yw - r.yw));
        dyr.push_back(std::fabs(o.yr - r.yr));
        dd.push_back(std::fabs(o.delta - r.delta));
        da.push_back(std::fabs(o.approach / r.approach - 1.0) * 100);
        dn.push_back(std::fabs(o.fn / r.fn - 1.0) * 100);
        dfx.push_back(std::fabs(o.fx - r.fx));
        dfs.push_back(std::fabs(o.fs / r.fs - 1.0) * 100);
        dz.push_back(std::fabs((o.zWheel - z1[k]) - (wheelZref(r) - z1ref[k])));
      }
      std::fprintf(f, "| %s | %zu | %.3f / %.3f | %.3f / %.3f | %.3f / %.3f | %.4f / %.4f | %.2f / %.2f %% | "
                      "%.2f / %.2f %% | %.0f / %.0f | %.1f / %.1f %% | %.3f / %.3f |\n",
                   reg, dl.size(), median(dl), maxOf(dl), median(dyw), maxOf(dyw), median(dyr), maxOf(dyr),
                   median(dd), maxOf(dd), median(da), maxOf(da), median(dn), maxOf(dn), median(dfx), maxOf(dfx),
                   median(dfs), maxOf(dfs), median(dz), maxOf(dz));
      medians[li].push_back({reg, {std::max(median(dyw), median(dyr)), median(dn), median(dfs), median(dz)}});
    }
    std::fprintf(f, "\n");
  }
  for (std::size_t li = 0; li < laws.size(); ++li) {
    const std::vector<Ours>& ours = laws[li].ours;
    double z1[2] = {NAN, NAN}, z1ref[2] = {NAN, NAN};
    caseOneHeights(ours, z1, z1ref);
    for (const char* wheel : {"left", "right"}) {
      std::fprintf(f, "## %s wheel, %s\n\n", wheel, laws[li].name);
      std::fprintf(f, "| case | y | yaw | lead XCP(W) | wheel YCP(W) | rail YCP(R) | angle | approach | FN | FX | FS | "
                      "p0 | dz | CKSI [1e-3] | CETA [1e-3] | CPHI [1e-3/mm] | patches (sum FN) |\n"
                      "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
      for (std::size_t i = 0; i < refs.size(); ++i) {
        const Ref& r = refs[i];
        const Ours& o = ours[i];
        if (r.wheel != wheel) continue;
        const int k = r.wheel == "left" ? 0 : 1;
        if (!o.ok) {
          std::fprintf(f, "| %d | %.1f | %.1f | no equilibrium found ||||||||||||||\n", r.kase, r.y, r.yaw * 1e3);
          continue;
        }
        std::fprintf(f,
                     "| %d | %.1f | %.1f | %.2f / %.2f | %.2f / %.2f | %.2f / %.2f | %.4f / %.4f | %.4f / %.4f | "
                     "%.0f / %.0f | %.0f / %.0f | %.0f / %.0f | %.0f / %.0f | %.3f / %.3f | %.2f / %.2f | %.2f / %.2f | "
                     "%.3f / %.3f | %d (%.0f) |\n",
                     r.kase, r.y, r.yaw * 1e3, o.xw, r.xw, o.yw, r.yw, o.yr, r.yr, o.delta, r.delta, o.approach,
                     r.approach, o.fn, r.fn, o.fx, r.fx, o.fs, r.fs, o.pmax, r.pmax, -(o.zWheel - z1[k]),
                     -(wheelZref(r) - z1ref[k]), o.cksi * 1e3, r.cksi * 1e3, o.ceta * 1e3, r.ceta * 1e3,
                     o.cphi * 1e3, r.cphi * 1e3, o.patches, o.fnTotal);
      }
      std::fprintf(f, "\nEach cell: ours / CONTACT.\n\n");
    }
  }
  std::fclose(f);
  if (!csvPath.empty()) {
    FILE* c = std::fopen(csvPath.c_str(), "w");
    if (!c) {
      std::fprintf(stderr, "manchester_a22: cannot write '%s'\n", csvPath.c_str());
      return 2;
    }
    // CONTACT's frame and units, as in the report: wheel-centre height [mm, z down], FN, FX, FS [N],
    // creepages CKSI, CETA [-] and CPHI [rad/mm] of the first patch.
    std::fprintf(c, "law,wheel,case,ok,zWheel,fn,fx,fs,cksi,ceta,cphi\n");
    for (std::size_t li = 0; li < laws.size(); ++li)
      for (std::size_t i = 0; i < refs.size(); ++i) {
        const Ours& o = laws[li].ours[i];
        std::fprintf(c, "%s,%s,%d,%d,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g\n", li == 0 ? "polach" : "she",
                     refs[i].wheel.c_str(), refs[i].kase, o.ok ? 1 : 0, o.zWheel, o.fn, o.fx, o.fs, o.cksi, o.ceta,
                     o.cphi);
      }
    std::fclose(c);
  }
  int failed = 0;
  for (const Law& L : laws)
    for (const Ours& o : L.ours) failed += !o.ok;
  std::printf("manchester_a22: %zu cases x %zu creep laws, %d without equilibrium; wrote %s\n", refs.size(),
              laws.size(), failed, argv[2]);
  if (failed) return 1;
  if (check) {
    // The levels reached with the 3D search (docs/contact-theory.md §8): positions [mm], FN and
    // FS [%], height [mm], per creep law.
    struct Level {
      std::size_t law;
      const char* regime;
      double pos, fn, fs, dz;
    };
    const Level levels[] = {{0, "tread", 0.1, 0.3, 2.0, 0.005}, {0, "flange", 0.1, 6.0, 20.0, 0.01},
                            {1, "tread", 0.1, 0.3, 5.0, 0.005}, {1, "flange", 0.1, 5.0, 20.0, 0.01}};
    int bad = 0;
    for (const Level& l : levels)
      for (const auto& [name, m] : medians[l.law]) {
        if (name != l.regime) continue;
        const bool ok = m.pos <= l.pos && m.fn <= l.fn && m.fs <= l.fs && m.dz <= l.dz;
        std::printf("%s, %s: position %.3f mm (<= %.2f), FN %.2f %% (<= %.1f), FS %.1f %% (<= %.0f), height %.4f mm "
                    "(<= %.3f): %s\n", laws[l.law].name, name.c_str(), m.pos, l.pos, m.fn, l.fn, m.fs, l.fs, m.dz,
                    l.dz, ok ? "ok" : "FAILED");
        bad += !ok;
      }
    return bad ? 1 : 0;
  }
  return 0;
}
