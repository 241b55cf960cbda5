#include "wrisees/Reactions.h"

#include "wrisees/Domain.h"

namespace wrisees {

void computeReactions(Domain& d, ReactionMode mode) {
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
      v.resize(e->numDOF());
      e->gatherTrialVel(v);
      f = (e->takesRayleigh() && e->hasRayleigh()) ? Eigen::VectorXd(e->damping() * v)
                                                   : Eigen::VectorXd::Zero(e->numDOF());
    }
    int k = 0;
    for (Node* n : e->nodes()) {
      n->reaction += f.segment(k, n->ndf());
      k += n->ndf();
    }
  }
}

}  // namespace wrisees
