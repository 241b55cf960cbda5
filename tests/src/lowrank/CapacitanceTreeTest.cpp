// CapacitanceTree (docs/fe-core.md §5f): on a chain (a bridge's graph, one equation per
// vertex) with ten blocks spread along it, the split solve — leaves joined through one-equation
// separators — equals the dense capacitance solve w = Ũ (I + Ṽᵀ G Ũ)⁻¹ Ṽᵀ y, as does the
// one-leaf plan, and the tree product G q equals the dense one.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "wrisees/lowrank/CapacitanceTree.h"

using namespace wrisees;

namespace {

constexpr int kN = 400;       // chain length
constexpr int kBlocks = 10;   // blocks of 4 positions and 9 columns: k = 90 > kLeafOrder
constexpr int kPerBlock = 4, kCols = 9;

struct Fixture {
  Eigen::SparseMatrix<double> A{kN, kN};
  Eigen::MatrixXd X;  // A⁻¹, dense
  GraphSeparators graph;
  BlockFactors factors;
  CapacitanceTree tree{factors, graph};
  std::vector<int> J;  // positions → equations
  int m = kBlocks * kPerBlock;
  Eigen::MatrixXd G;
  Fixture() {
    std::vector<Eigen::Triplet<double>> t;
    for (int i = 0; i < kN; ++i) {
      t.emplace_back(i, i, 2.05);
      if (i > 0) t.emplace_back(i, i - 1, -1.0);
      if (i + 1 < kN) t.emplace_back(i, i + 1, -1.0);
    }
    A.setFromTriplets(t.begin(), t.end());
    X = Eigen::MatrixXd(A).inverse();
    std::vector<int> owner(kN);
    for (int i = 0; i < kN; ++i) owner[i] = i;
    graph.build(A, owner);
    // Block b holds equations 40 b + 10 .. 40 b + 13, in order along the chain.
    for (int b = 0; b < kBlocks; ++b)
      for (int g = 0; g < kPerBlock; ++g) J.push_back(40 * b + 10 + g);
    factors.reserve(kBlocks, m, static_cast<std::size_t>(m) * kCols, kCols, kBlocks * kCols);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int b = 0; b < kBlocks; ++b) {
      auto& blk = factors.add(kPerBlock, kCols, false);
      for (int g = 0; g < kPerBlock; ++g) factors.positions(blk)[g] = b * kPerBlock + g;
      for (int i = 0; i < kPerBlock; ++i)
        for (int c = 0; c < kCols; ++c) {
          factors.U(blk)(i, c) = 0.3 * u(rng);
          factors.V(blk)(i, c) = 0.3 * u(rng);
        }
    }
    G.resize(m, m);
    for (int a = 0; a < m; ++a)
      for (int b = 0; b < m; ++b) G(a, b) = X(J[a], J[b]);
    tree.reserve(m, kBlocks * kCols, kPerBlock, true);
  }
  /// The caller's part of a formation: X at the plan's separators.
  void gatherSeparators() {
    const auto& I = tree.separatorEquations();
    const int ns = static_cast<int>(I.size());
    for (int i = 0; i < ns; ++i) {
      for (int a = 0; a < m; ++a) {
        tree.xJS()(a, i) = X(J[a], I[i]);
        tree.xSJ()(i, a) = X(I[i], J[a]);
      }
      for (int j = 0; j < ns; ++j) tree.xSS()(j, i) = X(I[j], I[i]);
    }
  }
  /// Dense Ũ, Ṽ and the reference w.
  Eigen::VectorXd denseSolve(const Eigen::VectorXd& y) const {
    const int k = factors.columns();
    Eigen::MatrixXd U = Eigen::MatrixXd::Zero(m, k), V = U;
    for (const auto& b : factors.blocks())
      for (int r = 0; r < b.nS; ++r) {
        U.block(factors.positions(b)[r], b.col0, 1, b.kc) = factors.U(b).row(r);
        V.block(factors.positions(b)[r], b.col0, 1, b.kc) = factors.V(b).row(r);
      }
    const Eigen::MatrixXd C = Eigen::MatrixXd::Identity(k, k) + V.transpose() * G * U;
    return U * C.partialPivLu().solve(V.transpose() * y);
  }
};

}  // namespace

TEST(CapacitanceTree, SplitSolveEqualsDense) {
  Fixture f;
  const Eigen::VectorXd y = Eigen::VectorXd::LinSpaced(f.m, -1.0, 1.0);
  const Eigen::VectorXd ref = f.denseSolve(y);
  for (bool split : {false, true}) {
    f.tree.plan(f.J, 1, split);
    if (split) {
      EXPECT_FALSE(f.tree.oneLeaf());
      EXPECT_FALSE(f.tree.separatorEquations().empty());
    } else {
      EXPECT_TRUE(f.tree.oneLeaf());
    }
    f.gatherSeparators();
    ASSERT_TRUE(f.tree.factor(f.G, f.m));
    f.tree.planProduct();
    Eigen::VectorXd w(f.m);
    f.tree.solve(y, w);
    EXPECT_LT((w - ref).lpNorm<Eigen::Infinity>(), 1e-12 * ref.lpNorm<Eigen::Infinity>()) << "split " << split;
    // G q: by the tree (split) or dense; and y −= G q.
    const Eigen::VectorXd q = Eigen::VectorXd::LinSpaced(f.m, 2.0, -0.5);
    Eigen::VectorXd gq(f.m);
    f.tree.gProduct(q, gq, false);
    const Eigen::VectorXd gqRef = f.G * q;
    EXPECT_LT((gq - gqRef).lpNorm<Eigen::Infinity>(), 1e-13 * gqRef.lpNorm<Eigen::Infinity>()) << "split " << split;
    Eigen::VectorXd z = gqRef;
    f.tree.gProduct(q, z, true);
    EXPECT_LT(z.lpNorm<Eigen::Infinity>(), 1e-13 * gqRef.lpNorm<Eigen::Infinity>());
    if (split) {
      EXPECT_GT(f.tree.leaves(), 1);
    }
  }
}
