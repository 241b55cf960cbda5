// The shared sparse products of SharedProducts.h: rows (or, transposed, columns) split into one
// range per thread of the team, balanced by nonzeros; the loops are Eigen 3.4's own
// (SparseDenseProduct.h), so that the sums come out bit for bit as one thread's.
#include "wrisees/SharedProducts.h"

#include <algorithm>
#include <stdexcept>

#include "wrisees/WorkerPool.h"

namespace wrisees {

namespace {
using SpMat = Eigen::SparseMatrix<double>;

// Bounds b_0 = 0 < … < b_parts = n such that each range holds about 1/parts of `count`'s sum.
void balancedBounds(const std::vector<long>& count, int parts, std::vector<int>& bounds) {
  const int n = static_cast<int>(count.size());
  long total = 0;
  for (long c : count) total += c;
  bounds.assign(parts + 1, n);
  bounds[0] = 0;
  long run = 0;
  int p = 1;
  for (int i = 0; i < n && p < parts; ++i) {
    run += count[i];
    while (p < parts && run * parts >= total * p) bounds[p++] = i + 1;
  }
}
}  // namespace

void SharedProducts::clear() {
  terms_.clear();
  rowStart_.clear();
}

void SharedProducts::prepare(std::initializer_list<const SpMat*> terms, int parts) {
  if (terms.size() == 0 || terms.size() > kMaxTerms)
    throw std::logic_error("SharedProducts: between one and kMaxTerms terms");
  if (parts < 0) throw std::logic_error("SharedProducts: a negative number of parts");
  requestedParts_ = parts;
  terms_.clear();
  for (const SpMat* A : terms) {
    if (!A || !A->isCompressed() || A->rows() != (*terms.begin())->rows())
      throw std::logic_error("SharedProducts: compressed matrices with the same number of rows");
    Term t;
    t.A = A;
    terms_.push_back(std::move(t));
  }
  prepareAll();
}

bool SharedProducts::current(const Term& t) const {
  return t.outer == t.A->outerIndexPtr() && t.inner == t.A->innerIndexPtr() && t.rows == t.A->rows() &&
         t.cols == t.A->cols() && t.nnz == t.A->nonZeros() && t.A->isCompressed();
}

void SharedProducts::prepareAll() {
  long nnz = 0;
  for (const Term& t : terms_) nnz += t.A->nonZeros();
  const int team = WorkerPool::shared().threads();
  parts_ = requestedParts_ > 0 ? requestedParts_ : (nnz >= kMinShared ? team : 1);
  const Eigen::Index rows = terms_.front().A->rows();
  std::vector<long> count(rows, 0);
  for (const Term& t : terms_)
    for (Eigen::Index k = 0; k < t.A->nonZeros(); ++k) ++count[t.A->innerIndexPtr()[k]];
  balancedBounds(count, parts_, rowStart_);
  for (Term& t : terms_) prepareTerm(t);
}

void SharedProducts::prepareTerm(Term& t) const {
  const SpMat& A = *t.A;
  t.outer = A.outerIndexPtr();
  t.inner = A.innerIndexPtr();
  t.rows = A.rows();
  t.cols = A.cols();
  t.nnz = A.nonZeros();
  const int between = parts_ - 1;
  t.split.assign(static_cast<std::size_t>(t.cols) * between, 0);
  for (Eigen::Index j = 0; j < t.cols; ++j) {
    const int* first = t.inner + t.outer[j];
    const int* last = t.inner + t.outer[j + 1];
    // The split needs each column's rows ascending (as Eigen's assembly and prune leave them).
    if (!std::is_sorted(first, last) || std::adjacent_find(first, last) != last)
      throw std::logic_error("SharedProducts: a column's row indices are not strictly ascending");
    for (int p = 1; p < parts_; ++p)
      t.split[j * between + p - 1] = static_cast<int>(std::lower_bound(first, last, rowStart_[p]) - t.inner);
  }
  std::vector<long> perColumn(t.cols);
  for (Eigen::Index j = 0; j < t.cols; ++j) perColumn[j] = t.outer[j + 1] - t.outer[j];
  balancedBounds(perColumn, parts_, t.colStart);
}

void SharedProducts::subtract(std::initializer_list<const Eigen::VectorXd*> x, Eigen::VectorXd& y) {
  if (x.size() != terms_.size()) throw std::logic_error("SharedProducts::subtract: one vector per term");
  bool stale = false;
  for (const Term& t : terms_) stale = stale || !current(t);
  if (stale) prepareAll();
  const Eigen::VectorXd* const* xs = x.begin();
  for (std::size_t k = 0; k < terms_.size(); ++k)
    if (y.size() != terms_[k].rows || (xs[k] && xs[k]->size() != terms_[k].cols))
      throw std::logic_error("SharedProducts::subtract: vector sizes do not match the matrices");
  const int between = parts_ - 1;
  double* out = y.data();
  // Part p: rows [rowStart_[p], rowStart_[p+1]) of every term, the terms in order and in each the
  // columns in order: y_i gets A(i, j)·(−x_j) in exactly the order of the one-thread product.
  auto part = [&](int p, int) {
    for (std::size_t k = 0; k < terms_.size(); ++k) {
      if (!xs[k]) continue;
      const Term& t = terms_[k];
      const double* value = t.A->valuePtr();
      const double* xv = xs[k]->data();
      for (Eigen::Index j = 0; j < t.cols; ++j) {
        const int b = p == 0 ? t.outer[j] : t.split[j * between + p - 1];
        const int e = p == between ? t.outer[j + 1] : t.split[j * between + p];
        const double xj = -1.0 * xv[j];  // Eigen's alpha · x_j, alpha = −1
        for (int q = b; q < e; ++q) out[t.inner[q]] += value[q] * xj;
      }
    }
  };
  lastParts_ = parts_;
  WorkerPool::shared().forEach(parts_, part);
}

void SharedProducts::subtractTransposed(const Eigen::VectorXd& x, Eigen::VectorXd& y) {
  if (terms_.size() != 1) throw std::logic_error("SharedProducts::subtractTransposed: one term");
  if (!current(terms_.front())) prepareAll();
  const Term& t = terms_.front();
  if (x.size() != t.rows || y.size() != t.cols)
    throw std::logic_error("SharedProducts::subtractTransposed: vector sizes do not match the matrix");
  const double* value = t.A->valuePtr();
  const double* xv = x.data();
  double* out = y.data();
  auto part = [&](int p, int) {
    for (int j = t.colStart[p]; j < t.colStart[p + 1]; ++j) {
      double sum = 0.0;
      for (int q = t.outer[j]; q < t.outer[j + 1]; ++q) sum += value[q] * xv[t.inner[q]];
      out[j] += -1.0 * sum;  // Eigen's res += alpha · tmp, alpha = −1
    }
  };
  lastParts_ = parts_;
  WorkerPool::shared().forEach(parts_, part);
}

}  // namespace wrisees
