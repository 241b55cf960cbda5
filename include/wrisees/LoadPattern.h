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

/// A train's axle loads moving along a line of nodes (docs/trains.md): at time t axle a stands
/// at s_a = x0 + v (t − t0) − offset_a along the line and its load, times the pattern's factor,
/// goes to the two nodes around it by the lever rule (what one hat-shaped Path series per node
/// gives), entering and leaving over one element length beyond each end node (the end node's
/// hat), as those series do; further off the line an axle loads nothing.
struct MovingLoad {
  std::vector<int> nodes;      ///< along the line, in order
  std::vector<double> s;       ///< their positions along it [m], increasing
  std::vector<double> offset;  ///< each axle's distance behind the first [m]
  std::vector<double> load;    ///< each axle's load [N]
  Eigen::VectorXd direction;   ///< per unit load, at the node (ndf values)
  double v = 0.0, x0 = 0.0, t0 = 0.0;
  std::vector<class Node*> cached;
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
  std::vector<MovingLoad> moving;  ///< trains moving along lines of nodes (trainLoad)
  std::vector<int> spTags;  ///< sp constraints owned by this pattern (tags in the domain)

 private:
  int tag_;
  std::unique_ptr<TimeSeries> series_;
  double fact_;
  bool isConst_ = false;
  double lastFactor_ = 0.0;
};

}  // namespace wrisees
