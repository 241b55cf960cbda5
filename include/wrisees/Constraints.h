// Single-point (fix, sp) and multi-point (equalDOF, rigidLink) constraints.
// A constraint handler turns them into the DOF map of an analysis (DofMap.h).
#pragma once
#include <Eigen/Dense>
#include <vector>

namespace wrisees {

/// u(node, dof) = value * lambda (lambda = 1 for `fix` and for -const sp).
struct SPConstraint {
  int tag = 0;
  int node = 0;
  int dof = 0;  ///< 0-based
  double value = 0.0;
  bool isConst = true;  ///< not scaled by the pattern's load factor
  int pattern = -1;     ///< -1: domain-level (fix)
  double currentValue = 0.0;  ///< value at the current time (set by Domain::applyLoads)
};

/// u_c[cDofs[i]] = sum_j C(i,j) * u_r[rDofs[j]].
struct MPConstraint {
  enum class Kind { EqualDOF, RigidBeam, RigidBar, RigidDiaphragm };
  int tag = 0;
  int retained = 0;
  int constrained = 0;
  std::vector<int> cDofs, rDofs;  ///< 0-based
  Eigen::MatrixXd C;
  Kind kind = Kind::EqualDOF;
  bool isIdentity() const;
};

}  // namespace wrisees
