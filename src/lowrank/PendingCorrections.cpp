// PendingCorrections: condensed corrections kept on the columns, read on J, added at the end
// (docs/fe-core.md §5d).
#include "wrisees/lowrank/PendingCorrections.h"

namespace wrisees {

void PendingCorrections::resize(int neq, int capacity, int maxM, int columnsPerSolve) {
  columnsPerSolve_ = columnsPerSolve;
  coef_.assign(capacity, 0.0);
  listed_.assign(capacity, 0);
  x_.resize(neq);
  solved_.resize(neq);
  slots_.clear();
  slots_.reserve(capacity);
  onJ_.setZero(maxM);
  onJValid_ = true;
}

void PendingCorrections::add(const std::vector<double>& q, const std::vector<int>& slot, int n, double cv,
                             double ca, const Eigen::Ref<const Eigen::VectorXd>& xJ, bool sameJ) {
  // One (cv, ca) for all pending columns: a change (a new step's Δt) adds the old ones first.
  if (!slots_.empty() && (cv != cv_ || ca != ca_)) flush();
  cv_ = cv;
  ca_ = ca;
  for (int a = 0; a < n; ++a) {
    const int s = slot[a];
    if (q[a] == 0.0) continue;
    if (!listed_[s]) {
      listed_[s] = 1;
      slots_.push_back(s);
    }
    coef_[s] += q[a];
  }
  // Z q on J is the x_J the solve formed (docs/fe-core.md §5d), while J is the same.
  if (onJValid_ && sameJ) onJ_.head(xJ.size()) += xJ;
  else onJValid_ = false;
}

double PendingCorrections::fromColumns(int eq) const {
  double v = 0.0;
  for (int s : slots_) v += coef_[s] * columns_.at(eq, s);
  return v;
}

void PendingCorrections::activeSetChanged(const std::vector<int>& changed, const std::vector<int>& J) {
  if (onJValid_ && !slots_.empty())
    for (int a : changed) onJ_[a] = fromColumns(J[a]);
}

void PendingCorrections::flush() {
  if (slots_.empty()) return;
  // x = Σ c_s Z(:, s) first, then U, V, A: the columns are read once (at 28 spans they are
  // 8 MB, far from the caches), not once per vector. Beyond columnsPerSolve_ columns,
  // x = A_lin⁻¹ Σ c_s e_{eq(s)} by one solve costs less than reading them.
  Eigen::VectorXd& x = x_;
  x.setZero();
  const bool bySolve = static_cast<int>(slots_.size()) > columnsPerSolve_;
  for (int s : slots_) {
    const double c = coef_[s];
    coef_[s] = 0.0;
    listed_[s] = 0;
    if (c == 0.0) continue;
    if (bySolve) x[columns_.equationOf(s)] += c;
    else x.noalias() += c * columns_.column(s);
  }
  if (bySolve) {
    factor_.solver().solve(x_, solved_);
    ++combinationSolves_;
  }
  const Eigen::VectorXd& inc = bySolve ? solved_ : x;
  *U_ += inc;
  if (cv_ != 0.0 && V_) V_->noalias() += cv_ * inc;
  if (ca_ != 0.0 && A_) A_->noalias() += ca_ * inc;
  slots_.clear();
  resetOnJ();
}

void PendingCorrections::discard() {
  for (int s : slots_) {
    coef_[s] = 0.0;
    listed_[s] = 0;
  }
  slots_.clear();
  resetOnJ();
}

void PendingCorrections::resetOnJ() {
  onJ_.setZero();
  onJValid_ = true;
}

}  // namespace wrisees
