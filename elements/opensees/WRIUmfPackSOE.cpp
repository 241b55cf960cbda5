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
  return getSolver()->setSize();
}

int WRIUmfPackSOE::find(int row, int col) const {
  const int* first = Ai_.data() + Ap_[col];
  const int* last = Ai_.data() + Ap_[col + 1];
  const int* k = std::lower_bound(first, last, row);
  return (k != last && *k == row) ? static_cast<int>(k - Ai_.data()) : -1;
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
      const int k = find(row, col);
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
}

void WRIUmfPackSOE::zeroB() { B_.Zero(); }

double WRIUmfPackSOE::normRHS() { return B_.Norm(); }

void WRIUmfPackSOE::setX(int loc, double value) {
  if (loc >= 0 && loc < n_) X_(loc) = value;
}

void WRIUmfPackSOE::setX(const Vector& x) {
  if (x.Size() == n_) X_ = x;
}

// ---- solver ----------------------------------------------------------------------------

WRIUmfPackSolver::WRIUmfPackSolver() : LinearSOESolver(kClassTag) {
  umfpack_di_defaults(control_);
  // as OpenSees' UmfPack (UmfpackGenLinSolver): AMD on A + A', partial pivoting
  control_[UMFPACK_PIVOT_TOLERANCE] = 1.0;
  control_[UMFPACK_STRATEGY] = UMFPACK_STRATEGY_SYMMETRIC;
}

WRIUmfPackSolver::~WRIUmfPackSolver() {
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
  if (s.n_ == 0) return 0;
  double info[UMFPACK_INFO];
  const int status = umfpack_di_symbolic(s.n_, s.n_, s.Ap_.data(), s.Ai_.data(), s.Ax_.data(), &symbolic_, control_, info);
  if (status != UMFPACK_OK) {
    opserr << "WARNING system WRIUmfPack: UMFPACK's symbolic analysis failed (status " << status << ")" << endln;
    return -1;
  }
  return 0;
}

int WRIUmfPackSolver::solve() {
  WRIUmfPackSOE& s = *soe_;
  if (s.n_ == 0) return 0;
  if (!symbolic_) {
    opserr << "WARNING system WRIUmfPack: solve before the system was sized" << endln;
    return -1;
  }
  double info[UMFPACK_INFO];
  if (!s.factored_) {
    freeFactors();
    const int status = umfpack_di_numeric(s.Ap_.data(), s.Ai_.data(), s.Ax_.data(), symbolic_, &numeric_, control_, info);
    // UMFPACK_WARNING_singular_matrix still gives a factor, whose solve is not finite: a failure
    if (status != UMFPACK_OK) {
      opserr << "WARNING system WRIUmfPack: the matrix is singular or the factorisation failed (UMFPACK status "
             << status << ")" << endln;
      freeFactors();
      return -1;
    }
    s.factored_ = true;
  }
  const int status = umfpack_di_solve(UMFPACK_A, s.Ap_.data(), s.Ai_.data(), s.Ax_.data(), &s.X_(0), &s.B_(0),
                                      numeric_, control_, info);
  if (status != UMFPACK_OK) {
    opserr << "WARNING system WRIUmfPack: UMFPACK's solve failed (status " << status << ")" << endln;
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
