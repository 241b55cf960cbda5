// The model: nodes, elements, constraints, load patterns and recorders, plus the
// domain time. Any topological change bumps version() so analyses rebuild their maps.
#pragma once
#include <functional>
#include <map>
#include <memory>
#include <vector>

#include "wrisees/Constraints.h"
#include "wrisees/Element.h"
#include "wrisees/LoadPattern.h"
#include "wrisees/Node.h"
#include "wrisees/Recorder.h"

namespace wrisees {

class Domain {
 public:
  Node& addNode(std::unique_ptr<Node> n);
  Element& addElement(std::unique_ptr<Element> e);
  /// Returns the SP tag, or -1 when the DOF already has a domain-level SP (skipped).
  int addSP(SPConstraint sp);
  int addMP(MPConstraint mp);
  LoadPattern& addPattern(std::unique_ptr<LoadPattern> p);
  int addRecorder(std::unique_ptr<Recorder> r);

  Node* node(int tag);
  Element* element(int tag);
  LoadPattern* pattern(int tag);
  bool hasFixedSP(int node, int dof) const;

  void removeElement(int tag);
  void removeNode(int tag);
  void removePattern(int tag);
  void removeSP(int tag);
  void removeMP(int constrainedNode);
  void removeRecorders();
  void clear();

  const std::map<int, std::unique_ptr<Node>>& nodes() const { return nodes_; }
  const std::map<int, std::unique_ptr<Element>>& elements() const { return elements_; }
  const std::map<int, SPConstraint>& sps() const { return sps_; }
  std::map<int, SPConstraint>& sps() { return sps_; }
  const std::map<int, MPConstraint>& mps() const { return mps_; }
  const std::map<int, std::unique_ptr<LoadPattern>>& patterns() const { return patterns_; }

  /// Evaluate every pattern at time t: node loads and current SP values.
  void applyLoads(double t);
  /// Freeze all existing patterns at their current factor (`loadConst`).
  void setLoadConst();

  /// nodesCommitted: the analysis has just set and committed every node's response itself
  /// (DofMap::setNodeTrialAndCommit); only elements and time are committed here.
  void commit(bool nodesCommitted = false);
  void revertToLastCommit();
  void revertToStart();
  void record();
  void flushRecorders();

  /// Bring every element's state up to the nodes' before it is read (responses, reactions,
  /// element recorders, print): an analysis may leave its linear elements un-updated after a
  /// step (docs/fe-core.md §5b, "Linear elements between steps") and installs the hook.
  void syncElements() {
    if (elementSync_) elementSync_();
  }
  void setElementSync(std::function<void()> f) { elementSync_ = std::move(f); }
  /// The same before reading one element: only linear elements are ever left behind.
  void syncElementsFor(const Element& e) {
    if (e.isLinear()) syncElements();
  }

  double time = 0.0;
  double committedTime = 0.0;
  int version() const { return version_; }
  void touch() { ++version_; }

 private:
  /// Flat copies of the node and element maps for the per-step loops (commit, revert, loads):
  /// map iteration chases a pointer per entry; rebuilt when version() moved.
  void refreshLists();
  std::vector<Node*> nodeList_;
  std::vector<Element*> elementList_;
  std::vector<Element*> historyList_;  ///< elements with a history (not isLinear): committed
  int listVersion_ = -1;
  std::map<int, std::unique_ptr<Node>> nodes_;
  std::map<int, std::unique_ptr<Element>> elements_;
  std::map<int, SPConstraint> sps_;
  std::map<int, MPConstraint> mps_;
  std::map<int, std::unique_ptr<LoadPattern>> patterns_;
  std::vector<std::unique_ptr<Recorder>> recorders_;
  int nextSP_ = 0, nextMP_ = 0, nextRecorder_ = 0;
  int version_ = 0;
  std::function<void()> elementSync_;
};

}  // namespace wrisees
