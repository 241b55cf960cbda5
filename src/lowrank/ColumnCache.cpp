// ColumnCache: which equations have a column of A_lin⁻¹, and which slot a new one takes.
#include "wrisees/lowrank/ColumnCache.h"

#include <algorithm>

namespace wrisees {

void ColumnCache::resize(int neq, int capacity, int maxMissing) {
  Z_.resize(neq, capacity);
  slotEq_.assign(capacity, -1);
  lastUse_.assign(capacity, -1);
  eqSlot_.assign(neq, -1);
  missing_.reserve(maxMissing);
}

void ColumnCache::clear() {
  std::fill(slotEq_.begin(), slotEq_.end(), -1);
  std::fill(eqSlot_.begin(), eqSlot_.end(), -1);
}

long ColumnCache::ensure(const int* eqs, int n, const std::vector<int>& extra, LinearSolver& solver,
                         Eigen::MatrixXd& work, const std::function<void(int)>& beforeReuse) {
  ++clock_;
  missing_.clear();
  for (int a = 0; a < n; ++a) {
    const int eq = eqs[a];
    if (eqSlot_[eq] >= 0) lastUse_[eqSlot_[eq]] = clock_;
    else missing_.push_back(eq);
  }
  // An extra equation (a separator's, §5f) may also be in eqs or appear twice.
  for (int eq : extra) {
    if (eqSlot_[eq] >= 0) lastUse_[eqSlot_[eq]] = clock_;
    else if (std::find(missing_.begin(), missing_.end(), eq) == missing_.end()) missing_.push_back(eq);
  }
  const int total = static_cast<int>(missing_.size());
  long solved = 0;
  for (int first = 0; first < total; first += static_cast<int>(work.cols())) {
    const int k = std::min(total - first, static_cast<int>(work.cols()));
    auto rhs = work.leftCols(k);
    rhs.setZero();
    for (int c = 0; c < k; ++c) rhs(missing_[first + c], c) = 1.0;
    solver.solveInPlaceOnTeam(rhs);
    solved += k;
    for (int c = 0; c < k; ++c) {
      // A free slot, else the least recently used one outside this call's equations (there is
      // one: the capacity exceeds them).
      int slot = -1;
      for (int q = 0; q < static_cast<int>(slotEq_.size()); ++q) {
        if (slotEq_[q] < 0) {
          slot = q;
          break;
        }
        if (lastUse_[q] < clock_ && (slot < 0 || lastUse_[q] < lastUse_[slot])) slot = q;
      }
      beforeReuse(slot);
      if (slotEq_[slot] >= 0) eqSlot_[slotEq_[slot]] = -1;
      const int eq = missing_[first + c];
      slotEq_[slot] = eq;
      eqSlot_[eq] = slot;
      lastUse_[slot] = clock_;
      Z_.col(slot) = rhs.col(c);
    }
  }
  return solved;
}

}  // namespace wrisees
