// A Plain load pattern: nodal loads and prescribed displacements scaled by
// lambda(t) = fact * series(t), or frozen at their last value by `loadConst`.
#pragma once
#include <Eigen/Dense>
#include <memory>
#include <vector>

#include "wrisees/TimeSeries.h"

namespace wrisees {

struct NodalLoad {
  int node;
  Eigen::VectorXd values;
  /// The node, looked up once per domain version (applyLoads runs every step).
  class Node* cached = nullptr;
  int cachedVersion = -1;
};

class LoadPattern {
 public:
  LoadPattern(int tag, std::unique_ptr<TimeSeries> series, double fact);
  int tag() const { return tag_; }

  /// Load factor at time t (the frozen value once setConst() was called).
  double factor(double t);
  void setConst();
  bool isConst() const { return isConst_; }
  double lastFactor() const { return lastFactor_; }

  std::vector<NodalLoad> loads;
  std::vector<int> spTags;  ///< sp constraints owned by this pattern (tags in the domain)

 private:
  int tag_;
  std::unique_ptr<TimeSeries> series_;
  double fact_;
  bool isConst_ = false;
  double lastFactor_ = 0.0;
};

}  // namespace wrisees
