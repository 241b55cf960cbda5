// y −= Σ A_k x_k and y −= Aᵀ x for the large sparse matrices of a step (the residuals from the
// linear part's matrices), shared out between the worker team with every sum bit for bit Eigen's.
#pragma once
#include <Eigen/Sparse>
#include <initializer_list>
#include <vector>

namespace wrisees {

/// The terms' matrices are column-major (Eigen's default) with the same number of rows, their
/// patterns read by prepare(); a term whose pattern changed since (another size, other index
/// arrays) is prepared again at the next product, and a rebuilt matrix must be prepared by its
/// owner (prepare) since a new pattern can reuse the old one's memory.
///
/// Why bit for bit: Eigen's column-major product adds A(i, j)·(−x_j) to y_i column by column;
/// here each thread owns a range of rows and walks every column's part within its rows, so each
/// y_i receives the same terms in the same order (docs/fe-core.md §5g). The transposed product
/// is a dot product per column, each thread a range of columns, as Eigen's row-major product.
class SharedProducts {
 public:
  /// The matrices of the terms (at most kMaxTerms), split into `parts` ranges (0: one per thread
  /// of the process' team, one below kMinShared nonzeros in all; any count gives the same sums).
  void prepare(std::initializer_list<const Eigen::SparseMatrix<double>*> terms, int parts = 0);
  /// Forget the terms (their matrices are about to be rebuilt).
  void clear();
  bool prepared() const { return !terms_.empty(); }

  /// y −= A_0 x_0; y −= A_1 x_1; … in order, a null x skipping its term: bit for bit the
  /// sequence of y.noalias() -= A_k * x_k.
  void subtract(std::initializer_list<const Eigen::VectorXd*> x, Eigen::VectorXd& y);
  /// y −= A_0ᵀ x: bit for bit y.noalias() -= A_0.transpose() * x.
  void subtractTransposed(const Eigen::VectorXd& x, Eigen::VectorXd& y);

  /// Parts the last product was shared into (1: on the calling thread).
  int lastParts() const { return lastParts_; }
  static constexpr int kMaxTerms = 4;
  /// Below this many nonzeros in all a product stays on the calling thread (the team's hand-over
  /// costs a few microseconds).
  static constexpr long kMinShared = 20000;

 private:
  struct Term {
    const Eigen::SparseMatrix<double>* A = nullptr;
    const int* outer = nullptr;
    const int* inner = nullptr;
    Eigen::Index rows = 0, cols = 0, nnz = 0;
    /// For part p ≥ 1 and column j: the first position of column j whose row is ≥ rowStart_[p],
    /// at [j·(parts − 1) + p − 1].
    std::vector<int> split;
    std::vector<int> colStart;  ///< parts + 1 column bounds of the transposed product
  };
  void prepareTerm(Term& t) const;
  bool current(const Term& t) const;
  void prepareAll();
  int requestedParts_ = 0;
  int parts_ = 1;
  std::vector<Term> terms_;
  std::vector<int> rowStart_;  ///< parts + 1 row bounds, balanced by the terms' nonzeros
  int lastParts_ = 1;
};

}  // namespace wrisees
