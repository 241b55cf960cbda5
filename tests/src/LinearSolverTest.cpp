// LinearSolver: several right-hand sides solved on the worker team are bit for bit the same as
// solved on one thread, in one call or column by column, and solve the system.
#include "wrisees/LinearSolver.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "wrisees/WorkerPool.h"

namespace wrisees {
namespace {

using SpMat = Eigen::SparseMatrix<double>;

// An SPD matrix with a chain's band and some long couplings (so its factor fills in), entries
// over several orders of magnitude (so that another order of operations shows in the bits).
SpMat spdMatrix(int n, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0), e(-3.0, 3.0);
  std::vector<Eigen::Triplet<double>> t;
  std::vector<double> rowSum(n, 0.0);
  auto couple = [&](int i, int j) {
    const double v = -u(gen) * std::pow(10.0, e(gen));
    t.emplace_back(i, j, v);
    t.emplace_back(j, i, v);
    rowSum[i] += std::abs(v);
    rowSum[j] += std::abs(v);
  };
  for (int i = 0; i + 1 < n; ++i) couple(i, i + 1);
  for (int i = 0; i + 7 < n; i += 3) couple(i, i + 7);
  for (int i = 0; i < n; i += 97) couple(i, (i * 31 + 5) % n == i ? (i + 1) % n : (i * 31 + 5) % n);
  for (int i = 0; i < n; ++i) t.emplace_back(i, i, rowSum[i] * (1.0 + u(gen)) + 1e-3);
  SpMat A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  A.makeCompressed();
  return A;
}

Eigen::MatrixXd randomColumns(int n, int k, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0), e(-4.0, 4.0);
  Eigen::MatrixXd X(n, k);
  for (Eigen::Index c = 0; c < k; ++c)
    for (int i = 0; i < n; ++i) X(i, c) = u(gen) * std::pow(10.0, e(gen));
  // Unit columns too: what the low-rank strategy's column cache solves for.
  if (k > 1) {
    X.col(k - 1).setZero();
    X(n / 3, k - 1) = 1.0;
  }
  return X;
}

bool sameBits(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) == 0;
}

// A solver of the kind (null: the constant-SPD CHOLMOD one) holding A's factor.
std::unique_ptr<LinearSolver> factorised(const SpMat& A, const char* systemName = nullptr) {
  std::unique_ptr<LinearSolver> solver = systemName ? makeLinearSolver(systemName) : makeConstantSPDSolver();
  solver->analyzePattern(A);
  EXPECT_TRUE(solver->factorize(A));
  return solver;
}

TEST(LinearSolver, ColumnsOnTheTeamAreTheOneThreadSolveBitForBit) {
  const int n = 3000;
  const SpMat A = spdMatrix(n, 7);
  std::unique_ptr<LinearSolver> solver = factorised(A);
  const long runsBefore = WorkerPool::shared().sharedRuns();
  for (int k : {1, 2, 3, 4, 5, 6, 7, 8, 9, 12, 13, 48}) {
    const Eigen::MatrixXd B = randomColumns(n, k, 100 + k);
    Eigen::MatrixXd one = B, team = B;
    solver->solveInPlace(one);
    solver->solveInPlaceOnTeam(team);
    EXPECT_TRUE(sameBits(one, team)) << k << " columns";
    const double rel = (A * team - B).norm() / B.norm();
    EXPECT_LT(rel, 1e-12) << k << " columns";
  }
  // The calls above ran on the team where it has two threads (the machine's CPUs and
  // WRISEES_THREADS decide; docs/fe-core.md §5g).
  if (WorkerPool::shared().threads() > 1) {
    EXPECT_GT(WorkerPool::shared().sharedRuns(), runsBefore);
  }
}

// Why the team's parts start at multiples of four columns: CHOLMOD's solve groups columns by
// four, and a column solved in a group of four differs in its last bits from the same column
// solved alone (this CHOLMOD; if a version stops doing so, the split stays right and this test
// says the reason is gone). A part starting at a multiple of four keeps the groups.
TEST(LinearSolver, CholmodGroupsColumnsByFour) {
  const int n = 3000;
  const SpMat A = spdMatrix(n, 7);
  std::unique_ptr<LinearSolver> solver = factorised(A);
  const Eigen::MatrixXd B = randomColumns(n, 10, 5);
  Eigen::MatrixXd whole = B;
  solver->solveInPlace(whole);
  Eigen::MatrixXd byFour = B, alone = B;
  solver->solveInPlace(byFour.leftCols(4));
  solver->solveInPlace(byFour.rightCols(6));
  EXPECT_TRUE(sameBits(whole, byFour));
  for (int c = 0; c < 10; ++c) solver->solveInPlace(alone.col(c));
  EXPECT_FALSE(sameBits(whole, alone)) << "columns alone are now bit for bit those in groups of four";
  // Groups of fewer than four round as a column alone.
  EXPECT_EQ(0, std::memcmp(whole.col(9).data(), alone.col(9).data(), sizeof(double) * n));
}

TEST(LinearSolver, ColumnsOnTheTeamOfASolverWithoutItAreItsOwnSolve) {
  const int n = 400;
  const SpMat A = spdMatrix(n, 3);
  std::unique_ptr<LinearSolver> solver = factorised(A, "UmfPack");
  const Eigen::MatrixXd B = randomColumns(n, 5, 11);
  Eigen::MatrixXd one = B, team = B;
  solver->solveInPlace(one);
  solver->solveInPlaceOnTeam(team);
  EXPECT_TRUE(sameBits(one, team));
  EXPECT_LT((A * team - B).norm() / B.norm(), 1e-12);
}

}  // namespace
}  // namespace wrisees
