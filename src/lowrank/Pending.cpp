// LowRankSystem, the corrections left on the active set (condensed iterations) and the
// nonlinear elements' residual part (docs/fe-core.md §5d, §5e).
#include "wrisees/LowRankSystem.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <iterator>

#include "wrisees/DofMap.h"
#include "wrisees/Domain.h"
#include "wrisees/Element.h"
#include "wrisees/Node.h"

namespace wrisees {

void LowRankSystem::addLastToPending(double cv, double ca) {
  // One (cv, ca) for all pending columns: a change (a new step's Δt) adds the old ones first.
  if (!pendSlots_.empty() && (cv != pendCv_ || ca != pendCa_)) flushPending();
  pendCv_ = cv;
  pendCa_ = ca;
  for (int a = 0; a < lastM_; ++a) {
    const int slot = lastSlot_[a];
    if (lastQ_[a] == 0.0) continue;
    if (!pendListed_[slot]) {
      pendListed_[slot] = 1;
      pendSlots_.push_back(slot);
    }
    pendCoef_[slot] += lastQ_[a];
  }
  // Z q on J is the x_J the solve formed (docs/fe-core.md §5d), while J is the same.
  if (pendJValid_ && lastGeneration_ == jGeneration_ && lastM_ == m_) pendJ_.head(m_) += lastXJ_.head(m_);
  else pendJValid_ = false;
}

double LowRankSystem::pendingAt(int eq) const {
  if (pendJValid_)
    if (const int p = pos_[eq]; p >= 0) return pendJ_[p];
  return pendingFromColumns(eq);
}

double LowRankSystem::pendingFromColumns(int eq) const {
  double v = 0.0;
  for (int slot : pendSlots_) v += pendCoef_[slot] * columns_.at(eq, slot);
  return v;
}

void LowRankSystem::flushPending() {
  if (pendSlots_.empty()) return;
  // x = Σ c_s Z(:, s) first, then U, V, A: the columns are read once (at 28 spans they are
  // 8 MB, far from the caches), not once per vector.
  // Beyond kColumnsPerSolve columns, x = A_lin⁻¹ Σ c_s e_{eq(s)} by one solve costs less than
  // reading them.
  Eigen::VectorXd& x = pendX_;
  x.setZero();
  const bool bySolve = static_cast<int>(pendSlots_.size()) > kColumnsPerSolve;
  for (int slot : pendSlots_) {
    const double c = pendCoef_[slot];
    pendCoef_[slot] = 0.0;
    pendListed_[slot] = 0;
    if (c == 0.0) continue;
    if (bySolve) x[columns_.equationOf(slot)] += c;
    else x.noalias() += c * columns_.column(slot);
  }
  if (bySolve) {
    factor_.solver().solve(pendX_, pendSolved_);
    ++stats_.combinationSolves;
  }
  const Eigen::VectorXd& inc = bySolve ? pendSolved_ : x;
  *stU_ += inc;
  if (pendCv_ != 0.0 && stV_) stV_->noalias() += pendCv_ * inc;
  if (pendCa_ != 0.0 && stA_) stA_->noalias() += pendCa_ * inc;
  pendSlots_.clear();
  resetPendingOnJ();
}

void LowRankSystem::discardPending() {
  for (int slot : pendSlots_) {
    pendCoef_[slot] = 0.0;
    pendListed_[slot] = 0;
  }
  pendSlots_.clear();
  resetPendingOnJ();
}

void LowRankSystem::resetPendingOnJ() {
  pendJ_.setZero();
  pendJValid_ = true;
}

void LowRankSystem::addBlockProduct(Eigen::VectorXd& R, std::vector<int>& support) const {
  for (int a = 0; a < m_; ++a) R[J_[a]] += bx_[a];
  support.insert(support.end(), J_.begin(), J_.begin() + m_);
}

void LowRankSystem::addNonlinearResidual(bool dynamic, Eigen::VectorXd& rnl, std::vector<int>& support) const {
  const std::size_t first = support.size();
  for (const NonlinearElement& ne : nonlinear_) {
    VecRef f = dynamic ? ne.element->resistingForceIncInertia() : ne.element->resistingForce();
    for (const Term& term : ne.active()) {
      rnl[term.eq] -= term.c * f[term.local];
      // Each equation once: a DOF constrained with an arm (rigidLink beam) has terms on several
      // equations, and elements share nodes, so an equation recurs; the callers add rnl[eq] to
      // R once per entry of the support.
      if (!inSupport_[term.eq]) {
        inSupport_[term.eq] = 1;
        support.push_back(term.eq);
      }
    }
  }
  for (std::size_t i = first; i < support.size(); ++i) inSupport_[support[i]] = 0;
}

void LowRankSystem::updateNonlinearElements() const {
  for (const NonlinearElement& ne : nonlinear_) ne.element->update();
}

void LowRankSystem::updateLinearElements() const {
  for (Element* e : linearElements_) e->update();
}

}  // namespace wrisees
