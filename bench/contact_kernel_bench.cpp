// Cost of one WRI kernel call: R alone, R + CTS (forward-mode AD), R + central and forward
// perturbation tangents, R + BP-network tangent (BPTS, paper Eq. 4 with the 432-output
// network of the wheelset example; and with -damping exact), on a tread and a flange state (S1002 / UIC60 1:40, Polach);
// and the CTS block's 9 columns for the low-rank solve.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "BPNetwork.h"
#include "BPTraining.h"
#include "ContactKernel.h"
#include "TangentColumns.h"

using namespace wri;

namespace {

struct Case {
  ContactKernel k;
  SegmentGeometry g;
  Vec18 u, v;
  explicit Case(double dy, double yaw = 0.0) : k(makeSetup()) {
    g.railI = {0, 0.75304, 0};
    g.railJ = {0.6, 0.75304, 0};
    g.wheel = {0.25, 0.75, 0.43};
    g.xStation = 0.25;
    u.setZero();
    v.setZero();
    u[1] = dy;
    u[5] = yaw;  // with yaw the 3D search's Newton over the strip angle takes its steps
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
Case& treadYawed() {
  static Case c(2e-3, 2e-3);
  return c;
}
Case& flangeYawed() {
  static Case c(6.5e-3, 2e-2);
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
// The 9 force-pair columns of the CTS block (docs/contact-theory.md §4.2), as the element
// builds them per formation for the low-rank solve.
void BM_TangentColumns(benchmark::State& st, Case& (*c)()) {
  Case& cs = c();
  const ContactResult r = cs.k.evaluate(cs.g, cs.u, cs.v);
  Eigen::Matrix<double, 18, 9> Q;
  for (auto _ : st) {
    exactTangentColumns(r, cs.k.shapeMatrix(cs.g, cs.u), cs.k.shapeSlope(cs.g, cs.u), Q);
    benchmark::DoNotOptimize(Q.data());
  }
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

/// The wheelset example's networks (20 hidden, 24 groups; nodal: 36/37 inputs, 432 outputs;
/// virtual: 24 inputs, 288 outputs); the weights do not change the cost, so zero epochs.
/// stiffnessOnly: the -outputs K network of -damping exact (virtual: 144 outputs, 12 groups).
BPNetwork makeNetwork(int inputs, bool stiffnessOnly = false) {
  std::mt19937 rng(1);
  std::normal_distribution<double> N(0, 1);
  const int outputs = (inputs == kVirtualInputs ? 288 : 432) / (stiffnessOnly ? 2 : 1);
  Eigen::MatrixXd X(40, inputs), Y(40, outputs);
  for (int i = 0; i < X.size(); ++i) X.data()[i] = N(rng);
  for (int i = 0; i < Y.size(); ++i) Y.data()[i] = N(rng);
  BPNetwork::TrainOptions o;
  o.hidden = 20;
  o.groups = stiffnessOnly ? 12 : 24;
  o.maxEpochs = 0;
  o.threads = 1;
  return BPNetwork::train(X, Y, o);
}

/// What the element does per iteration in BP mode: R from the kernel, the network's blocks
/// (predictTangentBlocks, as the element), the rail-node rows through the shape functions.
/// exactDamping: R with the kernel's damping (docs/contact-theory.md §4.1) and a
/// stiffness-only virtual network, as the element does with -damping exact.
void runBP(benchmark::State& st, Case& cs, const BPNetwork& net, bool exactDamping) {
  BPWorkspace w;
  DampingBlocks d;
  Mat6x18 a, b, e, f;
  Eigen::Matrix<double, 18, 18> K, C;
  for (auto _ : st) {
    ContactResult r = exactDamping ? cs.k.evaluate(cs.g, cs.u, cs.v, d) : cs.k.evaluate(cs.g, cs.u, cs.v);
    const Eigen::Matrix<double, 6, 12> S = cs.k.shapeMatrix(cs.g, cs.u);
    predictTangentBlocks(net, cs.u, cs.v, r.xi, S, w, a, b, e, f);
    if (exactDamping) {
      expandToRailNodes(d.dRw, S, e);
      expandToRailNodes(d.dRr, S, f);
    }
    K.topRows<6>() = a;
    K.bottomRows<12>().noalias() = S.transpose() * b;
    C.topRows<6>() = e;
    C.bottomRows<12>().noalias() = S.transpose() * f;
    benchmark::DoNotOptimize(K.data());
    benchmark::DoNotOptimize(C.data());
  }
}
void BM_BP(benchmark::State& st, Case& (*c)()) {
  runBP(st, c(), makeNetwork(static_cast<int>(st.range(0))), false);
}
void BM_BPExactDamping(benchmark::State& st, Case& (*c)()) {
  runBP(st, c(), makeNetwork(kVirtualInputs, true), true);
}
/// R with the exact damping alone (what -damping exact adds to every residual evaluation).
void BM_RDamping(benchmark::State& st, Case& (*c)()) {
  Case& cs = c();
  DampingBlocks d;
  for (auto _ : st) benchmark::DoNotOptimize(cs.k.evaluate(cs.g, cs.u, cs.v, d));
}
/// The network alone.
void BM_Network(benchmark::State& st) {
  const int inputs = static_cast<int>(st.range(0));
  const BPNetwork net = makeNetwork(inputs);
  Eigen::VectorXd x = Eigen::VectorXd::Constant(inputs, 0.1), y;
  for (auto _ : st) {
    net.evaluate(x, y);
    benchmark::DoNotOptimize(y.data());
  }
}

}  // namespace

BENCHMARK(BM_Network)->Arg(36)->Arg(37)->Arg(24)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_BP, tread, tread)->Arg(36)->Arg(24)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_BP, flange, flange)->Arg(36)->Arg(24)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_BPExactDamping, tread, tread)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_BPExactDamping, flange, flange)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_RDamping, tread, tread)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_RDamping, flange, flange)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_R, tread, tread)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_CTS, tread, tread)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Central, tread, tread)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Forward, tread, tread)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_R, flange, flange)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_R, tread_yaw2mrad, treadYawed)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_CTS, tread_yaw2mrad, treadYawed)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_R, flange_yaw20mrad, flangeYawed)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_CTS, flange_yaw20mrad, flangeYawed)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_CTS, flange, flange)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Central, flange, flange)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Forward, flange, flange)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_TangentColumns, tread, tread)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
