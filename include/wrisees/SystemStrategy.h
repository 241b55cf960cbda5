// The seam between the Newton loop's model and the ways of solving its effective matrix
// A = c1 K + c2 C + c3 M: FullSystem (assemble, factorise A) and LowRankSystem (A_lin + Woodbury).
#pragma once
#include <Eigen/Dense>

#include "wrisees/Assembler.h"

namespace wrisees {

/// docs/fe-core.md §5, "The mechanisms of the solve": AnalysisModel asks the low-rank strategy
/// first (when allowed) and falls back to the full one, which reports a singular A exactly.
class SystemStrategy {
 public:
  virtual ~SystemStrategy() = default;
  /// Prepare solves with A. False: this strategy declines this formation (another one takes it);
  /// throws NumericalError when it finds A singular.
  virtual bool formAndFactor(double c1, double c2, double c3, TangentKind kind) = 0;
  /// x = A⁻¹ r with the last successful formation.
  virtual void solve(const Eigen::VectorXd& r, Eigen::VectorXd& x) = 0;
  /// Drop the factorisation (the matrices may have changed).
  virtual void invalidate() = 0;
};

}  // namespace wrisees
