// The state an analysis works on: DOF map, assembler, solver and the equation-level
// trial/committed vectors. Owns the reuse of symbolic and numeric factorisations.
#pragma once
#include <Eigen/Dense>
#include <memory>
#include <vector>

#include "wrisees/Assembler.h"
#include "wrisees/DofMap.h"
#include "wrisees/LinearSolver.h"

namespace wrisees {

class Domain;
class Element;

class AnalysisModel {
 public:
  explicit AnalysisModel(Domain& d) : domain(d) {}

  /// (Re)build maps, pattern and symbolic factorisation if the domain changed.
  void setUp(const HandlerOptions& h, NumbererType n);
  void setSolver(std::unique_ptr<LinearSolver> s);
  LinearSolver* solver() { return solver_.get(); }

  /// Push U (and V, A) to the nodes and update every element.
  void pushTrial(bool withRates);
  /// Form c1*K + c2*C + c3*M and factorise it, reusing the last factorisation when the
  /// model is linear and the coefficients are unchanged. Throws NumericalError if singular.
  void formAndFactor(double c1, double c2, double c3, TangentKind kind);
  /// Solve A dU = R with the current factorisation.
  void solve();
  void invalidateFactorization() { factorValid_ = false; }
  int factorizations() const { return numFactor_; }

  Domain& domain;
  std::vector<Element*> elements;  ///< cached from the domain map at set-up
  DofMap map;
  Assembler assembler;
  Eigen::VectorXd U, V, A, Uc, Vc, Ac, R, dU;
  int builtVersion = -1;

 private:
  std::unique_ptr<LinearSolver> solver_;
  bool patternAnalyzed_ = false;
  bool factorValid_ = false;
  double fc1_ = 0, fc2_ = 0, fc3_ = 0;
  TangentKind fkind_ = TangentKind::Current;
  int numFactor_ = 0;
};

}  // namespace wrisees
