// PendingCorrections (docs/fe-core.md §5d): coefficients of cached columns added to U, V, A at
// the flush — by reading the columns or, beyond the threshold, by one solve, with the same
// result; read on the active set meanwhile; other rates flush first; a discard adds nothing.
#include <gtest/gtest.h>

#include <vector>

#include "wrisees/lowrank/PendingCorrections.h"

using namespace wrisees;

namespace {

constexpr int kN = 10;

struct Fixture {
  Eigen::SparseMatrix<double> A{kN, kN};
  LinearPartFactor factor;
  ColumnCache cache;
  long solves = 0;
  PendingCorrections pending{cache, factor, solves};
  Eigen::VectorXd U = Eigen::VectorXd::Zero(kN), V = U, Acc = U;
  Eigen::MatrixXd work{kN, 4};
  std::vector<int> J{2, 5, 7};
  explicit Fixture(int columnsPerSolve) {
    std::vector<Eigen::Triplet<double>> t;
    for (int i = 0; i < kN; ++i) {
      t.emplace_back(i, i, 4.0 + i);
      if (i > 0) t.emplace_back(i, i - 1, -1.0);
      if (i + 1 < kN) t.emplace_back(i, i + 1, -2.0);
    }
    A.setFromTriplets(t.begin(), t.end());
    factor.reset("UmfPack");
    EXPECT_TRUE(factor.factorize(A, false));
    cache.resize(kN, 6, 6);
    cache.ensure(J.data(), 3, {}, factor.solver(), work, [](int) {});
    pending.resize(kN, 6, 3, columnsPerSolve);
    pending.attachState(&U, &V, &Acc);
  }
  /// Σ q_a Z(:, J_a) as the slots hold it.
  Eigen::VectorXd combination(const std::vector<double>& q) const {
    Eigen::VectorXd x = Eigen::VectorXd::Zero(kN);
    for (int a = 0; a < 3; ++a) x += q[a] * cache.column(cache.slotOf(J[a]));
    return x;
  }
  void add(const std::vector<double>& q, double cv, double ca) {
    std::vector<int> slots;
    for (int eq : J) slots.push_back(cache.slotOf(eq));
    Eigen::VectorXd x = combination(q), xJ(3);
    for (int a = 0; a < 3; ++a) xJ[a] = x[J[a]];
    pending.add(q, slots, 3, cv, ca, xJ, true);
  }
};

}  // namespace

TEST(PendingCorrections, FlushAddsTheCombination) {
  for (int perSolve : {48, 1}) {  // read the columns; one solve
    Fixture f(perSolve);
    const std::vector<double> q1{1.0, -2.0, 0.5}, q2{0.25, 0.0, 3.0};
    f.add(q1, 0.1, 0.01);
    f.add(q2, 0.1, 0.01);
    const Eigen::VectorXd x = f.combination(q1) + f.combination(q2);
    // Read on J (positions) and off J (from the columns) before the flush; U untouched.
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(f.pending.at(f.J[a], a), x[f.J[a]], 1e-15);
    EXPECT_NEAR(f.pending.at(0, -1), x[0], 1e-15);
    EXPECT_EQ(f.U.lpNorm<Eigen::Infinity>(), 0.0);
    f.pending.flush();
    EXPECT_TRUE(f.pending.empty());
    EXPECT_LT((f.U - x).lpNorm<Eigen::Infinity>(), 1e-14);
    EXPECT_LT((f.V - 0.1 * x).lpNorm<Eigen::Infinity>(), 1e-15);
    EXPECT_LT((f.Acc - 0.01 * x).lpNorm<Eigen::Infinity>(), 1e-16);
    EXPECT_EQ(f.solves, perSolve == 1 ? 1 : 0);
  }
}

TEST(PendingCorrections, OtherRatesFlushFirstDiscardAddsNothing) {
  Fixture f(48);
  const std::vector<double> q1{1.0, 2.0, 3.0}, q2{-1.0, 0.5, 0.0};
  f.add(q1, 0.1, 0.01);
  f.add(q2, 0.2, 0.02);  // a new Δt: q1 is added with its own rates first
  const Eigen::VectorXd x1 = f.combination(q1), x2 = f.combination(q2);
  EXPECT_LT((f.U - x1).lpNorm<Eigen::Infinity>(), 1e-14);
  EXPECT_LT((f.V - 0.1 * x1).lpNorm<Eigen::Infinity>(), 1e-15);
  EXPECT_FALSE(f.pending.empty());
  EXPECT_DOUBLE_EQ(f.pending.cv(), 0.2);
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(f.pending.at(f.J[a], a), x2[f.J[a]], 1e-15);
  const Eigen::VectorXd U1 = f.U;
  f.pending.discard();
  EXPECT_TRUE(f.pending.empty());
  f.pending.flush();
  EXPECT_EQ((f.U - U1).lpNorm<Eigen::Infinity>(), 0.0);
  EXPECT_EQ(f.pending.at(f.J[0], 0), 0.0);
}

TEST(PendingCorrections, ChangedActiveSetReadsTheColumns) {
  Fixture f(48);
  f.add({1.0, 1.0, 1.0}, 0.0, 0.0);
  const Eigen::VectorXd x = f.combination({1.0, 1.0, 1.0});
  // Position 1 now holds equation 4 (a wheel on its next rail node): its value from the columns.
  std::vector<int> J2{2, 4, 7};
  f.pending.activeSetChanged({1}, J2);
  EXPECT_NEAR(f.pending.at(4, 1), x[4], 1e-15);
  EXPECT_NEAR(f.pending.at(2, 0), x[2], 1e-15);
}
