#include "wrisees/Constraints.h"

namespace wrisees {

bool MPConstraint::isIdentity() const {
  if (C.rows() != C.cols()) return false;
  if (!(C - Eigen::MatrixXd::Identity(C.rows(), C.cols())).isZero(0.0)) return false;
  return cDofs == rDofs;
}

}  // namespace wrisees
