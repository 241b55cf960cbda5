// The low-rank strategy's factor of the linear part A_lin (docs/fe-core.md §5b): CHOLMOD when it
// is symmetric positive definite, else a solver of the user's `system` kind; declines what would lose digits.
#pragma once
#include <Eigen/Sparse>
#include <memory>
#include <string>

#include "wrisees/LinearSolver.h"

namespace wrisees {

class LinearPartFactor {
 public:
  /// Below this reciprocal condition estimate A_lin counts as singular (UMFPACK factorises an
  /// exactly singular matrix with round-off pivots; Z would be huge and the update cancel).
  static constexpr double kMinRcond = 1e-12;
  /// Above this 1-norm condition estimate A_lin is declined: the update would lose digits the
  /// full factorisation keeps (and the full path checks its own conditioning).
  static constexpr double kMaxCondition = 1e12;

  /// A solver of the named `system` kind, and CHOLMOD beside it unless that kind is symmetric.
  /// Every matrix factorised until the next reset has one pattern (its analysis is kept).
  void reset(const std::string& solverName);
  /// No solvers (a model the low-rank strategy does not take).
  void clear();
  /// Factorise A; `symmetric`: A is (the assembler says so). CHOLMOD is tried first for a
  /// symmetric A when the named kind is not itself symmetric. False when A is singular, too
  /// ill-conditioned, or not symmetric for a symmetric named kind: the caller takes another path.
  bool factorize(const Eigen::SparseMatrix<double>& A, bool symmetric);
  /// The named `system` kind takes symmetric matrices only (the blocks must then be symmetric too).
  bool namedRequiresSymmetric() const { return general_->requiresSymmetric(); }
  /// The solver holding the last successful factorisation.
  LinearSolver& solver() { return *holder_; }
  const LinearSolver& solver() const { return *holder_; }
  /// 1-norm condition estimate of the last factorisation that passed the pivot check (0: none).
  double condition() const { return condition_; }
  /// Condition estimates made so far (one per factorisation that passed the pivot check).
  long conditionEstimates() const { return estimates_; }

 private:
  bool factorWith(LinearSolver& solver, bool& analyzed, const Eigen::SparseMatrix<double>& A);
  std::unique_ptr<LinearSolver> general_, spd_;
  bool generalAnalyzed_ = false, spdAnalyzed_ = false;
  LinearSolver* holder_ = nullptr;
  double condition_ = 0.0;
  long estimates_ = 0;
};

}  // namespace wrisees
