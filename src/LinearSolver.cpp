#include "wrisees/LinearSolver.h"

#include <Eigen/CholmodSupport>
#include <Eigen/Dense>
#include <Eigen/UmfPackSupport>
#include <atomic>
#include <limits>
#include <memory>
#include <stdexcept>
#include <vector>

#include "wrisees/Error.h"
#include "wrisees/WorkerPool.h"

extern "C" {
#include <klu.h>
}

namespace wrisees {

namespace {

/// Eigen's UMFPACK wrapper keeps UMFPACK's Info array protected; this exposes its rcond.
class UmfPackLUWithInfo : public Eigen::UmfPackLU<Eigen::SparseMatrix<double>> {
 public:
  double rcond() const { return this->m_umfpackInfo(UMFPACK_RCOND); }
  /// x = A⁻ᵀ b with the kept numeric factorisation (Eigen only offers A⁻¹ b).
  void solveTransposed(const Eigen::VectorXd& b, Eigen::VectorXd& x) const {
    x.resize(b.size());
    umfpack_di_solve(UMFPACK_At, this->mp_matrix.outerIndexPtr(), this->mp_matrix.innerIndexPtr(),
                     this->mp_matrix.valuePtr(), x.data(), b.data(), this->m_numeric,
                     this->m_control.data(), this->m_umfpackInfo.data());
  }
};

/// CHOLMOD's own rcond estimate of the factor (Eigen does not expose it), and a solve that
/// reuses CHOLMOD's workspaces (cholmod_solve2) instead of allocating a result per call.
template <class Base>
class CholmodLLTWithInfo : public Base {
 public:
  CholmodLLTWithInfo() = default;
  CholmodLLTWithInfo(const CholmodLLTWithInfo&) = delete;
  CholmodLLTWithInfo& operator=(const CholmodLLTWithInfo&) = delete;
  ~CholmodLLTWithInfo() {
    for (cholmod_dense** d : {&x_, &y_, &e_})
      if (*d) cholmod_free_dense(d, &this->cholmod());
  }
  double rcond() const {
    auto& self = const_cast<CholmodLLTWithInfo&>(*this);
    return this->m_cholmodFactor ? cholmod_rcond(this->m_cholmodFactor, &self.cholmod()) : 1.0;
  }
  /// x = A⁻¹ b with the current factor (one column).
  void solveInto(const Eigen::VectorXd& b, Eigen::VectorXd& x) {
    cholmod_dense B = Eigen::viewAsCholmod(const_cast<Eigen::VectorXd&>(b));
    if (!cholmod_solve2(CHOLMOD_A, this->m_cholmodFactor, &B, nullptr, &x_, nullptr, &y_, &e_,
                        &this->cholmod()))
      throw std::runtime_error("CHOLMOD: the solve failed (out of memory)");
    x = Eigen::Map<const Eigen::VectorXd>(static_cast<const double*>(x_->x), b.size());
  }
  /// X = A⁻¹ X (several columns) through the same kept workspace: Eigen's solve() allocated
  /// two n × k temporaries a call (the low-rank columns, every few steps of a rolling wheel).
  void solveInPlace(Eigen::Ref<Eigen::MatrixXd> X) {
    cholmod_dense B = view(X);
    if (!cholmod_solve2(CHOLMOD_A, this->m_cholmodFactor, &B, nullptr, &x_, nullptr, &y_, &e_, &this->cholmod()))
      throw std::runtime_error("CHOLMOD: the solve failed (out of memory)");
    copyOut(x_, X);
  }
  /// solveInPlace with X's columns split between the team: CHOLMOD solves with one factor
  /// concurrently when each thread has its own cholmod_common and workspaces (the factor is
  /// only read). CHOLMOD's solve takes the columns in groups of four from the first (kChunk),
  /// and a column's bits depend on its group's size (its four-column kernel rounds otherwise
  /// than the one-column one); a part that starts at a multiple of four meets the same groups,
  /// so the result is solveInPlace's bit for bit. Four columns or fewer: one part.
  void solveInPlaceOnTeam(Eigen::Ref<Eigen::MatrixXd> X) {
    WorkerPool& pool = WorkerPool::shared();
    const Eigen::Index chunks = (X.cols() + kChunk - 1) / kChunk;
    const int parts = static_cast<int>(std::min<Eigen::Index>(pool.threads(), chunks));
    if (parts < 2) return solveInPlace(X);
    while (static_cast<int>(team_.size()) < pool.threads() - 1) team_.push_back(std::make_unique<Workspace>());
    std::atomic<bool> failed{false};
    auto part = [&](int i, int t) {
      const Eigen::Index c0 = std::min(X.cols(), kChunk * (chunks * i / parts));
      const Eigen::Index c1 = std::min(X.cols(), kChunk * (chunks * (i + 1) / parts));
      auto Xi = X.middleCols(c0, c1 - c0);
      cholmod_dense B = view(Xi);
      Workspace* w = t == 0 ? nullptr : team_[t - 1].get();
      cholmod_dense** x = w ? &w->x : &x_;
      if (!cholmod_solve2(CHOLMOD_A, this->m_cholmodFactor, &B, nullptr, x, nullptr, w ? &w->y : &y_,
                          w ? &w->e : &e_, w ? &w->common : &this->cholmod()))
        failed = true;
      else
        copyOut(*x, Xi);
    };
    pool.forEach(parts, part);
    if (failed) throw std::runtime_error("CHOLMOD: the solve failed (out of memory)");
  }

 private:
  /// A team thread's own CHOLMOD workspace (thread t ≥ 1 of WorkerPool::shared()).
  struct Workspace {
    cholmod_common common;
    cholmod_dense *x = nullptr, *y = nullptr, *e = nullptr;
    Workspace() {
      cholmod_start(&common);
      common.print = 0;
    }
    ~Workspace() {
      for (cholmod_dense** d : {&x, &y, &e})
        if (*d) cholmod_free_dense(d, &common);
      cholmod_finish(&common);
    }
    Workspace(const Workspace&) = delete;
    Workspace& operator=(const Workspace&) = delete;
  };
  static cholmod_dense view(Eigen::Ref<Eigen::MatrixXd> X) {
    cholmod_dense B{};
    B.nrow = static_cast<std::size_t>(X.rows());
    B.ncol = static_cast<std::size_t>(X.cols());
    B.d = static_cast<std::size_t>(X.outerStride());
    B.nzmax = B.d * B.ncol;
    B.x = X.data();
    B.xtype = CHOLMOD_REAL;
    B.dtype = CHOLMOD_DOUBLE;
    return B;
  }
  static void copyOut(const cholmod_dense* x, Eigen::Ref<Eigen::MatrixXd> X) {
    const double* out = static_cast<const double*>(x->x);
    for (Eigen::Index c = 0; c < X.cols(); ++c)
      X.col(c) = Eigen::Map<const Eigen::VectorXd>(out + c * static_cast<Eigen::Index>(x->d), X.rows());
  }
  static constexpr Eigen::Index kChunk = 4;  ///< cholmod_solve2's columns per group
  cholmod_dense *x_ = nullptr, *y_ = nullptr, *e_ = nullptr;
  std::vector<std::unique_ptr<Workspace>> team_;
};
using SupernodalLLT = Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>, Eigen::Lower>;
using SimplicialLLT = Eigen::CholmodSimplicialLLT<Eigen::SparseMatrix<double>, Eigen::Lower>;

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
  void solveInPlace(Eigen::Ref<Eigen::MatrixXd> X) override { X = lu_.solve(Eigen::MatrixXd(X)); }
  double rcondEstimate() const override { return lu_.rcond(); }
  void solveTransposed(const Eigen::VectorXd& b, Eigen::VectorXd& x) override { lu_.solveTransposed(b, x); }

 private:
  UmfPackLUWithInfo lu_;
};

/// CHOLMOD Cholesky: symmetric positive definite matrices (lower triangle). Supernodal for the
/// `system` names; simplicial for a constant matrix solved thousands of times
/// (makeConstantSPDSolver): these matrices are narrow-banded with small supernodes, whose
/// per-supernode BLAS-2 calls made the supernodal solve 1.7× slower (bench_seven_span
/// BM_SolveCholmod*: 380 against 220 µs on the seven-span matrix; docs/fe-core.md §6).
template <class Factor>
class CholmodSolver : public LinearSolver {
 public:
  // Failures are reported by the caller (an error, or another solver for the low-rank split's
  // trial of an SPD linear part), so CHOLMOD's own warning lines are turned off.
  CholmodSolver() { llt_.cholmod().print = 0; }
  void analyzePattern(const Eigen::SparseMatrix<double>& A) override { llt_.analyzePattern(A); }
  bool factorize(const Eigen::SparseMatrix<double>& A) override {
    llt_.factorize(A);
    return llt_.info() == Eigen::Success;
  }
  void solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) override { llt_.solveInto(b, x); }
  void solveInPlace(Eigen::Ref<Eigen::MatrixXd> X) override { llt_.solveInPlace(X); }
  void solveInPlaceOnTeam(Eigen::Ref<Eigen::MatrixXd> X) override { llt_.solveInPlaceOnTeam(X); }
  bool requiresSymmetric() const override { return true; }
  double rcondEstimate() const override { return llt_.rcond(); }
  void solveTransposed(const Eigen::VectorXd& b, Eigen::VectorXd& x) override { llt_.solveInto(b, x); }

 private:
  CholmodLLTWithInfo<Factor> llt_;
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
  void solveInPlace(Eigen::Ref<Eigen::MatrixXd> X) override {
    if (X.cols() == 0) return;
    if (X.outerStride() == n_) {
      klu_solve(symbolic_, numeric_, n_, static_cast<int>(X.cols()), X.data(), &common_);
      return;
    }
    Eigen::MatrixXd Y = X;
    klu_solve(symbolic_, numeric_, n_, static_cast<int>(Y.cols()), Y.data(), &common_);
    X = Y;
  }
  double rcondEstimate() const override {
    return numeric_ && klu_rcond(symbolic_, numeric_, &common_) ? common_.rcond : 1.0;
  }
  void solveTransposed(const Eigen::VectorXd& b, Eigen::VectorXd& x) override {
    x = b;
    klu_tsolve(symbolic_, numeric_, n_, 1, x.data(), &common_);
  }

 private:
  void release() {
    if (numeric_) klu_free_numeric(&numeric_, &common_);
    if (symbolic_) klu_free_symbolic(&symbolic_, &common_);
  }
  mutable klu_common common_;
  klu_symbolic* symbolic_ = nullptr;
  klu_numeric* numeric_ = nullptr;
  int n_ = 0;
};

/// Dense LU for small models (OpenSees FullGeneral).
class DenseSolver : public LinearSolver {
 public:
  void analyzePattern(const Eigen::SparseMatrix<double>& A) override {
    // 20 000 equations are 3.2 GB dense: beyond that the sparse solvers are the only sane choice.
    if (A.rows() > kMaxDense)
      throw InputError("system " + name + ": " + std::to_string(A.rows()) +
                       " equations are too many for a dense matrix (at most " + std::to_string(kMaxDense) +
                       "); use UmfPack or SparseGeneral");
  }
  static constexpr Eigen::Index kMaxDense = 20000;
  bool factorize(const Eigen::SparseMatrix<double>& A) override {
    dense_ = Eigen::MatrixXd(A);
    lu_.compute(dense_);
    return A.rows() == 0 || lu_.rcond() > 10 * std::numeric_limits<double>::epsilon();
  }
  void solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) override { x = lu_.solve(b); }
  void solveInPlace(Eigen::Ref<Eigen::MatrixXd> X) override { X = lu_.solve(Eigen::MatrixXd(X)); }
  double rcondEstimate() const override { return lu_.rcond(); }
  void solveTransposed(const Eigen::VectorXd& b, Eigen::VectorXd& x) override {
    x = lu_.transpose().solve(b);
  }

 private:
  Eigen::MatrixXd dense_;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
};

}  // namespace

double LinearSolver::conditionEstimate(const Eigen::SparseMatrix<double>& A) {
  const Eigen::Index n = A.rows();
  if (n == 0) return 1.0;
  double normA = 0.0;  // ‖A‖₁: the largest column sum
  for (Eigen::Index j = 0; j < A.outerSize(); ++j) {
    double s = 0.0;
    for (Eigen::SparseMatrix<double>::InnerIterator it(A, j); it; ++it) s += std::abs(it.value());
    normA = std::max(normA, s);
  }
  // Hager's power iteration for ‖A⁻¹‖₁ (as LAPACK's dlacon), at most 5 steps.
  cx_.setConstant(n, 1.0 / static_cast<double>(n));
  double est = 0.0;
  Eigen::Index jLast = -1;
  for (int iter = 0; iter < 5; ++iter) {
    solve(cx_, cy_);
    if (!cy_.allFinite()) return std::numeric_limits<double>::infinity();
    const double e = cy_.lpNorm<1>();
    if (iter > 0 && e <= est) break;
    est = e;
    cx_ = cy_.unaryExpr([](double v) { return v >= 0.0 ? 1.0 : -1.0; });
    solveTransposed(cx_, cz_);
    Eigen::Index j;
    const double zmax = cz_.cwiseAbs().maxCoeff(&j);
    if (iter > 0 && (j == jLast || zmax <= cz_.dot(cx_))) break;
    jLast = j;
    cx_.setZero();
    cx_[j] = 1.0;
  }
  // Higham's extra vector guards against the estimator's blind spots.
  for (Eigen::Index i = 0; i < n; ++i)
    cx_[i] = (i % 2 ? -1.0 : 1.0) * (1.0 + static_cast<double>(i) / std::max<Eigen::Index>(1, n - 1));
  solve(cx_, cy_);
  if (!cy_.allFinite()) return std::numeric_limits<double>::infinity();
  est = std::max(est, 2.0 * cy_.lpNorm<1>() / (3.0 * static_cast<double>(n)));
  return normA * est;
}

std::unique_ptr<LinearSolver> makeConstantSPDSolver() {
  auto s = std::make_unique<CholmodSolver<SimplicialLLT>>();
  s->name = "SparseSPD";
  return s;
}

std::unique_ptr<LinearSolver> makeLinearSolver(const std::string& name) {
  std::unique_ptr<LinearSolver> s;
  if (name == "UmfPack" || name == "Umfpack" || name == "BandGeneral" || name == "BandGEN" ||
      name == "BandGen")
    s = std::make_unique<UmfpackSolver>();
  else if (name == "SparseGeneral" || name == "SuperLU" || name == "SparseGEN" || name == "KLU")
    s = std::make_unique<KluSolver>();
  else if (name == "ProfileSPD" || name == "BandSPD" || name == "SparseSPD" || name == "SparseSYM")
    s = std::make_unique<CholmodSolver<SupernodalLLT>>();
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
