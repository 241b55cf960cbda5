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
  virtual bool requiresSymmetric() const { return false; }
  /// The OpenSees name the user gave (for messages).
  std::string name;
};

/// `system` name -> solver; throws InputError for unknown names.
std::unique_ptr<LinearSolver> makeLinearSolver(const std::string& name);

}  // namespace wrisees
