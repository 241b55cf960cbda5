// Nodal reactions as OpenSees' `reactions` computes them: element resisting forces
// minus applied nodal loads (optionally with inertia and Rayleigh forces).
#pragma once

namespace wrisees {

class Domain;

enum class ReactionMode { Static, IncInertia, RayleighOnly };

/// Fill every node's reaction vector; loads are re-applied at the committed time.
void computeReactions(Domain& d, ReactionMode mode);

}  // namespace wrisees
