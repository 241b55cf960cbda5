#include "wrisees/Element.h"

#include <string>

#include "wrisees/Domain.h"
#include "wrisees/Error.h"
#include "wrisees/Node.h"

namespace wrisees {

Element::Element(int tag, std::vector<int> nodeTags) : tag_(tag), nodeTags_(std::move(nodeTags)) {}

void Element::setDomain(Domain& d) {
  nodes_.clear();
  numDOF_ = 0;
  for (int t : nodeTags_) {
    Node* n = d.node(t);
    if (!n)
      throw InputError("element " + std::string(typeName()) + " " + std::to_string(tag_) +
                       ": node " + std::to_string(t) + " does not exist");
    nodes_.push_back(n);
  }
  // The assembled size is that of one segment (all nodes for ordinary elements).
  for (int idx : segmentNodes(0)) numDOF_ += nodes_[idx]->ndf();
  workC_.setZero(numDOF_, numDOF_);
  workM_.setZero(numDOF_, numDOF_);
  workP_.setZero(numDOF_);
  workV_.setZero(numDOF_);
  workA_.setZero(numDOF_);
  setUp(d);
}

void Element::gatherTrialDisp(Eigen::VectorXd& u) const {
  int k = 0;
  for (Node* n : nodes_) {
    u.segment(k, n->ndf()) = n->trialDisp;
    k += n->ndf();
  }
}
void Element::gatherTrialVel(Eigen::VectorXd& v) const {
  int k = 0;
  for (Node* n : nodes_) {
    v.segment(k, n->ndf()) = n->trialVel;
    k += n->ndf();
  }
}
void Element::gatherTrialAccel(Eigen::VectorXd& a) const {
  int k = 0;
  for (Node* n : nodes_) {
    a.segment(k, n->ndf()) = n->trialAccel;
    k += n->ndf();
  }
}

MatRef Element::damping() {
  workC_.setZero();
  if (takesRayleigh() && hasRayleigh()) addRayleighDamping(workC_);
  return workC_;
}

MatRef Element::mass() { return workM_; }

void Element::addRayleighDamping(Eigen::MatrixXd& C) {
  if (alphaM_ != 0.0 && hasMass()) C += alphaM_ * mass();
  if (betaK_ != 0.0) C += betaK_ * tangent();
  if (betaK0_ != 0.0) C += betaK0_ * initialTangent();
  if (betaKc_ != 0.0) {
    if (Kcommit_.size() == 0) Kcommit_ = initialTangent();
    C += betaKc_ * Kcommit_;
  }
}

VecRef Element::resistingForceIncInertia() {
  workP_ = resistingForce();
  if (hasMass()) {
    gatherTrialAccel(workA_);
    workP_.noalias() += mass() * workA_;
  }
  if (takesRayleigh() && hasRayleigh()) {
    // Rayleigh force C_R * v with the current matrices (OpenSees Element base).
    gatherTrialVel(workV_);
    workC_.setZero();
    addRayleighDamping(workC_);
    workP_.noalias() += workC_ * workV_;
  }
  return workP_;
}

void Element::commit() {
  if (betaKc_ != 0.0) Kcommit_ = tangent();
}

std::vector<int> Element::segmentNodes(int) const {
  std::vector<int> all(nodeTags_.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  return all;
}

bool Element::response(const std::vector<std::string>&, std::vector<double>&) { return false; }

void Element::setRayleigh(double aM, double bK, double bK0, double bKc) {
  alphaM_ = aM;
  betaK_ = bK;
  betaK0_ = bK0;
  betaKc_ = bKc;
  if (bKc != 0.0 && numDOF_ > 0) Kcommit_ = tangent();
}

}  // namespace wrisees
