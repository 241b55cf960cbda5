// LinearPartFactor (docs/fe-core.md §5b): a symmetric positive definite A_lin goes to CHOLMOD,
// anything else to the named solver; a singular or too ill-conditioned one is declined, and a
// symmetric named kind declines a nonsymmetric matrix instead of solving it wrongly.
#include <gtest/gtest.h>

#include <vector>

#include "wrisees/lowrank/LinearPartFactor.h"

using namespace wrisees;

namespace {

/// A tridiagonal n×n matrix: d on the diagonal, lo below, up above.
Eigen::SparseMatrix<double> tridiagonal(int n, double d, double lo, double up) {
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i < n; ++i) {
    t.emplace_back(i, i, d);
    if (i > 0) t.emplace_back(i, i - 1, lo);
    if (i + 1 < n) t.emplace_back(i, i + 1, up);
  }
  Eigen::SparseMatrix<double> A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  return A;
}

double solveError(LinearPartFactor& f, const Eigen::SparseMatrix<double>& A) {
  const Eigen::VectorXd r = Eigen::VectorXd::LinSpaced(A.rows(), -1.0, 2.0);
  Eigen::VectorXd x(A.rows());
  f.solver().solve(r, x);
  return (A * x - r).lpNorm<Eigen::Infinity>() / r.lpNorm<Eigen::Infinity>();
}

}  // namespace

TEST(LinearPartFactor, SymmetricPositiveDefiniteTakesCholmod) {
  LinearPartFactor f;
  f.reset("UmfPack");
  const auto A = tridiagonal(20, 4.0, -1.0, -1.0);
  ASSERT_TRUE(f.factorize(A, true));
  EXPECT_TRUE(f.solver().requiresSymmetric());  // CHOLMOD holds it, not UMFPACK
  EXPECT_LT(solveError(f, A), 1e-14);
  EXPECT_GT(f.condition(), 1.0);
  EXPECT_LT(f.condition(), 10.0);  // 4 ± 2: κ₁ ≤ 6/2 = 3
  EXPECT_EQ(f.conditionEstimates(), 1);
}

TEST(LinearPartFactor, NonsymmetricAndIndefiniteTakeTheNamedSolver) {
  LinearPartFactor f;
  f.reset("UmfPack");
  const auto N = tridiagonal(20, 4.0, -1.0, -2.0);
  ASSERT_TRUE(f.factorize(N, false));
  EXPECT_FALSE(f.solver().requiresSymmetric());
  EXPECT_LT(solveError(f, N), 1e-14);
  // Symmetric but indefinite: CHOLMOD refuses it, UMFPACK takes it.
  f.reset("UmfPack");
  const auto S = tridiagonal(20, 0.5, 1.0, 1.0);
  ASSERT_TRUE(f.factorize(S, true));
  EXPECT_FALSE(f.solver().requiresSymmetric());
  EXPECT_LT(solveError(f, S), 1e-13);
}

TEST(LinearPartFactor, DeclinesSingularAndIllConditioned) {
  LinearPartFactor f;
  f.reset("UmfPack");
  // A zero row and column: singular.
  auto Z = tridiagonal(10, 4.0, -1.0, -1.0);
  for (int i = 0; i < 10; ++i) {
    Z.coeffRef(3, i) = 0.0;
    Z.coeffRef(i, 3) = 0.0;
  }
  EXPECT_FALSE(f.factorize(Z, true));
  // Unit bidiagonal with −2 above: every pivot 1 (the pivot check passes), κ ~ 2⁴⁵ ≈ 4e13
  // beyond kMaxCondition.
  f.reset("UmfPack");  // a new pattern: the symbolic analysis is per pattern
  const auto B = tridiagonal(45, 1.0, 0.0, -2.0);
  EXPECT_FALSE(f.factorize(B, false));
  EXPECT_GT(f.condition(), LinearPartFactor::kMaxCondition);
  // The same at 30 (κ ~ 1e9) is taken.
  f.reset("UmfPack");
  EXPECT_TRUE(f.factorize(tridiagonal(30, 1.0, 0.0, -2.0), false));
  EXPECT_LT(f.condition(), LinearPartFactor::kMaxCondition);
}

TEST(LinearPartFactor, SymmetricKindDeclinesNonsymmetric) {
  LinearPartFactor f;
  f.reset("ProfileSPD");
  ASSERT_TRUE(f.namedRequiresSymmetric());
  EXPECT_FALSE(f.factorize(tridiagonal(8, 4.0, -1.0, -2.0), false));
  f.reset("ProfileSPD");
  const auto A = tridiagonal(8, 4.0, -1.0, -1.0);
  ASSERT_TRUE(f.factorize(A, true));
  EXPECT_LT(solveError(f, A), 1e-14);
}
