#include "wrisees/LinearSolver.h"

#include <Eigen/CholmodSupport>
#include <Eigen/Dense>
#include <Eigen/UmfPackSupport>
#include <limits>

#include "wrisees/Error.h"

extern "C" {
#include <klu.h>
}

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

/// KLU sparse LU (SuiteSparse): symbolic analysis once, then klu_refactor with the kept
/// pivot order — much cheaper than a fresh factorisation when only the values change, as in
/// a Newton iteration; a fresh klu_factor when the pivots degrade.
class KluSolver : public LinearSolver {
 public:
  KluSolver() { klu_defaults(&common_); }
  ~KluSolver() override { release(); }
  void analyzePattern(const Eigen::SparseMatrix<double>& A) override {
    release();
    n_ = static_cast<int>(A.rows());
    symbolic_ = klu_analyze(n_, const_cast<int*>(A.outerIndexPtr()), const_cast<int*>(A.innerIndexPtr()), &common_);
  }
  bool factorize(const Eigen::SparseMatrix<double>& A) override {
    if (!symbolic_) return false;
    int* Ap = const_cast<int*>(A.outerIndexPtr());
    int* Ai = const_cast<int*>(A.innerIndexPtr());
    double* Ax = const_cast<double*>(A.valuePtr());
    if (numeric_ && klu_refactor(Ap, Ai, Ax, symbolic_, numeric_, &common_) &&
        klu_rcond(symbolic_, numeric_, &common_) && common_.rcond > 1e-12)
      return true;
    if (numeric_) klu_free_numeric(&numeric_, &common_);
    numeric_ = klu_factor(Ap, Ai, Ax, symbolic_, &common_);
    if (!numeric_ || common_.status == KLU_SINGULAR) return false;
    return true;
  }
  void solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) override {
    x = b;
    klu_solve(symbolic_, numeric_, n_, 1, x.data(), &common_);
  }

 private:
  void release() {
    if (numeric_) klu_free_numeric(&numeric_, &common_);
    if (symbolic_) klu_free_symbolic(&symbolic_, &common_);
  }
  klu_common common_;
  klu_symbolic* symbolic_ = nullptr;
  klu_numeric* numeric_ = nullptr;
  int n_ = 0;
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
  if (name == "UmfPack" || name == "Umfpack" || name == "BandGeneral" || name == "BandGEN" ||
      name == "BandGen")
    s = std::make_unique<UmfpackSolver>();
  else if (name == "SparseGeneral" || name == "SuperLU" || name == "SparseGEN" || name == "KLU")
    s = std::make_unique<KluSolver>();
  else if (name == "ProfileSPD" || name == "BandSPD" || name == "SparseSPD" || name == "SparseSYM")
    s = std::make_unique<CholmodSolver>();
  else if (name == "FullGeneral" || name == "FullGEN")
    s = std::make_unique<DenseSolver>();
  else
    throw InputError("system: unknown system '" + name +
                     "'; expected UmfPack, SparseGeneral, BandGeneral, ProfileSPD, BandSPD, "
                     "SparseSPD, FullGeneral or KLU");
  s->name = name;
  return s;
}

}  // namespace wrisees
