#include "wrisees/Node.h"

namespace wrisees {

Node::Node(int tag, int ndm, int ndf, const Eigen::Vector3d& crd)
    : tag_(tag), ndm_(ndm), ndf_(ndf), crd_(crd) {
  for (Eigen::VectorXd* v : {&trialDisp, &trialVel, &trialAccel, &commitDisp, &commitVel,
                             &commitAccel, &load, &reaction})
    v->setZero(ndf);
  mass_.setZero(ndf, ndf);
}

void Node::setMass(const Eigen::MatrixXd& m) {
  mass_ = m;
  hasMass_ = m.cwiseAbs().maxCoeff() > 0.0;
}

void Node::commit() {
  commitDisp = trialDisp;
  commitVel = trialVel;
  commitAccel = trialAccel;
}

void Node::revertToLastCommit() {
  trialDisp = commitDisp;
  trialVel = commitVel;
  trialAccel = commitAccel;
}

void Node::revertToStart() {
  for (Eigen::VectorXd* v :
       {&trialDisp, &trialVel, &trialAccel, &commitDisp, &commitVel, &commitAccel, &reaction})
    v->setZero();
}

}  // namespace wrisees
