// Cost of one WRI kernel call: R alone, R + CTS (forward-mode AD), R + central and forward
// perturbation tangents, on a tread and a flange state (S1002 / UIC60 1:40, Polach).
#include <benchmark/benchmark.h>

#include <cmath>

#include "ContactKernel.h"

using namespace wri;

namespace {

struct Case {
  ContactKernel k;
  SegmentGeometry g;
  Vec18 u, v;
  explicit Case(double dy) : k(makeSetup()) {
    g.railI = {0, 0.75304, 0};
    g.railJ = {0.6, 0.75304, 0};
    g.wheel = {0.25, 0.75, 0.43};
    g.xStation = 0.25;
    u.setZero();
    v.setZero();
    u[1] = dy;
    u[2] = -0.02;
    for (int it = 0; it < 4; ++it) {  // 0.1 mm penetration
      ContactResult r = k.evaluate(g, u, v);
      u[2] += r.patch[0].penetration - 1e-4;
    }
    v[1] = 0.02;
    v[5] = 0.01;
  }
  static ContactSetup makeSetup() {
    ContactSetup s;
    s.wheel = makeS1002();
    s.rail = makeUIC60();
    s.cant = std::atan(1.0 / 40);
    s.V = 20.0;
    s.creep = CreepLaw::Polach;
    return s;
  }
};

Case& tread() {
  static Case c(2e-3);
  return c;
}
Case& flange() {
  static Case c(6.5e-3);
  return c;
}

void BM_R(benchmark::State& st, Case& (*c)()) {
  Case& cs = c();
  for (auto _ : st) benchmark::DoNotOptimize(cs.k.evaluate(cs.g, cs.u, cs.v));
}
void BM_CTS(benchmark::State& st, Case& (*c)()) {
  Case& cs = c();
  ContactTangent t;
  for (auto _ : st) benchmark::DoNotOptimize(cs.k.evaluate(cs.g, cs.u, cs.v, TangentMode::CTS, t));
}
void BM_Central(benchmark::State& st, Case& (*c)()) {
  Case& cs = c();
  ContactTangent t;
  for (auto _ : st)
    benchmark::DoNotOptimize(cs.k.evaluate(cs.g, cs.u, cs.v, TangentMode::PerturbCentral, t));
}
void BM_Forward(benchmark::State& st, Case& (*c)()) {
  Case& cs = c();
  ContactTangent t;
  for (auto _ : st)
    benchmark::DoNotOptimize(cs.k.evaluate(cs.g, cs.u, cs.v, TangentMode::PerturbForward, t));
}

}  // namespace

BENCHMARK_CAPTURE(BM_R, tread, tread)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_CTS, tread, tread)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Central, tread, tread)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Forward, tread, tread)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_R, flange, flange)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_CTS, flange, flange)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Central, flange, flange)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Forward, flange, flange)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
