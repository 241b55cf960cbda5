// The wheel-rail interaction element in wrisees: a wheel node and the rail nodes it may pass;
// only the active portion (wheel + two rail nodes, 18 DOFs) is assembled, via WRIContact.
#pragma once
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "WRIContact.h"
#include "wrisees/Element.h"
#include "wrisees/Node.h"

namespace wrisees {

class WRIElement : public Element {
 public:
  WRIElement(int tag, int wheelNode, std::vector<int> railNodes, WRIOptions opt);
  const char* typeName() const override { return "WRI"; }

  void update() override;
  MatRef tangent() override { return contact_.tangent(); }
  MatRef damping() override { return contact_.damping(); }
  VecRef resistingForce() override { return contact_.force(); }
  VecRef resistingForceIncInertia() override { return contact_.force(); }
  bool isLinear() const override { return false; }
  bool concurrentUpdate() const override { return contact_.concurrentSafe(); }
  void prepareTangent() override { contact_.prepareTangent(); }
  bool tangentSubspace(Eigen::Ref<Eigen::MatrixXd> Q, int& k, int candidate) const override;
  bool hasElementDamping() const override { return contact_.hasDamping(); }
  bool takesRayleigh() const override { return false; }

  int numSegments() const override { return contact_.numSegments(); }
  int activeSegment() const override { return contact_.segment(); }
  std::vector<int> segmentNodes(int seg) const override { return {0, seg + 1, seg + 2}; }
  const std::vector<Node*>& activeNodes() const override { return active_; }
  void startAnalysis(bool transient, double time) override { contact_.startAnalysis(transient, time); }
  bool response(const std::vector<std::string>& args, std::vector<double>& out) override {
    return contact_.response(args, out);
  }
  void commit() override;
  void revertToLastCommit() override { contact_.revertToLastCommit(); }
  bool useReferenceTangent(bool on) override { return contact_.useReferenceTangent(on); }
  std::string singularHint(bool atCommitted) const override {
    return contact_.singularHint(nodes_.empty() ? -1 : nodes_[0]->tag(), atCommitted);
  }

  bool usingBP() const { return contact_.usingBP(); }
  long fallbackSteps() const { return contact_.fallbackSteps(); }
  const wri::ContactResult& contact() const { return contact_.contact(); }
  long recordedSamples() const { return contact_.recordedSamples(); }
  double station() const { return contact_.station(); }

 protected:
  void setUp(Domain& d) override;

 private:
  WRIContact contact_;
  Domain* domain_ = nullptr;
  std::vector<Node*> active_;
  wri::Vec18 u_, v_;
};

}  // namespace wrisees
