#include "wrisees/LinearSolver.h"

#include <Eigen/CholmodSupport>
#include <Eigen/Dense>
#include <Eigen/UmfPackSupport>
#include <limits>

#include "wrisees/Error.h"

namespace wrisees {

namespace {

/// UMFPACK sparse LU: general (nonsymmetric) matrices.
class UmfpackSolver : public LinearSolver {
 public:
  // Iterative refinement (UMFPACK's default, up to 2 steps) doubles the solve cost; the
  // Newton iteration corrects the residual anyway.
  UmfpackSolver() { lu_.umfpackControl()(UMFPACK_IRSTEP) = 0; }
  void analyzePattern(const Eigen::SparseMatrix<double>& A) override { lu_.analyzePattern(A); }
  bool factorize(const Eigen::SparseMatrix<double>& A) override {
    lu_.factorize(A);
    return lu_.info() == Eigen::Success;
  }
  void solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) override { x = lu_.solve(b); }

 private:
  Eigen::UmfPackLU<Eigen::SparseMatrix<double>> lu_;
};

/// CHOLMOD supernodal Cholesky: symmetric positive definite matrices (lower triangle).
class CholmodSolver : public LinearSolver {
 public:
  void analyzePattern(const Eigen::SparseMatrix<double>& A) override { llt_.analyzePattern(A); }
  bool factorize(const Eigen::SparseMatrix<double>& A) override {
    llt_.factorize(A);
    return llt_.info() == Eigen::Success;
  }
  void solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) override { x = llt_.solve(b); }
  bool requiresSymmetric() const override { return true; }

 private:
  Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>, Eigen::Lower> llt_;
};

/// Dense LU for small models (OpenSees FullGeneral).
class DenseSolver : public LinearSolver {
 public:
  void analyzePattern(const Eigen::SparseMatrix<double>&) override {}
  bool factorize(const Eigen::SparseMatrix<double>& A) override {
    dense_ = Eigen::MatrixXd(A);
    lu_.compute(dense_);
    return A.rows() == 0 || lu_.rcond() > 10 * std::numeric_limits<double>::epsilon();
  }
  void solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) override { x = lu_.solve(b); }

 private:
  Eigen::MatrixXd dense_;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
};

}  // namespace

std::unique_ptr<LinearSolver> makeLinearSolver(const std::string& name) {
  std::unique_ptr<LinearSolver> s;
  if (name == "UmfPack" || name == "Umfpack" || name == "SparseGeneral" || name == "SuperLU" ||
      name == "SparseGEN" || name == "BandGeneral" || name == "BandGEN" || name == "BandGen")
    s = std::make_unique<UmfpackSolver>();
  else if (name == "ProfileSPD" || name == "BandSPD" || name == "SparseSPD" || name == "SparseSYM")
    s = std::make_unique<CholmodSolver>();
  else if (name == "FullGeneral" || name == "FullGEN")
    s = std::make_unique<DenseSolver>();
  else
    throw InputError("system: unknown system '" + name +
                     "'; expected UmfPack, SparseGeneral, BandGeneral, ProfileSPD, BandSPD, "
                     "SparseSPD or FullGeneral");
  s->name = name;
  return s;
}

}  // namespace wrisees
