// ColumnCache (docs/fe-core.md §5b, §5e): each equation asked for gets the column A⁻¹ e_eq,
// columns present are not solved again, and a full cache reuses the least recently used slot
// outside the current request, announcing it first.
#include <gtest/gtest.h>

#include <vector>

#include "wrisees/lowrank/ColumnCache.h"

using namespace wrisees;

namespace {

struct Fixture {
  Eigen::SparseMatrix<double> A;
  std::unique_ptr<LinearSolver> solver = makeLinearSolver("UmfPack");
  Eigen::MatrixXd work{12, 2};  // two columns per solve: the blocks are exercised
  ColumnCache cache;
  std::vector<int> reused;
  std::function<void(int)> note = [this](int slot) { if (cache.equationOf(slot) >= 0) reused.push_back(slot); };
  Fixture() {
    std::vector<Eigen::Triplet<double>> t;
    for (int i = 0; i < 12; ++i) {
      t.emplace_back(i, i, 3.0 + i);
      if (i > 0) t.emplace_back(i, i - 1, -1.0);
      if (i + 1 < 12) t.emplace_back(i, i + 1, -0.5);  // nonsymmetric: a column is not a row
    }
    A.resize(12, 12);
    A.setFromTriplets(t.begin(), t.end());
    solver->analyzePattern(A);
    EXPECT_TRUE(solver->factorize(A));
    cache.resize(12, 4, 8);
  }
  long ensure(std::vector<int> eqs, std::vector<int> extra = {}) {
    return cache.ensure(eqs.data(), static_cast<int>(eqs.size()), extra, *solver, work, note);
  }
  /// max |A z − e_eq| over the column held for eq.
  double columnError(int eq) const {
    const int slot = cache.slotOf(eq);
    if (slot < 0) return 1e300;
    Eigen::VectorXd z = cache.column(slot);
    Eigen::VectorXd r = A * z;
    r[eq] -= 1.0;
    return r.lpNorm<Eigen::Infinity>();
  }
};

}  // namespace

TEST(ColumnCache, SolvesOnlyMissingColumns) {
  Fixture f;
  EXPECT_EQ(f.ensure({2, 7, 9}), 3);
  for (int eq : {2, 7, 9}) EXPECT_LT(f.columnError(eq), 1e-14) << eq;
  EXPECT_EQ(f.ensure({7, 2}), 0);
  // An extra equation already asked for, or twice, is solved once.
  EXPECT_EQ(f.ensure({9}, {9, 4, 4}), 1);
  EXPECT_LT(f.columnError(4), 1e-14);
  EXPECT_TRUE(f.reused.empty());
  EXPECT_EQ(f.cache.at(3, f.cache.slotOf(4)), f.cache.column(f.cache.slotOf(4))[3]);
}

TEST(ColumnCache, ReusesTheLeastRecentlyUsedSlot) {
  Fixture f;
  f.ensure({0, 1});  // clock 1
  f.ensure({2});     // clock 2
  f.ensure({3});     // clock 3: the four slots full
  const int slot0 = f.cache.slotOf(0), slot1 = f.cache.slotOf(1);
  // 5 takes the oldest slot (0's or 1's, both used at clock 1); 2 and 3 stay.
  EXPECT_EQ(f.ensure({5}), 1);
  ASSERT_EQ(f.reused.size(), 1u);
  EXPECT_TRUE(f.reused[0] == slot0 || f.reused[0] == slot1);
  EXPECT_LT(f.columnError(5), 1e-14);
  EXPECT_GE(f.cache.slotOf(2), 0);
  EXPECT_GE(f.cache.slotOf(3), 0);
  // A request holding 2 and 3 never evicts them for its own new column.
  f.reused.clear();
  EXPECT_EQ(f.ensure({2, 3, 8}), 1);
  EXPECT_GE(f.cache.slotOf(2), 0);
  EXPECT_GE(f.cache.slotOf(3), 0);
  EXPECT_LT(f.columnError(8), 1e-14);
  for (int eq : {2, 3, 5, 8}) EXPECT_LT(f.columnError(eq), 1e-14) << eq;
  // clear() frees every slot: the next request solves again.
  f.cache.clear();
  EXPECT_EQ(f.cache.slotOf(2), -1);
  EXPECT_EQ(f.ensure({2}), 1);
}
