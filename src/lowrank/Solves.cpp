// LowRankSystem, the solves: x = A^-1 r through the Woodbury identity, on the whole state or on
// the active set only (docs/fe-core.md §5b, §5d).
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

void LowRankSystem::solve(const Eigen::VectorXd& r, Eigen::VectorXd& x) {
  factor_.solver().solve(r, x);
  auto yJ = yJ_.head(m_);
  for (int a = 0; a < m_; ++a) yJ[a] = x[J_[a]];
  auto w = w_.head(m_);
  tree_.solve(yJ, w);
  if (m_ > kColumnsPerSolve) {
    // x = A_lin⁻¹ (r − E_J w): one more solve instead of reading m columns of n.
    combination_ = r;
    for (int a = 0; a < m_; ++a) combination_[J_[a]] -= w[a];
    factor_.solver().solve(combination_, x);
    ++stats_.combinationSolves;
  } else {
    for (int a = 0; a < m_; ++a)
      if (w[a] != 0.0) x.noalias() -= w[a] * columns_.column(columns_.slotOf(J_[a]));
  }
  // x_J = y_J − G w, kept for addBlockProduct.
  auto xJ = xJ_.head(m_);
  xJ = yJ;
  gProduct(w, xJ, true);
  blockProduct(xJ);
}

void LowRankSystem::solveOnActiveSet(const Eigen::VectorXd& r, Eigen::VectorXd& x) {
  // y = Z r_J, y_J = G r_J; x = Z (r_J − w) with w = Ũ (I + Ṽᵀ G Ũ)⁻¹ Ṽᵀ y_J.
  auto rJ = yJ_.head(m_);
  for (int a = 0; a < m_; ++a) rJ[a] = r[J_[a]];
  auto xJ = xJ_.head(m_);
  gProduct(rJ, xJ, false);  // y_J
  auto w = w_.head(m_);
  tree_.solve(xJ, w);
  rJ -= w;
  x.setZero();
  for (int a = 0; a < m_; ++a) x.noalias() += rJ[a] * columns_.column(columns_.slotOf(J_[a]));
  gProduct(rJ, xJ, false);  // x_J
  blockProduct(xJ);
}

bool LowRankSystem::solveOnActiveSetImplicit(const Eigen::VectorXd& r) {
  // As solveOnActiveSet, without forming x = Z (r_J − w).
  auto rJ = yJ_.head(m_);
  for (int a = 0; a < m_; ++a) rJ[a] = r[J_[a]];
  auto xJ = xJ_.head(m_);
  gProduct(rJ, xJ, false);
  auto w = w_.head(m_);
  tree_.solve(xJ, w);
  rJ -= w;
  lastM_ = m_;
  bool finite = true;
  for (int a = 0; a < m_; ++a) {
    lastQ_[a] = rJ[a];
    lastSlot_[a] = columns_.slotOf(J_[a]);
    finite = finite && std::isfinite(rJ[a]);
  }
  gProduct(rJ, xJ, false);
  lastXJ_.head(m_) = xJ;
  lastGeneration_ = jGeneration_;
  blockProduct(xJ);
  return finite && xJ.allFinite();
}

void LowRankSystem::expandLast(Eigen::VectorXd& x) const {
  x.setZero(neq_);
  for (int a = 0; a < lastM_; ++a)
    if (lastQ_[a] != 0.0) x.noalias() += lastQ_[a] * columns_.column(lastSlot_[a]);
}

void LowRankSystem::blockProduct(const Eigen::Ref<const Eigen::VectorXd>& xJ) {
  auto bx = bx_.head(m_);
  bx.setZero();
  factors_.addProduct(xJ, bx);
  // B_true = B + δ on the shifted equations.
  for (int a : shiftPos_) bx[a] += shift_ * xJ[a];
}

}  // namespace wrisees
