#include "wrisees/EigenSolver.h"

#include <Eigen/CholmodSupport>
#include <Eigen/Dense>
#include <Eigen/UmfPackSupport>
#include <Spectra/SymGEigsShiftSolver.h>
#include <algorithm>
#include <numeric>
#include <string>

#include "wrisees/AnalysisModel.h"
#include "wrisees/Domain.h"
#include "wrisees/Error.h"

namespace wrisees {

namespace {

using SpMat = Eigen::SparseMatrix<double>;

/// y = (K - sigma M)^{-1} x with sigma = 0 (K factorised once).
class ShiftInvertOp {
 public:
  using Scalar = double;
  explicit ShiftInvertOp(const SpMat& K) : n_(K.rows()) {
    llt_.compute(K);
    useLU_ = llt_.info() != Eigen::Success;
    if (useLU_) {
      lu_.compute(K);
      if (lu_.info() != Eigen::Success)
        throw NumericalError("eigen: the stiffness matrix is singular; check supports and constraints");
    }
  }
  Eigen::Index rows() const { return n_; }
  Eigen::Index cols() const { return n_; }
  void set_shift(double) {}
  void perform_op(const double* x, double* y) const {
    Eigen::Map<const Eigen::VectorXd> xv(x, n_);
    Eigen::Map<Eigen::VectorXd> yv(y, n_);
    if (useLU_) yv = lu_.solve(xv);
    else yv = llt_.solve(xv);
  }

 private:
  Eigen::Index n_;
  mutable Eigen::CholmodSupernodalLLT<SpMat, Eigen::Lower> llt_;
  mutable Eigen::UmfPackLU<SpMat> lu_;
  bool useLU_ = false;
};

class MassOp {
 public:
  using Scalar = double;
  explicit MassOp(const SpMat& M) : M_(M) {}
  Eigen::Index rows() const { return M_.rows(); }
  Eigen::Index cols() const { return M_.cols(); }
  void perform_op(const double* x, double* y) const {
    Eigen::Map<const Eigen::VectorXd> xv(x, M_.rows());
    Eigen::Map<Eigen::VectorXd> yv(y, M_.rows());
    yv = M_ * xv;
  }

 private:
  const SpMat& M_;
};

void denseEigen(const SpMat& K, const SpMat& M, int n, Eigen::VectorXd& lam, Eigen::MatrixXd& phi) {
  Eigen::MatrixXd Kd(K), Md(M);
  Eigen::LLT<Eigen::MatrixXd> llt(Kd);
  if (llt.info() != Eigen::Success)
    throw NumericalError("eigen: the stiffness matrix is not positive definite; check supports");
  // S = L^-1 M L^-T has eigenvalues nu = 1/lambda (massless DOFs give nu = 0).
  Eigen::MatrixXd S = llt.matrixL().solve(Md);
  S = llt.matrixL().solve(S.transpose()).transpose();
  S = 0.5 * (S + S.transpose());
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(S);
  const int N = static_cast<int>(Kd.rows());
  lam.resize(n);
  phi.resize(N, n);
  for (int k = 0; k < n; ++k) {
    int idx = N - 1 - k;  // largest nu first
    lam[k] = 1.0 / es.eigenvalues()[idx];
    phi.col(k) = llt.matrixU().solve(es.eigenvectors().col(idx));
  }
}

}  // namespace

std::vector<double> solveGeneralizedEigen(AnalysisModel& m, int n) {
  if (n <= 0) throw InputError("eigen: the number of modes must be a positive integer");
  const int neq = m.map.numEquations();
  if (neq == 0) throw InputError("eigen: the model has no free degrees of freedom");
  m.assembler.assembleMatrix(1.0, 0.0, 0.0, TangentKind::Current);
  SpMat K = m.assembler.matrix();
  m.assembler.assembleMass();
  SpMat M = m.assembler.matrix();
  int massDofs = 0;
  for (int i = 0; i < neq; ++i)
    if (M.coeff(i, i) > 0.0) ++massDofs;
  if (n > massDofs)
    throw InputError("eigen: " + std::to_string(n) + " modes requested but only " +
                     std::to_string(massDofs) + " degrees of freedom carry mass");

  Eigen::VectorXd lam;
  Eigen::MatrixXd phi;
  if (neq <= 400 || n + 2 >= neq) {
    denseEigen(K, M, n, lam, phi);
  } else {
    ShiftInvertOp op(K);
    MassOp bop(M);
    int ncv = std::min(neq, std::max(2 * n + 1, n + 20));
    Spectra::SymGEigsShiftSolver<ShiftInvertOp, MassOp, Spectra::GEigsMode::ShiftInvert> es(
        op, bop, n, ncv, 0.0);
    es.init();
    es.compute(Spectra::SortRule::LargestMagn, 1000, 1e-12);
    if (es.info() != Spectra::CompInfo::Successful)
      throw NumericalError("eigen: the Lanczos iteration did not converge for " +
                           std::to_string(n) + " modes");
    lam = es.eigenvalues();
    phi = es.eigenvectors();
  }
  // Ascending order and M-orthonormal vectors.
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return lam[a] < lam[b]; });
  std::vector<double> out(n);
  Eigen::MatrixXd sorted(neq, n);
  for (int k = 0; k < n; ++k) {
    out[k] = lam[order[k]];
    Eigen::VectorXd v = phi.col(order[k]);
    double s = std::sqrt(v.dot(M * v));
    sorted.col(k) = s > 0 ? Eigen::VectorXd(v / s) : v;
  }
  Eigen::VectorXd col, nodeVec;
  for (Node* node : m.map.nodes()) {
    node->eigenvectors.setZero(node->ndf(), n);
    for (int k = 0; k < n; ++k) {
      col = sorted.col(k);
      m.map.expandToNode(col, *node, nodeVec);
      node->eigenvectors.col(k) = nodeVec;
    }
  }
  return out;
}

}  // namespace wrisees
