// Static LoadControl and transient Newmark integrators (OpenSees' predictor/corrector,
// no initial-acceleration solve). docs/fe-core.md §4.
#pragma once
#include <Eigen/Dense>

#include "wrisees/Assembler.h"

namespace wrisees {

class AnalysisModel;

class Integrator {
 public:
  virtual ~Integrator() = default;
  virtual bool isTransient() const = 0;
  /// Gather the equation-level committed state from the nodes.
  virtual void start(AnalysisModel& m);
  virtual void newStep(AnalysisModel& m, double dt) = 0;
  virtual void update(AnalysisModel& m) = 0;  ///< apply m.dU
  virtual void commit(AnalysisModel& m);
  void formTangent(AnalysisModel& m, TangentKind kind);
  void formUnbalance(AnalysisModel& m);
  double c1() const { return c1_; }
  double c2() const { return c2_; }
  double c3() const { return c3_; }
  /// Number of iterations of the last step (LoadControl adapts its increment).
  int lastIterations = 1;

 protected:
  double c1_ = 1.0, c2_ = 0.0, c3_ = 0.0;
};

class LoadControl : public Integrator {
 public:
  LoadControl(double dLambda, int Jd, double minLambda, double maxLambda);
  bool isTransient() const override { return false; }
  void newStep(AnalysisModel& m, double dt) override;
  void update(AnalysisModel& m) override;

 private:
  double dLambda_;
  int Jd_;
  double min_, max_;
};

class Newmark : public Integrator {
 public:
  /// Where Newton starts a step: U of the last step (OpenSees), or U extrapolated with the last
  /// step's velocity, U + dt V (docs/fe-core.md §4). Same converged steps; the second starts
  /// closer to them when the motion is smooth.
  /// Averaged: U + dt V + dt^2 (A_n + A_{n-1}) / 4 — the second-order (Adams-Bashforth)
  /// extrapolation of U through the last two committed steps (docs/fe-core.md §4): the mean
  /// of two accelerations cancels the step-to-step alternation of the stiff contact modes that
  /// makes U + dt V + dt^2 A / 2 land far off. Without two committed steps of this dt before it,
  /// the extrapolated predictor.
  enum class Predictor { Kept, Extrapolated, Averaged };
  Newmark(double gamma, double beta, Predictor p = Predictor::Kept);
  bool isTransient() const override { return true; }
  void newStep(AnalysisModel& m, double dt) override;
  void update(AnalysisModel& m) override;
  /// Keeps the acceleration of the state being superseded (A_{n-1}) for the averaged predictor.
  void commit(AnalysisModel& m) override;
  double gamma() const { return gamma_; }
  double beta() const { return beta_; }

 private:
  double gamma_, beta_;
  Predictor predictor_;
  // Averaged: the committed acceleration before the last commit, its time, and the model build
  // it is numbered in (a change of nodes, elements or constraints renumbers the equations).
  Eigen::VectorXd aPrev_;
  double tPrev_ = 0.0;
  int builtPrev_ = -1;
};

}  // namespace wrisees
