// LinearPartFactor: which solver factorises A_lin, and when it is declined (docs/fe-core.md §5b).
#include "wrisees/lowrank/LinearPartFactor.h"

namespace wrisees {

void LinearPartFactor::reset(const std::string& solverName) {
  clear();
  general_ = makeLinearSolver(solverName);
  if (!general_->requiresSymmetric()) spd_ = makeConstantSPDSolver();
}

void LinearPartFactor::clear() {
  general_.reset();
  spd_.reset();
  holder_ = nullptr;
  generalAnalyzed_ = spdAnalyzed_ = false;
}

bool LinearPartFactor::factorWith(LinearSolver& solver, bool& analyzed, const Eigen::SparseMatrix<double>& A) {
  if (!analyzed) {
    solver.analyzePattern(A);
    analyzed = true;
  }
  if (!solver.factorize(A) || !(solver.rcondEstimate() > kMinRcond)) return false;
  condition_ = solver.conditionEstimate(A);
  ++estimates_;
  if (!(condition_ < kMaxCondition)) return false;
  holder_ = &solver;
  return true;
}

bool LinearPartFactor::factorize(const Eigen::SparseMatrix<double>& A, bool symmetric) {
  if (general_->requiresSymmetric()) return symmetric && factorWith(*general_, generalAnalyzed_, A);
  if (symmetric && factorWith(*spd_, spdAnalyzed_, A)) return true;
  return factorWith(*general_, generalAnalyzed_, A);
}

}  // namespace wrisees
