// GraphSeparators (docs/fe-core.md §5f): separators found between equation sets really cut every
// coupling of the matrix, and the identity the capacitance split rests on holds for them.
#include "wrisees/GraphSeparators.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

using wrisees::GraphSeparators;

namespace {

// A "track": two rails of `len` nodes, `dofs` equations per node, each node coupled to its
// rail neighbours and to the other rail's node at the same index (all its equations with all
// of theirs). Symmetric positive definite values (diagonally dominant, random couplings).
struct Ladder {
  int len, dofs;
  Eigen::SparseMatrix<double> A;
  std::vector<int> owner;
  int node(int rail, int i) const { return rail * len + i; }
  std::vector<int> eqsOf(std::initializer_list<int> idx) const {
    std::vector<int> eqs;
    for (int i : idx)
      for (int rail = 0; rail < 2; ++rail)
        for (int d = 0; d < dofs; ++d) eqs.push_back(node(rail, i) * dofs + d);
    return eqs;
  }
};

Ladder makeLadder(int len, int dofs, unsigned seed = 7) {
  Ladder L{len, dofs, {}, {}};
  const int n = 2 * len * dofs;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::MatrixXd D = Eigen::MatrixXd::Zero(n, n);
  auto couple = [&](int p, int q) {
    for (int a = 0; a < dofs; ++a)
      for (int b = 0; b < dofs; ++b) {
        const double v = u(rng);
        D(p * dofs + a, q * dofs + b) += v;
        D(q * dofs + b, p * dofs + a) += v;
      }
  };
  for (int rail = 0; rail < 2; ++rail)
    for (int i = 0; i + 1 < len; ++i) couple(L.node(rail, i), L.node(rail, i + 1));
  for (int i = 0; i < len; ++i) couple(L.node(0, i), L.node(1, i));
  for (int e = 0; e < n; ++e) D(e, e) = D.row(e).cwiseAbs().sum() + 1.0;
  L.A = D.sparseView();
  L.owner.resize(n);
  for (int e = 0; e < n; ++e) L.owner[e] = e / dofs;
  return L;
}

// No entry of A between an equation on side 0 and one on side 2.
bool cutsEveryCoupling(const Eigen::SparseMatrix<double>& A, const GraphSeparators::Separator& s) {
  for (int j = 0; j < A.outerSize(); ++j)
    for (Eigen::SparseMatrix<double>::InnerIterator it(A, j); it; ++it)
      if (s.side[it.row()] + s.side[j] == 2 && s.side[j] != 1) return false;
  return true;
}

}  // namespace

TEST(GraphSeparators, AFrontBetweenTwoGroupsCutsTheTrackInTheMiddle) {
  Ladder L = makeLadder(20, 3);
  GraphSeparators g;
  g.build(L.A, L.owner);
  const std::vector<int> a = L.eqsOf({2, 3}), b = L.eqsOf({12, 13});
  GraphSeparators::Separator s;
  ASSERT_TRUE(g.separate(a, b, 48, s));
  // One cross-section: both rails' nodes at one index, 2 × 3 equations, the one midway.
  ASSERT_EQ(s.eqs.size(), 6u);
  const int i0 = L.owner[s.eqs.front()] % L.len;
  for (int eq : s.eqs) EXPECT_EQ(L.owner[eq] % L.len, i0);
  EXPECT_GE(i0, 6);
  EXPECT_LE(i0, 9);
  EXPECT_TRUE(cutsEveryCoupling(L.A, s));
  EXPECT_TRUE(GraphSeparators::stillSeparates(s, a, b));
  // The groups move on: the same separator holds until one of them reaches it.
  EXPECT_TRUE(GraphSeparators::stillSeparates(s, L.eqsOf({i0 - 2, i0 - 1}), L.eqsOf({i0 + 1, i0 + 2})));
  EXPECT_FALSE(GraphSeparators::stillSeparates(s, L.eqsOf({i0 - 1, i0}), b));
  EXPECT_FALSE(GraphSeparators::stillSeparates(s, b, a));  // sides swapped
}

TEST(GraphSeparators, TheInverseThroughASeparatorIsExact) {
  // X[a, b] = X[a, I] X[I, I]⁻¹ X[I, b] for X = A⁻¹, A SPD, I separating a from b: the identity
  // the capacitance split uses (docs/fe-core.md §5f), here against a dense inverse.
  Ladder L = makeLadder(16, 2, 11);
  GraphSeparators g;
  g.build(L.A, L.owner);
  const std::vector<int> a = L.eqsOf({0, 1, 2}), b = L.eqsOf({10, 14});
  GraphSeparators::Separator s;
  ASSERT_TRUE(g.separate(a, b, 48, s));
  const Eigen::MatrixXd X = Eigen::MatrixXd(L.A).inverse();
  auto sub = [&](const std::vector<int>& r, const std::vector<int>& c) {
    Eigen::MatrixXd M(r.size(), c.size());
    for (std::size_t i = 0; i < r.size(); ++i)
      for (std::size_t j = 0; j < c.size(); ++j) M(i, j) = X(r[i], c[j]);
    return M;
  };
  const Eigen::MatrixXd direct = sub(a, b);
  const Eigen::MatrixXd through = sub(a, s.eqs) * sub(s.eqs, s.eqs).partialPivLu().solve(sub(s.eqs, b));
  EXPECT_GT(direct.cwiseAbs().maxCoeff(), 1e-8);  // the two groups are coupled
  EXPECT_LE((direct - through).cwiseAbs().maxCoeff(), 1e-12 * direct.cwiseAbs().maxCoeff());
  // Its rank is the separator's size at most (here the size, 4, against a 12 × 8 block).
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(direct);
  const auto& sv = svd.singularValues();
  EXPECT_LE(sv(static_cast<int>(s.eqs.size())), 1e-12 * sv(0));
  // A non-separating set in place of I (one rail only) does not give the block.
  std::vector<int> oneRail(s.eqs.begin(), s.eqs.begin() + 2);
  const Eigen::MatrixXd wrong = sub(a, oneRail) * sub(oneRail, oneRail).partialPivLu().solve(sub(oneRail, b));
  EXPECT_GT((direct - wrong).cwiseAbs().maxCoeff(), 1e-6 * direct.cwiseAbs().maxCoeff());
}

TEST(GraphSeparators, SetsThatShareOrTouchAVertexHaveNoSeparator) {
  Ladder L = makeLadder(12, 2);
  GraphSeparators g;
  g.build(L.A, L.owner);
  GraphSeparators::Separator s;
  EXPECT_FALSE(g.separate(L.eqsOf({3}), L.eqsOf({3, 4}), 48, s));  // shared
  EXPECT_FALSE(g.separate(L.eqsOf({3}), L.eqsOf({4}), 48, s));     // adjacent
  EXPECT_FALSE(s.valid);
  EXPECT_TRUE(g.separate(L.eqsOf({3}), L.eqsOf({5}), 48, s));      // one node between
  EXPECT_EQ(s.eqs.size(), 4u);
  EXPECT_FALSE(g.separate(L.eqsOf({3}), L.eqsOf({5}), 3, s));      // larger than allowed
}

TEST(GraphSeparators, DisconnectedSetsNeedAnEmptySeparator) {
  // Two separate ladders in one matrix (two vehicles' wheelsets, say).
  Ladder L1 = makeLadder(6, 2, 1), L2 = makeLadder(6, 2, 2);
  const int n1 = static_cast<int>(L1.A.rows()), n = n1 + static_cast<int>(L2.A.rows());
  std::vector<Eigen::Triplet<double>> t;
  for (int j = 0; j < n1; ++j)
    for (Eigen::SparseMatrix<double>::InnerIterator it(L1.A, j); it; ++it) t.emplace_back(it.row(), j, it.value());
  for (int j = 0; j < L2.A.outerSize(); ++j)
    for (Eigen::SparseMatrix<double>::InnerIterator it(L2.A, j); it; ++it) t.emplace_back(n1 + it.row(), n1 + j, it.value());
  Eigen::SparseMatrix<double> A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  std::vector<int> owner(n);
  for (int e = 0; e < n; ++e) owner[e] = e / 2;
  GraphSeparators g;
  g.build(A, owner);
  EXPECT_NE(g.component(0), g.component(n1));
  std::vector<int> b = L2.eqsOf({2});
  for (int& e : b) e += n1;
  GraphSeparators::Separator s;
  ASSERT_TRUE(g.separate(L1.eqsOf({2}), b, 48, s));
  EXPECT_TRUE(s.eqs.empty());
  EXPECT_TRUE(cutsEveryCoupling(A, s));
  EXPECT_TRUE(GraphSeparators::stillSeparates(s, L1.eqsOf({0, 5}), b));
}

TEST(GraphSeparators, LevelsRunAlongTheTrack) {
  Ladder L = makeLadder(30, 1);
  GraphSeparators g;
  g.build(L.A, L.owner);
  // From a pseudo-peripheral end: the level grows (or falls) with the index on each rail.
  const int l0 = g.level(L.node(0, 0)), l29 = g.level(L.node(0, 29));
  EXPECT_GE(std::abs(l29 - l0), 28);
  for (int i = 0; i + 1 < 30; ++i) EXPECT_EQ(std::abs(g.level(L.node(0, i + 1)) - g.level(L.node(0, i))), 1);
  EXPECT_EQ(g.largestComponent(), g.component(0));
}
