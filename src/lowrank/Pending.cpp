// LowRankSystem, the last condensed solve handed to the pending corrections, and the nonlinear
// elements' residual part (docs/fe-core.md §5d, §5e).
#include "wrisees/LowRankSystem.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <iterator>

#include "wrisees/DofMap.h"
#include "wrisees/Domain.h"
#include "wrisees/Element.h"
#include "wrisees/Node.h"

namespace wrisees {

void LowRankSystem::addLastToPending(double cv, double ca) {
  pending_.add(lastQ_, lastSlot_, lastM_, cv, ca, lastXJ_.head(m_), lastGeneration_ == jGeneration_ && lastM_ == m_);
}

void LowRankSystem::addBlockProduct(Eigen::VectorXd& R, std::vector<int>& support) const {
  for (int a = 0; a < m_; ++a) R[J_[a]] += bx_[a];
  support.insert(support.end(), J_.begin(), J_.begin() + m_);
}

void LowRankSystem::addNonlinearResidual(bool dynamic, Eigen::VectorXd& rnl, std::vector<int>& support) const {
  const std::size_t first = support.size();
  for (const NonlinearElement& ne : nonlinear_) {
    VecRef f = dynamic ? ne.element->resistingForceIncInertia() : ne.element->resistingForce();
    for (const Term& term : ne.active()) {
      rnl[term.eq] -= term.c * f[term.local];
      // Each equation once: a DOF constrained with an arm (rigidLink beam) has terms on several
      // equations, and elements share nodes, so an equation recurs; the callers add rnl[eq] to
      // R once per entry of the support.
      if (!inSupport_[term.eq]) {
        inSupport_[term.eq] = 1;
        support.push_back(term.eq);
      }
    }
  }
  for (std::size_t i = first; i < support.size(); ++i) inSupport_[support[i]] = 0;
}

void LowRankSystem::updateNonlinearElements() const {
  for (const NonlinearElement& ne : nonlinear_) ne.element->update();
}

void LowRankSystem::updateLinearElements() const {
  for (Element* e : linearElements_) e->update();
}

}  // namespace wrisees
