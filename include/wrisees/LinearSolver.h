// Sparse/dense linear solvers behind OpenSees' `system` names: UMFPACK (general),
// CHOLMOD (SPD) and dense LU; symbolic analysis once, numeric factorisation on demand.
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
  virtual bool requiresSymmetric() const { return false; }
  /// Reciprocal condition estimate of the last factorisation (the solver's own cheap one:
  /// smallest over largest pivot magnitude for the LU solvers); 1 when unknown.
  virtual double rcondEstimate() const { return 1.0; }
  /// The OpenSees name the user gave (for messages).
  std::string name;
};

/// `system` name -> solver; throws InputError for unknown names.
std::unique_ptr<LinearSolver> makeLinearSolver(const std::string& name);

}  // namespace wrisees
