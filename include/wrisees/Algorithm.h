// Solution algorithms for one step: Linear, Newton, ModifiedNewton, KrylovNewton and
// NewtonLineSearch, with OpenSees' loop order (tangent, solve, update, residual, test).
#pragma once
#include <Eigen/Dense>
#include <memory>
#include <vector>

#include "wrisees/Assembler.h"

namespace wrisees {

class AnalysisModel;
class Integrator;
class ConvergenceTest;

/// Return codes follow OpenSees: >= 0 success, < 0 failure.
class Algorithm {
 public:
  virtual ~Algorithm() = default;
  virtual int solveStep(AnalysisModel& m, Integrator& in, ConvergenceTest* test) = 0;
  virtual bool needsTest() const { return true; }
  /// Called when the analysis (or its pattern) is rebuilt.
  virtual void reset() {}
  int lastIterations = 0;
};

class LinearAlgorithm : public Algorithm {
 public:
  explicit LinearAlgorithm(bool initial, bool factorOnce) : initial_(initial), factorOnce_(factorOnce) {}
  int solveStep(AnalysisModel& m, Integrator& in, ConvergenceTest* test) override;
  bool needsTest() const override { return false; }
  void reset() override { factored_ = false; }

 private:
  bool initial_, factorOnce_;
  bool factored_ = false;
};

class NewtonAlgorithm : public Algorithm {
 public:
  enum class Tangent { Current, Initial, InitialThenCurrent };
  /// reformRatio > 0 (ModifiedNewton, wrisees only): the tangent is formed again within a step
  /// after an iteration whose test norm fell by less than that factor from the one before
  /// (docs/fe-core.md §5): the modified iteration while it contracts fast, Newton where it does not.
  NewtonAlgorithm(Tangent t, bool modified, bool factorOnce, double reformRatio = 0.0)
      : tangent_(t), modified_(modified), factorOnce_(factorOnce), reformRatio_(reformRatio) {}
  int solveStep(AnalysisModel& m, Integrator& in, ConvergenceTest* test) override;
  void reset() override { factored_ = false; }

 private:
  Tangent tangent_;
  bool modified_, factorOnce_;
  double reformRatio_;
  bool factored_ = false;
};

/// Newton with Krylov subspace acceleration (Carlson & Miller, as OpenSees'
/// KrylovNewton / AcceleratedNewton): tangent once per step, reformed past maxDim.
class KrylovNewtonAlgorithm : public Algorithm {
 public:
  KrylovNewtonAlgorithm(bool iterateInitial, bool incrementInitial, int maxDim);
  int solveStep(AnalysisModel& m, Integrator& in, ConvergenceTest* test) override;

 private:
  bool iterInitial_, incrInitial_;
  int maxDim_;
  std::vector<Eigen::VectorXd> v_, Av_;
  Eigen::MatrixXd AvMat_;  ///< the subspace differences as columns (sized once per step)
  Eigen::VectorXd work_, soeX_;
};

/// Newton with a line search on the residual projected on the search direction.
class NewtonLineSearchAlgorithm : public Algorithm {
 public:
  enum class Type { Bisection, Secant, RegulaFalsi, InitialInterpolated };
  NewtonLineSearchAlgorithm(Type t, double tol, int maxIter, double minEta, double maxEta,
                            bool print);
  int solveStep(AnalysisModel& m, Integrator& in, ConvergenceTest* test) override;

 private:
  Type type_;
  double tol_;
  int maxIter_;
  double minEta_, maxEta_;
  bool print_;
  Eigen::VectorXd dx_, step_, U0_, V0_, A0_;  ///< step_: the whole step for the test
};

}  // namespace wrisees
