// The corrections of condensed iterations, kept as coefficients of cached columns until the
// state is read (docs/fe-core.md §5d): U += Σ c_s Z(:, s), and V, A by one (cv, ca).
#pragma once
#include <Eigen/Dense>
#include <vector>

#include "wrisees/lowrank/ColumnCache.h"
#include "wrisees/lowrank/LinearPartFactor.h"

namespace wrisees {

class PendingCorrections {
 public:
  /// The columns the coefficients multiply, the factor a large combination is solved with, and
  /// the counter of such solves; all outlive this object.
  PendingCorrections(const ColumnCache& columns, LinearPartFactor& factor, long& combinationSolves)
      : columns_(columns), factor_(factor), combinationSolves_(combinationSolves) {}
  /// Room for `capacity` column slots, n equations and active sets of up to maxM equations;
  /// beyond columnsPerSolve columns a flush forms its sum by one solve instead of reading them.
  void resize(int neq, int capacity, int maxM, int columnsPerSolve);
  /// Where they go: the analysis' equation vectors (V, A may be null).
  void attachState(Eigen::VectorXd* U, Eigen::VectorXd* V, Eigen::VectorXd* A) {
    U_ = U;
    V_ = V;
    A_ = A;
  }
  bool empty() const { return slots_.empty(); }
  /// A pending coefficient multiplies the column in this slot (flush before it is reused).
  bool listed(int slot) const { return listed_[slot] != 0; }
  double cv() const { return cv_; }
  double ca() const { return ca_; }

  /// Add Σ_a q[a] Z(:, slot[a]), a < n, with rates (cv, ca); other rates than those pending
  /// flush the pending ones first. xJ: the sum on the current active set when `sameJ` (the
  /// active set of the solve is still the current one), so that at() need not read columns.
  void add(const std::vector<double>& q, const std::vector<int>& slot, int n, double cv, double ca,
           const Eigen::Ref<const Eigen::VectorXd>& xJ, bool sameJ);
  /// The pending part of U at eq; p: eq's position in the active set, or -1.
  double at(int eq, int p) const {
    if (onJValid_ && p >= 0) return onJ_[p];
    return fromColumns(eq);
  }
  /// The same read from the columns.
  double fromColumns(int eq) const;
  /// The active set changed at positions `changed` (now holding J[a]): their values anew.
  void activeSetChanged(const std::vector<int>& changed, const std::vector<int>& J);
  /// Add them into U, V, A (O(n) per column, or one solve) and forget them.
  void flush();
  /// Forget them (the state they were for was reverted).
  void discard();

 private:
  void resetOnJ();
  const ColumnCache& columns_;
  LinearPartFactor& factor_;
  long& combinationSolves_;
  int columnsPerSolve_ = 0;
  std::vector<double> coef_;  ///< per slot
  std::vector<char> listed_;  ///< per slot: in slots_
  std::vector<int> slots_;
  double cv_ = 0.0, ca_ = 0.0;
  Eigen::VectorXd x_, solved_;  ///< the combination and its solve
  // The pending part of U on the active set (Σ of the solves' x_J while J is unchanged).
  Eigen::VectorXd onJ_;
  bool onJValid_ = true;
  Eigen::VectorXd *U_ = nullptr, *V_ = nullptr, *A_ = nullptr;
};

}  // namespace wrisees
