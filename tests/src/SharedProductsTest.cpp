// SharedProducts: every sum bit for bit the one-thread Eigen product's, for any number of parts,
// with empty rows and columns, skipped terms, a transposed product, and a matrix that changed.
#include "wrisees/SharedProducts.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <stdexcept>
#include <vector>

namespace wrisees {
namespace {

using SpMat = Eigen::SparseMatrix<double>;

// Entries spread over sixteen orders of magnitude, so that a sum in another order differs.
SpMat randomMatrix(int rows, int cols, double density, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0), e(-8.0, 8.0);
  std::vector<Eigen::Triplet<double>> t;
  for (int j = 0; j < cols; ++j) {
    if (j % 7 == 3) continue;  // empty columns
    for (int i = 0; i < rows; ++i)
      if (i % 11 != 5 && u(gen) < density) t.emplace_back(i, j, (u(gen) - 0.5) * std::pow(10.0, e(gen)));
  }
  SpMat A(rows, cols);
  A.setFromTriplets(t.begin(), t.end());
  A.makeCompressed();
  return A;
}

Eigen::VectorXd randomVector(int n, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0), e(-6.0, 6.0);
  Eigen::VectorXd x(n);
  for (int i = 0; i < n; ++i) x[i] = u(gen) * std::pow(10.0, e(gen));
  return x;
}

bool bitwiseEqual(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  if (a.size() != b.size()) return false;
  for (Eigen::Index i = 0; i < a.size(); ++i)
    if (std::memcmp(&a[i], &b[i], sizeof(double)) != 0) return false;
  return true;
}

TEST(SharedProducts, TermsInOrderBitForBitForAnyParts) {
  const int n = 300;
  const SpMat K = randomMatrix(n, n, 0.05, 1), C = randomMatrix(n, 170, 0.08, 2), M = randomMatrix(n, n, 0.02, 3);
  const Eigen::VectorXd xk = randomVector(n, 4), xc = randomVector(170, 5), xm = randomVector(n, 6);
  const Eigen::VectorXd y0 = randomVector(n, 7);
  for (int skip = -1; skip < 3; ++skip) {
    Eigen::VectorXd expected = y0;
    if (skip != 0) expected.noalias() -= K * xk;
    if (skip != 1) expected.noalias() -= C * xc;
    if (skip != 2) expected.noalias() -= M * xm;
    for (int parts : {1, 2, 3, 5, 64}) {
      SharedProducts p;
      p.prepare({&K, &C, &M}, parts);
      Eigen::VectorXd y = y0;
      p.subtract({skip == 0 ? nullptr : &xk, skip == 1 ? nullptr : &xc, skip == 2 ? nullptr : &xm}, y);
      EXPECT_EQ(p.lastParts(), parts);
      EXPECT_TRUE(bitwiseEqual(y, expected)) << "parts " << parts << " skip " << skip;
    }
  }
  // The data is order-sensitive: the terms summed the other way round differ somewhere.
  Eigen::VectorXd reversed = y0;
  reversed.noalias() -= M * xm;
  reversed.noalias() -= C * xc;
  reversed.noalias() -= K * xk;
  Eigen::VectorXd y = y0;
  SharedProducts p;
  p.prepare({&K, &C, &M}, 2);
  p.subtract({&xk, &xc, &xm}, y);
  EXPECT_FALSE(bitwiseEqual(y, reversed));
}

TEST(SharedProducts, TransposedBitForBit) {
  const SpMat A = randomMatrix(250, 400, 0.04, 11);
  const Eigen::VectorXd x = randomVector(250, 12), y0 = randomVector(400, 13);
  Eigen::VectorXd expected = y0;
  expected.noalias() -= A.transpose() * x;
  for (int parts : {1, 2, 3, 7}) {
    SharedProducts p;
    p.prepare({&A}, parts);
    Eigen::VectorXd y = y0;
    p.subtractTransposed(x, y);
    EXPECT_TRUE(bitwiseEqual(y, expected)) << "parts " << parts;
  }
}

TEST(SharedProducts, TheTeamsDefaultAndAMatrixThatChanged) {
  SpMat A = randomMatrix(400, 400, 0.2, 21);  // ~32 000 nonzeros: shared when the team has two
  ASSERT_GE(A.nonZeros(), SharedProducts::kMinShared);
  SharedProducts p;
  p.prepare({&A});
  Eigen::VectorXd x = randomVector(400, 22), y = randomVector(400, 23), expected = y;
  p.subtract({&x}, y);
  expected.noalias() -= A * x;
  EXPECT_TRUE(bitwiseEqual(y, expected));
  // Another size and pattern behind the same object: split again at the next product.
  A = randomMatrix(150, 90, 0.3, 24);
  x = randomVector(90, 25);
  y = randomVector(150, 26);
  expected = y;
  p.subtract({&x}, y);
  expected.noalias() -= A * x;
  EXPECT_TRUE(bitwiseEqual(y, expected));
  const SpMat small = randomMatrix(20, 20, 0.2, 27);
  SharedProducts q;
  q.prepare({&small});
  Eigen::VectorXd xs = randomVector(20, 28), ys = randomVector(20, 29);
  q.subtract({&xs}, ys);
  EXPECT_EQ(q.lastParts(), 1);  // below kMinShared: on the calling thread
}

TEST(SharedProducts, MisuseIsALogicError) {
  SharedProducts p;
  const SpMat A = randomMatrix(10, 10, 0.3, 31), B = randomMatrix(12, 10, 0.3, 32);
  EXPECT_THROW(p.prepare({&A, &B}), std::logic_error);  // rows differ
  SpMat U = A;
  U.uncompress();
  EXPECT_THROW(p.prepare({&U}), std::logic_error);
  p.prepare({&A, &A});
  Eigen::VectorXd x = Eigen::VectorXd::Ones(10), y = Eigen::VectorXd::Zero(10);
  EXPECT_THROW(p.subtract({&x}, y), std::logic_error);  // one vector per term
  EXPECT_THROW(p.subtractTransposed(x, y), std::logic_error);  // one term only
}

}  // namespace
}  // namespace wrisees
