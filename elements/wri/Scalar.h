// The scalar types of the kernel: double for the resisting force and a forward-mode
// dual number (Eigen AutoDiff, 36 directions = 18 displacements + 18 velocities) for CTS.
#pragma once
#include <Eigen/Dense>
#include <unsupported/Eigen/AutoDiff>

namespace wri {

constexpr int kDofs = 18;
using Deriv = Eigen::Matrix<double, 2 * kDofs, 1>;
using AD = Eigen::AutoDiffScalar<Deriv>;

inline double valueOf(double x) { return x; }
inline double valueOf(const AD& x) { return x.value(); }

}  // namespace wri
