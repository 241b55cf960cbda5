// Coordinate transformations of frame elements (OpenSees geomTransf Linear / PDelta):
// local axes from vecxz, and the P-Delta string stiffness N/L. docs/commands.md §geomTransf.
#pragma once
#include <Eigen/Dense>

namespace wrisees {

struct CrdTransf {
  enum class Kind { Linear, PDelta };
  int tag = 0;
  Kind kind = Kind::Linear;
  Eigen::Vector3d vecxz{0, 0, 1};  ///< 3D only
  int ndm = 3;
};

}  // namespace wrisees
