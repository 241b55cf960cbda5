// Where the time of a seven-span bridge step goes: assembly of the tangent and of the
// residual, numeric factorisation, solve, and whole Newmark steps (Linear and Newton).
#include <benchmark/benchmark.h>
#include <Eigen/CholmodSupport>
#include <Eigen/Dense>
#include <tcl.h>

#include <cstdio>
#include <string>

#include "CommandRegistry.h"
#include "Session.h"
#include "wrisees/SharedProducts.h"

namespace {

struct Model {
  Tcl_Interp* interp = nullptr;
  wrisees::Session session;
  Model() {
    interp = Tcl_CreateInterp();
    Tcl_Init(interp);
    wrisees::installCommands(interp, session);
    std::string script = std::string(WRISEES_SOURCE_DIR) + "/examples/bridge/seven_span.tcl";
    Tcl_SetVar(interp, "argv", "0 0.6 /tmp/wrisees_bench Newton", TCL_GLOBAL_ONLY);
    Tcl_SetVar(interp, "argc", "4", TCL_GLOBAL_ONLY);
    if (Tcl_EvalFile(interp, script.c_str()) != TCL_OK)
      std::fprintf(stderr, "bench: %s\n", Tcl_GetStringResult(interp));
  }
  wrisees::AnalysisModel& am() { return session.analysis->model(); }
  void eval(const char* s) {
    if (Tcl_Eval(interp, s) != TCL_OK) std::fprintf(stderr, "bench: %s\n", Tcl_GetStringResult(interp));
  }
};

Model& model() {
  static Model m;
  return m;
}

void setCounters(benchmark::State& st) {
  st.counters["equations"] = model().am().map.numEquations();
  st.counters["nnz"] = static_cast<double>(model().am().assembler.matrix().nonZeros());
}

void BM_AssembleTangent(benchmark::State& st) {
  auto& a = model().am().assembler;
  for (auto _ : st) a.assembleMatrix(1.0, 2000.0, 4.0e6, wrisees::TangentKind::Current);
  setCounters(st);
}

void BM_AssembleResidual(benchmark::State& st) {
  auto& m = model().am();
  for (auto _ : st) m.assembler.assembleResidual(m.R, true, m.U);
}

void BM_Factorize(benchmark::State& st) {
  auto& m = model().am();
  m.assembler.assembleMatrix(1.0, 2000.0, 4.0e6, wrisees::TangentKind::Current);
  m.solver()->analyzePattern(m.assembler.matrix());
  for (auto _ : st) benchmark::DoNotOptimize(m.solver()->factorize(m.assembler.matrix()));
  setCounters(st);
}

void BM_Solve(benchmark::State& st) {
  auto& m = model().am();
  m.assembler.assembleMatrix(1.0, 2000.0, 4.0e6, wrisees::TangentKind::Current);
  m.solver()->analyzePattern(m.assembler.matrix());
  m.solver()->factorize(m.assembler.matrix());
  m.R.setOnes();
  Eigen::VectorXd x(m.R.size());
  for (auto _ : st) m.solver()->solve(m.R, x);
}

// The residual after an exact correction is R − A x: the stored CSC product (a scatter per
// column) against the transposed one (a gather per row, the same for a symmetric A).
void BM_SpMVColumns(benchmark::State& st) {
  auto& m = model().am();
  m.assembler.assembleMatrix(1.0, 2000.0, 4.0e6, wrisees::TangentKind::Current);
  const Eigen::VectorXd x = Eigen::VectorXd::Ones(m.R.size());
  for (auto _ : st) {
    m.R.noalias() -= m.assembler.matrix() * x;
    benchmark::DoNotOptimize(m.R.data());
  }
  setCounters(st);
}

void BM_SpMVRows(benchmark::State& st) {
  auto& m = model().am();
  m.assembler.assembleMatrix(1.0, 2000.0, 4.0e6, wrisees::TangentKind::Current);
  const Eigen::VectorXd x = Eigen::VectorXd::Ones(m.R.size());
  for (auto _ : st) {
    m.R.noalias() -= m.assembler.matrix().transpose() * x;
    benchmark::DoNotOptimize(m.R.data());
  }
  setCounters(st);
}

// The same two products on the worker team (SharedProducts, docs/fe-core.md §5g), bit for bit
// the one-thread sums; WRISEES_THREADS=1 runs them on one thread for comparison.
void sharedProduct(benchmark::State& st, bool transposed) {
  auto& m = model().am();
  m.assembler.assembleMatrix(1.0, 2000.0, 4.0e6, wrisees::TangentKind::Current);
  const Eigen::VectorXd x = Eigen::VectorXd::Ones(m.R.size());
  wrisees::SharedProducts p;
  p.prepare({&m.assembler.matrix()});
  for (auto _ : st) {
    if (transposed) p.subtractTransposed(x, m.R);
    else p.subtract({&x}, m.R);
    benchmark::DoNotOptimize(m.R.data());
  }
  setCounters(st);
  st.counters["parts"] = p.lastParts();
}
void BM_SpMVColumnsShared(benchmark::State& st) { sharedProduct(st, false); }
void BM_SpMVRowsShared(benchmark::State& st) { sharedProduct(st, true); }

// The constant SPD matrix of a linear model is solved thousands of times: CHOLMOD's supernodal
// factor (BLAS-2 per supernode) against its simplicial one (plain loops), one solve each.
template <class Factor>
void solveWith(benchmark::State& st) {
  auto& m = model().am();
  m.assembler.assembleMatrix(1.0, 2000.0, 4.0e6, wrisees::TangentKind::Current);
  Factor f;
  f.compute(m.assembler.matrix());
  m.R.setOnes();
  Eigen::VectorXd x(m.R.size());
  for (auto _ : st) {
    x = f.solve(m.R);
    benchmark::DoNotOptimize(x.data());
  }
}
void BM_SolveCholmodSupernodal(benchmark::State& st) {
  solveWith<Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>, Eigen::Lower>>(st);
}
void BM_SolveCholmodSimplicialLLT(benchmark::State& st) {
  solveWith<Eigen::CholmodSimplicialLLT<Eigen::SparseMatrix<double>, Eigen::Lower>>(st);
}
void BM_SolveCholmodSimplicialLDLT(benchmark::State& st) {
  solveWith<Eigen::CholmodSimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower>>(st);
}

// The capacitance matrix's dense LU of the low-rank solve (docs/fe-core.md §5b), k = 12 per
// WRI element: 24 / 48 / 96 / 192 for 1 / 2 / 4 / 8 wheelsets. Its O(k³) is what grows faster
// than the number of wheels (docs/results/low-rank-solve.md).
void BM_CapacitanceLU(benchmark::State& st) {
  const int k = static_cast<int>(st.range(0));
  Eigen::MatrixXd cap = Eigen::MatrixXd::Random(k, k);
  cap.diagonal().array() += k;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu(k);
  for (auto _ : st) {
    lu.compute(cap);
    benchmark::DoNotOptimize(lu.matrixLU().data());
  }
}

void BM_UpdateElements(benchmark::State& st) {
  auto& m = model().am();
  for (auto _ : st) m.pushTrial(true);
}

void BM_StepLinear(benchmark::State& st) {
  model().eval("algorithm Linear");
  for (auto _ : st) model().eval("analyze 10 0.001");
  st.SetItemsProcessed(st.iterations() * 10);
}

void BM_StepNewton(benchmark::State& st) {
  model().eval("algorithm Newton");
  for (auto _ : st) model().eval("analyze 10 0.001");
  st.SetItemsProcessed(st.iterations() * 10);
}

}  // namespace

BENCHMARK(BM_AssembleTangent)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AssembleResidual)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Factorize)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Solve)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SolveCholmodSupernodal)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SolveCholmodSimplicialLLT)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SolveCholmodSimplicialLDLT)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SpMVColumns)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SpMVRows)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SpMVColumnsShared)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SpMVRowsShared)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CapacitanceLU)->Arg(18)->Arg(24)->Arg(36)->Arg(48)->Arg(72)->Arg(96)->Arg(144)->Arg(192)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_UpdateElements)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StepLinear)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StepNewton)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
