// The low-rank strategy's cache of columns Z = A_lin⁻¹ e_eq (docs/fe-core.md §5b, §5e): solved
// in blocks when an equation first needs one, kept while in use, the least recently used reused.
#pragma once
#include <Eigen/Dense>
#include <functional>
#include <vector>

#include "wrisees/LinearSolver.h"

namespace wrisees {

class ColumnCache {
 public:
  /// Room for `capacity` columns of length neq, and for up to `maxMissing` equations per ensure.
  void resize(int neq, int capacity, int maxMissing);
  /// Every slot free (the factor changed); the use clock runs on.
  void clear();
  int capacity() const { return static_cast<int>(slotEq_.size()); }
  /// The slot holding eq's column, -1 if none.
  int slotOf(int eq) const { return eqSlot_[eq]; }
  /// The equation whose column a slot holds, -1 if free.
  int equationOf(int slot) const { return slotEq_[slot]; }
  /// Z(eq', slot): entry eq' of the column in a slot.
  double at(int eqRow, int slot) const { return Z_(eqRow, slot); }
  auto column(int slot) const { return Z_.col(slot); }

  /// Give each of eqs[0 .. n) and then of `extra` (duplicates of eqs allowed) a column, solving
  /// the missing ones with `solver` (holding A_lin's factor) up to work.cols() at a time. A new
  /// column takes a free slot, else the least recently used one not needed by this call;
  /// `beforeReuse(slot)` is called before a slot is (re)filled. The capacity must
  /// exceed the equations of one call. Returns the columns solved.
  long ensure(const int* eqs, int n, const std::vector<int>& extra, LinearSolver& solver, Eigen::MatrixXd& work,
              const std::function<void(int)>& beforeReuse);

 private:
  Eigen::MatrixXd Z_;
  std::vector<int> slotEq_, eqSlot_, missing_;
  std::vector<long> lastUse_;
  long clock_ = 0;
};

}  // namespace wrisees
