// Sparse/dense linear solvers behind OpenSees' `system` names: UMFPACK (UmfPack, BandGeneral),
// KLU (SparseGeneral), CHOLMOD (SPD) and dense LU; symbolic analysis once, numeric on demand.
#pragma once
#include <Eigen/Sparse>
#include <memory>
#include <string>

namespace wrisees {

class LinearSolver {
 public:
  virtual ~LinearSolver() = default;
  /// Symbolic analysis for a fixed pattern.
  virtual void analyzePattern(const Eigen::SparseMatrix<double>& A) = 0;
  /// Numeric factorisation; false if the matrix is singular / not positive definite.
  virtual bool factorize(const Eigen::SparseMatrix<double>& A) = 0;
  virtual void solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) = 0;
  /// Several right-hand sides at once: X holds them on entry and the solutions on exit.
  virtual void solveInPlace(Eigen::Ref<Eigen::MatrixXd> X) = 0;
  /// The same, its columns shared between the worker team (WorkerPool; docs/fe-core.md §5g)
  /// where the solver allows concurrent solves with one factor (CHOLMOD: a workspace per
  /// thread); each column's solution is bit for bit solveInPlace's. Not from a team job.
  virtual void solveInPlaceOnTeam(Eigen::Ref<Eigen::MatrixXd> X) { solveInPlace(X); }
  virtual bool requiresSymmetric() const { return false; }
  /// Reciprocal condition estimate of the last factorisation (the solver's own cheap one:
  /// smallest over largest pivot magnitude for the LU solvers); 1 when unknown.
  virtual double rcondEstimate() const { return 1.0; }
  /// x = A⁻ᵀ b with the current factorisation (the condition estimator needs it).
  virtual void solveTransposed(const Eigen::VectorXd& b, Eigen::VectorXd& x) = 0;
  /// 1-norm condition number estimate κ₁(A) of the factorised A (Hager–Higham, a few solves
  /// with A and Aᵀ; a lower bound, usually within a factor 3). Unlike the pivot ratio it sees a
  /// long cantilever's ill-conditioning.
  double conditionEstimate(const Eigen::SparseMatrix<double>& A);
  /// The OpenSees name the user gave (for messages).
  std::string name;

 private:
  Eigen::VectorXd cx_, cy_, cz_;  ///< condition estimator work vectors, kept between calls
};

/// `system` name -> solver; throws InputError for unknown names.
std::unique_ptr<LinearSolver> makeLinearSolver(const std::string& name);
/// CHOLMOD for a constant SPD matrix factorised once and solved many times (a linear model's
/// effective matrix, the low-rank split's linear part): simplicial, whose solves are faster
/// here than the supernodal factor the `system` names get (docs/fe-core.md §6).
std::unique_ptr<LinearSolver> makeConstantSPDSolver();

}  // namespace wrisees
