#include "WRIUmfPackSOE.h"

#include <Graph.h>
#include <ID.h>
#include <Matrix.h>
#include <OPS_Globals.h>
#include <Vertex.h>
#include <VertexIter.h>
#include <elementAPI.h>
#include <umfpack.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>

namespace wrisees {

static_assert(UMFPACK_CONTROL == 20, "WRIUmfPackSolver::control_ is sized for UMFPACK_CONTROL");

WRIUmfPackSOE::WRIUmfPackSOE(WRIUmfPackSolver& solver) : LinearSOE(solver, kClassTag) {
  solver.setLinearSOE(*this);
}

int WRIUmfPackSOE::setSize(Graph& graph) {
  // Vertex a is equation a; its adjacency lists the equations it couples to. Each column holds
  // its own row and those, sorted (find() searches them by bisection).
  n_ = graph.getNumVertex();
  Ap_.assign(1, 0);
  Ai_.clear();
  std::vector<int> rows;
  for (int a = 0; a < n_; ++a) {
    const Vertex* v = graph.getVertexPtr(a);
    if (!v) {
      opserr << "WARNING system WRIUmfPack: equation " << a << " is not in the analysis graph" << endln;
      n_ = 0;
      Ap_.assign(1, 0);
      return -1;
    }
    const ID& adj = v->getAdjacency();
    rows.assign(1, a);
    for (int i = 0; i < adj.Size(); ++i) rows.push_back(adj(i));
    std::sort(rows.begin(), rows.end());
    rows.erase(std::unique(rows.begin(), rows.end()), rows.end());
    Ai_.insert(Ai_.end(), rows.begin(), rows.end());
    Ap_.push_back(static_cast<int>(Ai_.size()));
  }
  Ax_.assign(Ai_.size(), 0.0);
  X_.resize(n_);
  B_.resize(n_);
  X_.Zero();
  B_.Zero();
  factored_ = false;
  ++rebuilds_;
  trail_.clear();
  cursor_ = 0;
  return getSolver()->setSize();
}

int WRIUmfPackSOE::find(int row, int col) const {
  const int* first = Ai_.data() + Ap_[col];
  const int* last = Ai_.data() + Ap_[col + 1];
  const int* k = std::lower_bound(first, last, row);
  return (k != last && *k == row) ? static_cast<int>(k - Ai_.data()) : -1;
}

int WRIUmfPackSOE::locate(int row, int col) {
  if (cursor_ < trail_.size()) {
    const int k = trail_[cursor_];
    if (k >= Ap_[col] && k < Ap_[col + 1] && Ai_[k] == row) {
      ++cursor_;
      return k;
    }
  }
  const int k = find(row, col);
  if (cursor_ < trail_.size()) trail_[cursor_] = k;
  else trail_.push_back(k);
  ++cursor_;
  return k;
}

int WRIUmfPackSOE::addA(const Matrix& m, const ID& id, double fact) {
  if (fact == 0.0) return 0;
  const int size = id.Size();
  if (size != m.noRows() || size != m.noCols()) {
    opserr << "WARNING system WRIUmfPack: a " << m.noRows() << " x " << m.noCols() << " matrix for " << size
           << " equations" << endln;
    return -1;
  }
  for (int j = 0; j < size; ++j) {
    const int col = id(j);
    if (col < 0 || col >= n_) continue;  // constrained DOF
    for (int i = 0; i < size; ++i) {
      const int row = id(i);
      if (row < 0 || row >= n_) continue;
      const int k = locate(row, col);
      if (k < 0) {
        // The graph couples every pair an element connects: a missing entry is a structure
        // from another analysis (OpenSees' UmfPack would drop the entry silently).
        opserr << "WARNING system WRIUmfPack: no entry (" << row << ", " << col
               << ") in the system's structure; was the domain changed without a new analysis?" << endln;
        return -1;
      }
      Ax_[k] += fact * m(i, j);
    }
  }
  factored_ = false;
  return 0;
}

int WRIUmfPackSOE::addB(const Vector& v, const ID& id, double fact) {
  if (fact == 0.0) return 0;
  if (id.Size() != v.Size()) {
    opserr << "WARNING system WRIUmfPack: a vector of " << v.Size() << " for " << id.Size() << " equations" << endln;
    return -1;
  }
  for (int i = 0; i < id.Size(); ++i) {
    const int row = id(i);
    if (row >= 0 && row < n_) B_(row) += fact * v(i);
  }
  return 0;
}

int WRIUmfPackSOE::setB(const Vector& v, double fact) {
  if (v.Size() != n_) {
    opserr << "WARNING system WRIUmfPack: setB with " << v.Size() << " values for " << n_ << " equations" << endln;
    return -1;
  }
  for (int i = 0; i < n_; ++i) B_(i) = fact * v(i);
  return 0;
}

void WRIUmfPackSOE::zeroA() {
  std::fill(Ax_.begin(), Ax_.end(), 0.0);
  factored_ = false;
  cursor_ = 0;
}

void WRIUmfPackSOE::zeroB() { B_.Zero(); }

double WRIUmfPackSOE::normRHS() { return B_.Norm(); }

void WRIUmfPackSOE::setX(int loc, double value) {
  if (loc >= 0 && loc < n_) X_(loc) = value;
  else opserr << "WARNING system WRIUmfPack: setX at equation " << loc << " of " << n_ << " (ignored)" << endln;
}

void WRIUmfPackSOE::setX(const Vector& x) {
  if (x.Size() == n_) X_ = x;
  else opserr << "WARNING system WRIUmfPack: setX with " << x.Size() << " values for " << n_ << " equations (ignored)" << endln;
}

// ---- solver ----------------------------------------------------------------------------

WRIUmfPackSolver::WRIUmfPackSolver() : LinearSOESolver(kClassTag) {
  umfpack_di_defaults(control_);
  // as OpenSees' UmfPack (UmfpackGenLinSolver): AMD on A + A', partial pivoting; but no
  // iterative refinement (12 % of the time; updated solutions are checked by their backward error)
  control_[UMFPACK_PIVOT_TOLERANCE] = 1.0;
  control_[UMFPACK_STRATEGY] = UMFPACK_STRATEGY_SYMMETRIC;
  control_[UMFPACK_IRSTEP] = 0;
}

WRIUmfPackSolver::~WRIUmfPackSolver() {
  // WRIUMFPACK_STATS=1: what the system did, printed when OpenSees deletes it (wipe), for
  // tests and timing (a script has no other way to ask a system)
  if (const char* v = std::getenv("WRIUMFPACK_STATS"); v && *v == '1')
    opserr << "system WRIUmfPack: " << static_cast<int>(soe_ ? soe_->rebuilds() : 0) << " structures, " << static_cast<int>(factorizations_)
           << " factorisations, " << static_cast<int>(updates_) << " low-rank updated solves" << endln;
  freeFactors();
  if (symbolic_) umfpack_di_free_symbolic(&symbolic_);
}

void WRIUmfPackSolver::freeFactors() {
  if (numeric_) umfpack_di_free_numeric(&numeric_);
  numeric_ = nullptr;
}

int WRIUmfPackSolver::setSize() {
  freeFactors();
  if (symbolic_) umfpack_di_free_symbolic(&symbolic_);
  symbolic_ = nullptr;
  WRIUmfPackSOE& s = *soe_;
  A0_.clear();
  changed_.clear();
  slot_.assign(s.n_, -1);
  hit_.assign(s.n_, 0);
  pos_.assign(s.n_, -1);
  rowSum_.assign(s.n_, 0.0);
  zCols_ = 0;
  if (s.n_ == 0) return 0;
  Z_.resize(s.n_, 0);  // grown as equations join J (n x 320 doubles would be a lot for a big model)
  y_.resize(s.n_);
  e_.resize(s.n_);
  r_.resize(s.n_);
  double info[UMFPACK_INFO];
  const int status = umfpack_di_symbolic(s.n_, s.n_, s.Ap_.data(), s.Ai_.data(), s.Ax_.data(), &symbolic_, control_, info);
  if (status != UMFPACK_OK) {
    opserr << "WARNING system WRIUmfPack: UMFPACK's symbolic analysis failed (status " << status << ")" << endln;
    return -1;
  }
  return 0;
}

bool WRIUmfPackSolver::factorize() {
  WRIUmfPackSOE& s = *soe_;
  freeFactors();
  double info[UMFPACK_INFO];
  const int status = umfpack_di_numeric(s.Ap_.data(), s.Ai_.data(), s.Ax_.data(), symbolic_, &numeric_, control_, info);
  // UMFPACK_WARNING_singular_matrix still gives a factor, whose solve is not finite: a failure
  if (status != UMFPACK_OK) {
    opserr << "WARNING system WRIUmfPack: the matrix is singular or the factorisation failed (UMFPACK status "
           << status << ")" << endln;
    freeFactors();
    A0_.clear();
    return false;
  }
  A0_ = s.Ax_;
  changed_.clear();
  std::fill(slot_.begin(), slot_.end(), -1);
  zCols_ = 0;
  return true;
}

int WRIUmfPackSolver::solveA0(const double* b, double* x) {
  WRIUmfPackSOE& s = *soe_;
  double info[UMFPACK_INFO];
  // A0's values: UMFPACK's iterative refinement must refine towards the factorised matrix
  return umfpack_di_solve(UMFPACK_A, s.Ap_.data(), s.Ai_.data(), A0_.data(), x, b, numeric_, control_, info);
}

bool WRIUmfPackSolver::findChanges() {
  WRIUmfPackSOE& s = *soe_;
  std::vector<char>& hit = hit_;
  std::fill(hit.begin(), hit.end(), 0);
  int m = 0;
  for (int col = 0; col < s.n_; ++col)
    for (int k = s.Ap_[col]; k < s.Ap_[col + 1]; ++k)
      if (s.Ax_[k] != A0_[k]) {
        for (int e : {col, s.Ai_[k]})
          if (!hit[e]) {
            hit[e] = 1;
            if (++m > kMaxRank) return false;
          }
      }
  changed_.clear();
  for (int e = 0; e < s.n_; ++e)
    if (hit[e]) changed_.push_back(e);
  if (changed_.empty()) return true;
  // Z's columns for equations new to J (one solve each), while they fit
  for (int e : changed_) {
    if (slot_[e] >= 0) continue;
    if (zCols_ == kMaxRank) return false;
    if (zCols_ == Z_.cols()) Z_.conservativeResize(Eigen::NoChange, std::min<int>(kMaxRank, std::max<int>(32, 2 * zCols_)));
    e_.setZero();
    e_(e) = 1.0;
    if (solveA0(e_.data(), Z_.col(zCols_).data()) != UMFPACK_OK) return false;
    slot_[e] = zCols_++;
  }
  // |A|∞ for the updates' backward error, once per assembled matrix
  std::fill(rowSum_.begin(), rowSum_.end(), 0.0);
  for (int k = 0; k < static_cast<int>(s.Ai_.size()); ++k) rowSum_[s.Ai_[k]] += std::abs(s.Ax_[k]);
  normA_ = *std::max_element(rowSum_.begin(), rowSum_.end());
  // D = (A - A0)_JJ and M = I + D Z_JJ, factorised once per assembled matrix
  std::vector<int>& pos = pos_;
  for (int a = 0; a < m; ++a) pos[changed_[a]] = a;
  D_.setZero(m, m);
  for (int b = 0; b < m; ++b) {
    const int col = changed_[b];
    for (int k = s.Ap_[col]; k < s.Ap_[col + 1]; ++k)
      if (s.Ax_[k] != A0_[k]) D_(pos[s.Ai_[k]], b) = s.Ax_[k] - A0_[k];
  }
  Eigen::MatrixXd& ZJJ = ZJJ_;
  ZJJ.resize(m, m);
  for (int b = 0; b < m; ++b)
    for (int a = 0; a < m; ++a) ZJJ(a, b) = Z_(changed_[a], slot_[changed_[b]]);
  M_ = Eigen::MatrixXd::Identity(m, m) + D_ * ZJJ;
  lu_.compute(M_);
  for (int a = 0; a < m; ++a) pos[changed_[a]] = -1;
  return true;
}

bool WRIUmfPackSolver::updatedSolve() {
  WRIUmfPackSOE& s = *soe_;
  const int n = s.n_, m = static_cast<int>(changed_.size());
  const double* b = &s.B_(0);
  double* x = &s.X_(0);
  if (solveA0(b, y_.data()) != UMFPACK_OK) return false;
  Eigen::VectorXd& yJ = yJ_;
  yJ.resize(m);
  for (int a = 0; a < m; ++a) yJ(a) = y_(changed_[a]);
  w_ = lu_.solve(D_ * yJ);
  const Eigen::VectorXd& w = w_;
  for (int i = 0; i < n; ++i) x[i] = y_(i);
  for (int a = 0; a < m; ++a) {
    const double* z = Z_.col(slot_[changed_[a]]).data();
    for (int i = 0; i < n; ++i) x[i] -= z[i] * w(a);
  }
  // The update is only as good as M's conditioning: accept it by its backward error, which
  // a direct LU keeps near round-off.
  double normX = 0.0, normB = 0.0, normR = 0.0;
  for (int i = 0; i < n; ++i) {
    r_(i) = b[i];
    normX = std::max(normX, std::abs(x[i]));
    normB = std::max(normB, std::abs(b[i]));
  }
  for (int col = 0; col < n; ++col)
    for (int k = s.Ap_[col]; k < s.Ap_[col + 1]; ++k) r_(s.Ai_[k]) -= s.Ax_[k] * x[col];
  for (int i = 0; i < n; ++i) normR = std::max(normR, std::abs(r_(i)));
  if (!std::isfinite(normR)) return false;
  return normR <= kBackwardError * (normA_ * normX + normB);
}

int WRIUmfPackSolver::solve() {
  WRIUmfPackSOE& s = *soe_;
  if (s.n_ == 0) return 0;
  if (!symbolic_) {
    opserr << "WARNING system WRIUmfPack: solve before the system was sized" << endln;
    return -1;
  }
  if (!s.factored_) {
    // a new matrix: refactorise unless A - A0 is confined to a few equations
    if (!numeric_ || A0_.empty() || !findChanges()) {
      if (!factorize()) return -1;
      ++factorizations_;
    }
    s.factored_ = true;
  }
  if (!changed_.empty()) {
    if (updatedSolve()) {
      ++updates_;
      return 0;
    }
    if (!factorize()) return -1;
    ++factorizations_;
  }
  if (solveA0(&s.B_(0), &s.X_(0)) != UMFPACK_OK) {
    opserr << "WARNING system WRIUmfPack: UMFPACK's solve failed" << endln;
    return -1;
  }
  return 0;
}

}  // namespace wrisees

// `system WRIUmfPack` (no options): OpenSees loads WRIUmfPack.so and calls this.
extern "C" __attribute__((visibility("default"))) void* OPS_WRIUmfPack() {
  if (OPS_GetNumRemainingInputArgs() > 0) {
    const char* w = OPS_GetString();
    opserr << "WARNING system WRIUmfPack: unexpected option '" << (w ? w : "") << "' (it takes none)" << endln;
    return nullptr;
  }
  auto* solver = new wrisees::WRIUmfPackSolver();
  return new wrisees::WRIUmfPackSOE(*solver);
}
