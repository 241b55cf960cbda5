#include "wrisees/Reactions.h"

#include "wrisees/Domain.h"

namespace wrisees {

void computeReactions(Domain& d, ReactionMode mode) {
  d.syncElements();
  d.applyLoads(d.committedTime);
  for (auto& [tag, n] : d.nodes()) {
    n->reaction.setZero();
    if (mode == ReactionMode::RayleighOnly) continue;
    n->reaction -= n->load;
    if (mode == ReactionMode::IncInertia && n->hasMass()) {
      n->reaction += n->mass() * n->trialAccel;
      if (n->alphaM != 0.0) n->reaction += n->alphaM * (n->mass() * n->trialVel);
    }
  }
  Eigen::VectorXd f, v;
  for (auto& [tag, e] : d.elements()) {
    if (mode == ReactionMode::Static) {
      f = e->resistingForce();
    } else if (mode == ReactionMode::IncInertia) {
      f = e->resistingForceIncInertia();
    } else {
      if (e->takesRayleigh() && e->hasRayleigh()) {
        v.resize(e->numDOF());
        e->gatherTrialVel(v);
        f = e->damping() * v;
      } else {
        f = Eigen::VectorXd::Zero(e->resistingForce().size());
      }
    }
    int k = 0;
    for (Node* n : e->activeNodes()) {
      n->reaction += f.segment(k, n->ndf());
      k += n->ndf();
    }
  }
}

}  // namespace wrisees
