// Helpers shared by the translation units of AnalysisModel (src/AnalysisModel.cpp, src/ResidualReuse.cpp):
// a scope's wall time into a counter, and the bitwise equality the shortcuts rest on.
#pragma once
#include <Eigen/Dense>
#include <algorithm>
#include <chrono>

#include "ScopeTimer.h"

namespace wrisees::detail {

/// Bitwise equality: the shortcuts are exact only for exactly the vector they were derived for.
inline bool sameBits(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return a.size() == b.size() && std::equal(a.data(), a.data() + a.size(), b.data());
}

}  // namespace wrisees::detail
