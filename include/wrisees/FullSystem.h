// The full strategy: assemble A = c1 K + c2 C + c3 M and factorise it with the `system` solver
// (or CHOLMOD, for a matrix kept for the run); the one that reports a singular system exactly.
#pragma once
#include <Eigen/Dense>
#include <memory>
#include <vector>

#include "wrisees/Assembler.h"
#include "wrisees/DofMap.h"
#include "wrisees/LinearSolver.h"
#include "wrisees/SystemStrategy.h"

namespace wrisees {

class Element;

class FullSystem : public SystemStrategy {
 public:
  /// Below this reciprocal condition estimate of a factorisation the system counts as singular.
  static constexpr double kSingularRcond = 1e-15;
  /// Above this 1-norm condition estimate the system counts as singular (κ·ε > 0.2: not one
  /// correct digit); above kWarnCondition a warning is printed once per analysis.
  static constexpr double kMaxCondition = 1e15;
  static constexpr double kWarnCondition = 1e12;

  /// The model's assembler, map, elements and displacements (the last three only to say where a
  /// singular system comes from); all must outlive this object.
  FullSystem(Assembler& assembler, const DofMap& map, const std::vector<Element*>& elements,
             const Eigen::VectorXd& U, const Eigen::VectorXd& Uc)
      : assembler_(assembler), map_(map), elements_(elements), U_(U), Uc_(Uc) {}

  void setSolver(std::unique_ptr<LinearSolver> s);
  LinearSolver* solver() { return solver_.get(); }
  /// The model was set up again: a new pattern, so analyses and condition checks start over.
  void resetPattern();
  /// A matrix kept for the run and symmetric positive definite goes to CHOLMOD (docs/fe-core.md
  /// §6); off (`system … -fullFactor`): the named solver takes every matrix.
  void setConstantSPD(bool on) { constantSPD_ = on; }

  /// Always true when it returns: a singular or ill-posed A throws NumericalError.
  bool formAndFactor(double c1, double c2, double c3, TangentKind kind) override;
  void solve(const Eigen::VectorXd& r, Eigen::VectorXd& x) override;
  void invalidate() override { matrixCurrent_ = false; }

  /// The assembler's matrix is the one factorised (R − A x is the residual after an exact solve).
  bool matrixCurrent() const { return matrixCurrent_; }
  /// ... and it is bitwise symmetric (Aᵀ x, the faster product, gives the same bits).
  bool matrixExactlySymmetric() const { return exactlySymmetric_; }
  int factorizations() const { return numFactor_; }
  /// The last condition estimate made (0: none yet).
  double lastCondition() const { return lastCondition_; }

 private:
  bool factorConstantSPD(const Eigen::SparseMatrix<double>& A);
  [[noreturn]] void throwSingular(const Eigen::SparseMatrix<double>& A, double c3);
  void checkCondition(LinearSolver& s, const Eigen::SparseMatrix<double>& A, double c1, double c2, double c3);

  Assembler& assembler_;
  const DofMap& map_;
  const std::vector<Element*>& elements_;
  const Eigen::VectorXd &U_, &Uc_;
  std::unique_ptr<LinearSolver> solver_;
  std::unique_ptr<LinearSolver> spd_;  ///< CHOLMOD for constant symmetric matrices
  bool spdAnalyzed_ = false, patternAnalyzed_ = false;
  LinearSolver* factored_ = nullptr;   ///< the solver holding the current factorisation
  bool constantSPD_ = true;
  bool matrixCurrent_ = false, exactlySymmetric_ = false;
  int numFactor_ = 0;
  bool condChecked_ = false, condWarned_ = false;
  double cc1_ = 0, cc2_ = 0, cc3_ = 0, lastCondition_ = 0.0;
  long condCounter_ = 0;
};

}  // namespace wrisees
