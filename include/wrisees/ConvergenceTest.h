// Convergence tests as OpenSees computes and prints them: NormUnbalance,
// NormDispIncr, EnergyIncr (tol, maxIter, printFlag, normType, maxTol).
#pragma once
#include <Eigen/Dense>
#include <functional>
#include <string>
#include <vector>

namespace wrisees {

class ConvergenceTest {
 public:
  enum class Kind { NormUnbalance, NormDispIncr, EnergyIncr };
  ConvergenceTest(Kind k, double tol, int maxIter, int printFlag, double normType, double maxTol);

  /// The correction, asked for only when the test reads it: a condensed Newton iteration
  /// holds it on the active equations alone and forms the whole vector on demand
  /// (docs/fe-core.md §5d).
  using Increment = std::function<const Eigen::VectorXd&()>;

  void start();
  /// After an update: R is the new residual, dU the correction just applied.
  /// Returns the iteration count when converged, -1 to continue, -2 on failure.
  int test(const Eigen::VectorXd& R, const Eigen::VectorXd& dU);
  int test(const Eigen::VectorXd& R, const Increment& dU);
  /// The test's measure for (R, dU) without recording or printing (line-search probe).
  double measure(const Eigen::VectorXd& R, const Eigen::VectorXd& dU) const;
  double measure(const Eigen::VectorXd& R, const Increment& dU) const;
  int iterations() const { return iter_; }
  const std::vector<double>& norms() const { return norms_; }
  double lastNorm() const { return norms_.empty() ? 0.0 : norms_.back(); }
  Kind kind() const { return kind_; }
  double tolerance() const { return tol_; }
  int maxIterations() const { return maxIter_; }

 private:
  double norm(const Eigen::VectorXd& x) const;
  const char* name() const;

  Kind kind_;
  double tol_;
  int maxIter_, printFlag_;
  double normType_, maxTol_;
  int iter_ = 0;
  std::vector<double> norms_;
};

}  // namespace wrisees
