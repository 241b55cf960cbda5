// A Static or Transient analysis: the OpenSees `analysis` object with its components
// (handler, numberer, system, test, algorithm, integrator) and `analyze` / `eigen`.
#pragma once
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "wrisees/Algorithm.h"
#include "wrisees/AnalysisModel.h"
#include "wrisees/ConvergenceTest.h"
#include "wrisees/Integrator.h"

namespace wrisees {

class Domain;

struct AnalysisStats {
  long steps = 0, iterations = 0, factorizations = 0;
  long fallbackSteps = 0;        ///< steps redone with the reference tangent
  long abandonedIterations = 0;  ///< iterations of the attempts that were redone
};

class Analysis {
 public:
  Analysis(Domain& d, bool transient, HandlerOptions h, NumbererType n);

  bool isTransient() const { return transient_; }
  void setSolver(std::unique_ptr<LinearSolver> s);
  void setTest(std::unique_ptr<ConvergenceTest> t) { test_ = std::move(t); }
  void setAlgorithm(std::unique_ptr<Algorithm> a);
  void setIntegrator(std::unique_ptr<Integrator> i) { integrator_ = std::move(i); }
  ConvergenceTest* test() { return test_.get(); }
  Integrator* integrator() { return integrator_.get(); }

  /// Run n steps. Returns 0, or the OpenSees failure code (-2 newStep, -3 algorithm,
  /// -4 commit); the domain is then back at the last committed state. A step that fails
  /// (or is abandoned) while an element uses an approximate tangent is redone once from the
  /// committed state with the elements' reference tangents before it counts as failed. Modelling
  /// errors (singular system, bad constraints) throw InputError / NumericalError.
  int analyze(int n, double dt);
  /// Generalised eigenvalues K phi = lambda M phi (lowest n); stores node eigenvectors.
  std::vector<double> eigen(int n);

  AnalysisModel& model() { return model_; }
  /// Called after every committed step (the `progress` line).
  std::function<void(double time)> onStepCommitted;
  const AnalysisStats& stats() const { return stats_; }

 private:
  void ensureSetUp();

  Domain& domain_;
  bool transient_;
  HandlerOptions handler_;
  NumbererType numberer_;
  AnalysisModel model_;
  std::unique_ptr<ConvergenceTest> test_;
  std::unique_ptr<Algorithm> algorithm_;
  std::unique_ptr<Integrator> integrator_;
  AnalysisStats stats_;
};

}  // namespace wrisees
