#include "wrisees/LowRankSolve.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <iterator>

#include "wrisees/DofMap.h"
#include "wrisees/Domain.h"
#include "wrisees/Element.h"
#include "wrisees/Node.h"

namespace wrisees {

void LowRankSolve::build(Domain& d, const DofMap& map, const Assembler& all, const std::string& solverName) {
  neq_ = map.numEquations();
  nonlinear_.clear();
  alwaysActive_.clear();
  maxM_ = 0;
  linearElements_.clear();
  std::size_t ordinal = 0;  // the element's place in the domain, as the assembler counts
  for (auto& [tag, e] : d.elements()) {
    const std::size_t k = ordinal++;
    if (e->isLinear()) {
      linearElements_.push_back(e.get());
      continue;
    }
    NonlinearElement ne{e.get(), {}, all.segmentSize(k, 0)};
    int segMax = 0;
    std::vector<int> common;  // equations of every segment so far
    for (int seg = 0; seg < e->numSegments(); ++seg) {
      const std::vector<Term>& terms = all.segmentTerms(k, seg);
      ne.segments.push_back(&terms);
      std::vector<int> eqs;
      for (const Term& t : terms) eqs.push_back(t.eq);
      std::sort(eqs.begin(), eqs.end());
      eqs.erase(std::unique(eqs.begin(), eqs.end()), eqs.end());
      segMax = std::max(segMax, static_cast<int>(eqs.size()));
      if (seg == 0) common = eqs;
      else {
        std::vector<int> both;
        std::set_intersection(common.begin(), common.end(), eqs.begin(), eqs.end(),
                              std::back_inserter(both));
        common.swap(both);
      }
    }
    alwaysActive_.insert(alwaysActive_.end(), common.begin(), common.end());
    maxM_ += segMax;
    nonlinear_.push_back(std::move(ne));
  }
  std::sort(alwaysActive_.begin(), alwaysActive_.end());
  alwaysActive_.erase(std::unique(alwaysActive_.begin(), alwaysActive_.end()), alwaysActive_.end());
  applicable_ = !nonlinear_.empty() && maxM_ > 0 && maxM_ <= kMaxEquations && 2 * maxM_ <= neq_;
  general_.reset();
  spd_.reset();
  linSolver_ = nullptr;
  generalAnalyzed_ = spdAnalyzed_ = false;
  linValid_ = linFailed_ = false;
  stats_ = LowRankStats{};
  if (!applicable_) return;

  linear_.build(d, map, AssemblyPart::LinearOnly);
  general_ = makeLinearSolver(solverName);
  if (!general_->requiresSymmetric()) spd_ = makeLinearSolver("SparseSPD");
  int maxSize = 0;
  for (const NonlinearElement& ne : nonlinear_) maxSize = std::max(maxSize, ne.size);
  elem_.resize(maxSize * maxSize, 1);
  J_.assign(maxM_, -1);
  pos_.assign(neq_, -1);
  m_ = 0;
  B_.resize(maxM_, maxM_);
  G_.resize(maxM_, maxM_);
  cap_.resize(maxM_, maxM_);
  yJ_.resize(maxM_);
  t_.resize(maxM_);
  s_.resize(maxM_);
  bx_.resize(maxM_);
  nzStart_.assign(maxM_ + 1, 0);
  nzRow_.assign(static_cast<std::size_t>(maxM_) * maxM_, 0);
  nzVal_.assign(static_cast<std::size_t>(maxM_) * maxM_, 0.0);
  shiftPos_.reserve(alwaysActive_.size());
  work_.resize(neq_, maxM_);
  // Room for the active set and the previous one (the next rail nodes are a few columns each).
  const int capacity = std::min(neq_, std::max(2 * maxM_, 64));
  Z_.resize(neq_, capacity);
  slotEq_.assign(capacity, -1);
  lastUse_.assign(capacity, -1);
  eqSlot_.assign(neq_, -1);
  missing_.reserve(maxM_);
}

void LowRankSolve::invalidate() {
  linValid_ = linFailed_ = false;
  clearColumns();
}

void LowRankSolve::clearColumns() {
  std::fill(slotEq_.begin(), slotEq_.end(), -1);
  std::fill(eqSlot_.begin(), eqSlot_.end(), -1);
}

bool LowRankSolve::factorWith(LinearSolver& solver, bool& analyzed, const Eigen::SparseMatrix<double>& A) {
  if (!analyzed) {
    solver.analyzePattern(A);
    analyzed = true;
  }
  // A numerically singular linear part (UMFPACK factorises an exactly singular one with round-off
  // pivots) would make Z huge and the update cancel: treat it as singular.
  if (!solver.factorize(A) || !(solver.rcondEstimate() > kMinLinearRcond)) return false;
  // An ill-conditioned linear part would make the update lose digits the full factorisation
  // keeps: leave such a model to the full path (which checks its own conditioning).
  lastCondition_ = stats_.linearCondition = solver.conditionEstimate(A);
  if (!(lastCondition_ < kMaxLinearCondition)) return false;
  linSolver_ = &solver;
  return true;
}

bool LowRankSolve::factorAny(const Eigen::SparseMatrix<double>& A) {
  if (general_->requiresSymmetric())
    return linear_.isSymmetric() && factorWith(*general_, generalAnalyzed_, A);
  if (linear_.isSymmetric() && factorWith(*spd_, spdAnalyzed_, A)) return true;
  return factorWith(*general_, generalAnalyzed_, A);
}

bool LowRankSolve::factorLinear(double c1, double c2, double c3) {
  if (linValid_ && c1 == lc1_ && c2 == lc2_ && c3 == lc3_) return true;
  if (linFailed_ && c1 == lc1_ && c2 == lc2_ && c3 == lc3_) return false;
  linValid_ = false;
  linFailed_ = true;
  shift_ = 0.0;
  lc1_ = c1;
  lc2_ = c2;
  lc3_ = c3;
  clearColumns();
  // Linear elements have equal current and initial tangents.
  linear_.assembleMatrix(c1, c2, c3, TangentKind::Current);
  const auto& A = linear_.matrix();
  if (!factorAny(A)) {
    if (alwaysActive_.empty()) return false;
    // Singular linear part: shift the always-active equations by δ, the median diagonal
    // magnitude of A_lin (a scale of the model's own stiffness, so I + B G stays well scaled).
    auto& Am = linear_.matrix();
    std::vector<double> diag;
    diag.reserve(neq_);
    for (int j = 0; j < neq_; ++j)
      if (const double d = std::abs(Am.coeff(j, j)); d > 0.0) diag.push_back(d);
    if (diag.empty()) return false;
    std::nth_element(diag.begin(), diag.begin() + diag.size() / 2, diag.end());
    shift_ = diag[diag.size() / 2];
    for (int eq : alwaysActive_) Am.coeffRef(eq, eq) += shift_;
    if (!factorAny(Am)) {
      shift_ = 0.0;
      return false;
    }
    ++stats_.shiftedFactorizations;
  }
  ++stats_.linearFactorizations;
  linValid_ = true;
  linFailed_ = false;
  return true;
}

void LowRankSolve::ensureColumns() {
  ++clock_;
  missing_.clear();
  for (int a = 0; a < m_; ++a) {
    const int eq = J_[a];
    if (eqSlot_[eq] >= 0) lastUse_[eqSlot_[eq]] = clock_;
    else missing_.push_back(eq);
  }
  if (missing_.empty()) return;
  const int k = static_cast<int>(missing_.size());
  auto rhs = work_.leftCols(k);
  rhs.setZero();
  for (int c = 0; c < k; ++c) rhs(missing_[c], c) = 1.0;
  linSolver_->solveInPlace(rhs);
  stats_.columnSolves += k;
  for (int c = 0; c < k; ++c) {
    // A free slot, else the least recently used one outside the current J (there is one:
    // the capacity is at least the largest m).
    int slot = -1;
    for (int q = 0; q < static_cast<int>(slotEq_.size()); ++q) {
      if (slotEq_[q] < 0) {
        slot = q;
        break;
      }
      if (lastUse_[q] < clock_ && (slot < 0 || lastUse_[q] < lastUse_[slot])) slot = q;
    }
    if (slotEq_[slot] >= 0) eqSlot_[slotEq_[slot]] = -1;
    slotEq_[slot] = missing_[c];
    eqSlot_[missing_[c]] = slot;
    lastUse_[slot] = clock_;
    Z_.col(slot) = rhs.col(c);
  }
}

bool LowRankSolve::formAndFactor(double c1, double c2, double c3, TangentKind kind) {
  if (!applicable_ || !factorLinear(c1, c2, c3)) return false;

  for (int a = 0; a < m_; ++a) pos_[J_[a]] = -1;
  m_ = 0;
  for (const NonlinearElement& ne : nonlinear_) {
    for (const Term& t : ne.active()) {
      const int eq = t.eq;
      if (pos_[eq] < 0) {
        pos_[eq] = m_;
        J_[m_++] = eq;
      }
    }
  }
  auto B = B_.topLeftCorner(m_, m_);
  B.setZero();
  for (const NonlinearElement& ne : nonlinear_) {
    Eigen::Map<Eigen::MatrixXd> W(elem_.data(), ne.size, ne.size);
    formElementMatrix(*ne.element, c1, c2, c3, kind, W);
    const std::vector<Term>& terms = ne.active();
    for (const Term& a : terms)
      for (const Term& b : terms) B(pos_[a.eq], pos_[b.eq]) += a.c * b.c * W(a.local, b.local);
  }
  shiftPos_.clear();
  if (shift_ != 0.0)
    for (int eq : alwaysActive_) {
      B(pos_[eq], pos_[eq]) -= shift_;
      shiftPos_.push_back(pos_[eq]);
    }
  stats_.activeEquations = m_;
  if (general_->requiresSymmetric()) {
    const double scale = B.cwiseAbs().maxCoeff();
    if ((B - B.transpose()).cwiseAbs().maxCoeff() > 1e-10 * scale) return false;
  }
  ensureColumns();
  auto G = G_.topLeftCorner(m_, m_);
  for (int b = 0; b < m_; ++b) {
    const int slot = eqSlot_[J_[b]];
    for (int a = 0; a < m_; ++a) G(a, b) = Z_(J_[a], slot);
  }
  auto cap = cap_.topLeftCorner(m_, m_);
  // B is a sum of 18×18 element blocks: multiply by its nonzeros only, O(nnz(B)·m) instead of
  // O(m³), so the formation grows with the number of wheels, not with its cube.
  nzStart_[0] = 0;
  int nnz = 0;
  for (int b = 0; b < m_; ++b) {
    for (int a = 0; a < m_; ++a)
      if (const double v = B(a, b); v != 0.0) {
        nzRow_[nnz] = a;
        nzVal_[nnz++] = v;
      }
    nzStart_[b + 1] = nnz;
  }
  cap.setIdentity();
  for (int c = 0; c < m_; ++c) {
    double* capc = &cap(0, c);
    for (int b = 0; b < m_; ++b) {
      const double g = G(b, c);
      if (g == 0.0) continue;
      for (int k = nzStart_[b]; k < nzStart_[b + 1]; ++k) capc[nzRow_[k]] += nzVal_[k] * g;
    }
  }
  lu_.compute(cap);
  if (!(lu_.rcond() > 10 * std::numeric_limits<double>::epsilon())) return false;
  ++stats_.formations;
  return true;
}

void LowRankSolve::solve(const Eigen::VectorXd& r, Eigen::VectorXd& x) {
  linSolver_->solve(r, x);
  auto yJ = yJ_.head(m_);
  for (int a = 0; a < m_; ++a) yJ[a] = x[J_[a]];
  auto t = t_.head(m_);
  t.noalias() = B_.topLeftCorner(m_, m_) * yJ;
  auto s = s_.head(m_);
  s = lu_.solve(t);
  for (int a = 0; a < m_; ++a) x.noalias() -= s[a] * Z_.col(eqSlot_[J_[a]]);
  // x_J = y_J − G s, kept for addBlockProduct.
  auto bx = bx_.head(m_);
  yJ.noalias() -= G_.topLeftCorner(m_, m_) * s;
  bx.noalias() = B_.topLeftCorner(m_, m_) * yJ;
  for (int a : shiftPos_) bx[a] += shift_ * yJ[a];
}

void LowRankSolve::solveOnActiveSet(const Eigen::VectorXd& r, Eigen::VectorXd& x) {
  // y = Z r_J, y_J = G r_J; x = Z (r_J − s) with (I + B G) s = B y_J.
  auto rJ = yJ_.head(m_);  // reused: r_J, then r_J − s, then x_J
  for (int a = 0; a < m_; ++a) rJ[a] = r[J_[a]];
  auto G = G_.topLeftCorner(m_, m_);
  auto B = B_.topLeftCorner(m_, m_);
  auto t = t_.head(m_);
  auto s = s_.head(m_);
  s.noalias() = G * rJ;
  t.noalias() = B * s;
  s = lu_.solve(t);
  rJ -= s;
  x.setZero();
  for (int a = 0; a < m_; ++a) x.noalias() += rJ[a] * Z_.col(eqSlot_[J_[a]]);
  auto bx = bx_.head(m_);
  s.noalias() = G * rJ;  // x_J
  bx.noalias() = B * s;
  for (int a : shiftPos_) bx[a] += shift_ * s[a];
}

void LowRankSolve::addBlockProduct(Eigen::VectorXd& R, std::vector<int>& support) const {
  for (int a = 0; a < m_; ++a) R[J_[a]] += bx_[a];
  support.insert(support.end(), J_.begin(), J_.begin() + m_);
}

void LowRankSolve::addNonlinearResidual(bool dynamic, Eigen::VectorXd& rnl, std::vector<int>& support) const {
  for (const NonlinearElement& ne : nonlinear_) {
    VecRef f = dynamic ? ne.element->resistingForceIncInertia() : ne.element->resistingForce();
    for (const Term& term : ne.active()) {
      rnl[term.eq] -= term.c * f[term.local];
      support.push_back(term.eq);
    }
  }
}

void LowRankSolve::updateNonlinearElements() const {
  for (const NonlinearElement& ne : nonlinear_) ne.element->update();
}

void LowRankSolve::updateLinearElements() const {
  for (Element* e : linearElements_) e->update();
}

}  // namespace wrisees
