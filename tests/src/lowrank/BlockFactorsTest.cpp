// BlockFactors (docs/fe-core.md §5b): blocks at their positions in J make B = Ũ Ṽᵀ; the
// products applyVt, addU and addProduct equal the dense Ṽᵀ y, Ũ s and B x they stand for.
#include <gtest/gtest.h>

#include "wrisees/lowrank/BlockFactors.h"

using namespace wrisees;

namespace {

constexpr int kM = 7;  // |J|

/// Dense Ũ and Ṽ (m × k) of the stored blocks.
void dense(const BlockFactors& f, Eigen::MatrixXd& U, Eigen::MatrixXd& V) {
  U.setZero(kM, f.columns());
  V.setZero(kM, f.columns());
  for (const auto& b : f.blocks()) {
    const int* p = f.positions(b);
    for (int r = 0; r < b.nS; ++r) {
      U.block(p[r], b.col0, 1, b.kc) += f.U(b).row(r);
      V.block(p[r], b.col0, 1, b.kc) += f.V(b).row(r);
    }
  }
}

}  // namespace

TEST(BlockFactors, ProductsMatchTheDenseFactors) {
  BlockFactors f;
  f.reserve(4, 16, 64, 8, 16);
  // A block on a subspace (3 positions, 2 columns), a whole block sharing position 2 (V = I),
  // and a shift (−δ I on one position).
  auto& a = f.add(3, 2, false);
  const int pa[] = {0, 2, 5};
  std::copy(pa, pa + 3, f.positions(a));
  f.U(a) << 1, 2, -1, 0.5, 3, -2;
  f.V(a) << 0.25, -1, 2, 1, -0.5, 4;
  auto& b = f.add(2, 2, true);
  const int pb[] = {2, 6};
  std::copy(pb, pb + 2, f.positions(b));
  f.U(b) << 5, -1, -1, 3;
  f.V(b).setIdentity();
  auto& c = f.add(1, 1, true);
  f.positions(c)[0] = 4;
  f.U(c)(0, 0) = -7.0;
  f.V(c)(0, 0) = 1.0;
  ASSERT_EQ(f.columns(), 5);
  ASSERT_EQ(f.count(), 3);
  EXPECT_EQ(f.block(1).col0, 2);
  EXPECT_EQ(f.block(2).col0, 4);

  Eigen::MatrixXd U, V;
  dense(f, U, V);
  const Eigen::VectorXd y = Eigen::VectorXd::LinSpaced(kM, -1.0, 2.0);
  Eigen::VectorXd t(5);
  f.applyVt(y, t);
  EXPECT_LT((t - V.transpose() * y).lpNorm<Eigen::Infinity>(), 1e-14);
  const Eigen::VectorXd s = Eigen::VectorXd::LinSpaced(5, 0.5, -1.5);
  Eigen::VectorXd w = Eigen::VectorXd::Ones(kM);
  f.addU(s, w);
  EXPECT_LT((w - (Eigen::VectorXd::Ones(kM) + U * s)).lpNorm<Eigen::Infinity>(), 1e-14);
  Eigen::VectorXd bx = Eigen::VectorXd::Zero(kM);
  f.addProduct(y, bx);
  EXPECT_LT((bx - U * V.transpose() * y).lpNorm<Eigen::Infinity>(), 1e-13);
  // Position 2 is shared: B there sums both blocks.
  EXPECT_NE((U * V.transpose())(2, 2), 0.0);

  f.clear();
  EXPECT_EQ(f.columns(), 0);
  EXPECT_EQ(f.count(), 0);
  auto& d = f.add(1, 1, true);
  EXPECT_EQ(d.col0, 0);
  EXPECT_EQ(d.posOff, 0);
}
