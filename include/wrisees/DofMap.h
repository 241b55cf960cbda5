// Constraint handling and equation numbering: maps every node DOF to a combination
// of equations (Plain, Transformation) or keeps all DOFs free (Penalty). docs/fe-core.md §2.
#pragma once
#include <Eigen/Dense>
#include <type_traits>
#include <unordered_map>
#include <vector>

#include "wrisees/Node.h"

namespace wrisees {

class Domain;
class Node;
struct SPConstraint;

enum class HandlerType { Plain, Transformation, Penalty };
enum class NumbererType { Plain, RCM };

struct HandlerOptions {
  HandlerType type = HandlerType::Plain;
  double alphaSP = 0.0, alphaMP = 0.0;
};

/// One contribution to a node DOF: c * U[eq] (eq >= 0) or c * g[slot] (eq = -1 - slot).
struct DofTerm {
  int eq;
  double c;
};

/// A penalty row alpha * (r . u - g) with r over equations (Penalty handler only).
struct PenaltyRow {
  std::vector<DofTerm> r;
  double alpha;
  int spSlot;  ///< prescribed value slot for SP rows, -1 for MP rows
};

class DofMap {
 public:
  void build(Domain& d, const HandlerOptions& h, NumbererType numberer);

  int numEquations() const { return neq_; }
  int numNodeDofs() const { return static_cast<int>(termStart_.size()) - 1; }
  /// Flat index of DOF 0 of a node (-1 if the node is unknown).
  int nodeBase(int nodeTag) const;
  const DofTerm* termsBegin(int flat) const { return terms_.data() + termStart_[flat]; }
  const DofTerm* termsEnd(int flat) const { return terms_.data() + termStart_[flat + 1]; }
  /// The node DOF (node tag, dof) that owns equation eq.
  std::pair<int, int> equationOwner(int eq) const { return eqOwner_[eq]; }
  const std::vector<PenaltyRow>& penaltyRows() const { return penalty_; }
  const std::vector<Node*>& nodes() const { return nodeList_; }

  /// Current prescribed values (from the SP constraints' currentValue); true if any changed.
  bool refreshPrescribed(const Domain& d);
  double prescribed(int slot) const { return g_[slot]; }

  /// Node trial response from equation vectors (V, A may be null: left unchanged).
  void setNodeTrial(const Eigen::VectorXd& U, const Eigen::VectorXd* V,
                    const Eigen::VectorXd* A) const;
  /// The same, and commit every node in the same pass (trial and committed response equal;
  /// V, A null: the trial rates are committed unchanged), what Node::commit then would do.
  void setNodeTrialAndCommit(const Eigen::VectorXd& U, const Eigen::VectorXd* V,
                             const Eigen::VectorXd* A) const;
  /// One node's trial response, each equation's values with `extra(eq)` added (U), times cv (V)
  /// and ca (A): the part of a condensed iteration's state not yet in the vectors (§5d).
  template <class Extra>
  void setNodeTrial(Node& n, const Eigen::VectorXd& U, const Eigen::VectorXd* V, const Eigen::VectorXd* A,
                    const Extra& extra, double cv, double ca) const;
  /// Equation vectors from the nodes' committed response.
  void gatherCommitted(Eigen::VectorXd& U, Eigen::VectorXd& V, Eigen::VectorXd& A) const;
  /// Expand an equation vector to the node DOFs of a node (no prescribed part).
  void expandToNode(const Eigen::VectorXd& x, const Node& n, Eigen::VectorXd& out) const;

 private:
  /// No pending part (the whole-model pushes): the plain sums, no added zeros.
  struct NoExtra {
    double operator()(int) const { return 0.0; }
  };
  /// Node DOF `flat`'s displacement, velocity and acceleration from the equation vectors (V, A
  /// null: v, a untouched), each equation's values with extra(eq), cv·extra, ca·extra added.
  template <class Extra>
  void dofValues(int flat, const Eigen::VectorXd& U, const Eigen::VectorXd* V, const Eigen::VectorXd* A,
                 const Extra& extra, double cv, double ca, double& u, double& v, double& a) const;

  /// perNode(node, flat) for every node, flat its first DOF's index (advanced by perNode), the
  /// nodes in ranges on the worker team when there are kSharedNodes or more.
  template <class PerNode>
  void forNodeRanges(PerNode& perNode) const;
  static constexpr int kSharedNodes = 256;

  int neq_ = 0;
  std::vector<Node*> nodeList_;
  std::vector<int> nodeFlat_;  ///< each node's first DOF in the flat numbering
  std::unordered_map<int, int> nodeBase_;
  std::vector<int> termStart_;
  std::vector<DofTerm> terms_;
  std::vector<std::pair<int, int>> eqOwner_;
  std::vector<Node*> eqOwnerNode_;
  std::vector<int> slotSP_;  ///< SP tag of each prescribed slot
  // The slots' constraints, looked up once per domain version (every change of the sp set
  // bumps it): refreshPrescribed runs every step.
  std::vector<const SPConstraint*> slotPtr_;
  int slotPtrVersion_ = -1;
  std::vector<double> g_;
  std::vector<PenaltyRow> penalty_;
};

template <class Extra>
void DofMap::dofValues(int flat, const Eigen::VectorXd& U, const Eigen::VectorXd* V, const Eigen::VectorXd* A,
                       const Extra& extra, double cv, double ca, double& u, double& v, double& a) const {
  u = v = a = 0.0;
  for (const DofTerm* t = termsBegin(flat); t != termsEnd(flat); ++t) {
    if (t->eq < 0) {
      u += t->c * g_[-1 - t->eq];
    } else if constexpr (std::is_same_v<Extra, NoExtra>) {
      u += t->c * U[t->eq];
      if (V) v += t->c * (*V)[t->eq];
      if (A) a += t->c * (*A)[t->eq];
    } else {
      const double e = extra(t->eq);
      u += t->c * (U[t->eq] + e);
      if (V) v += t->c * ((*V)[t->eq] + cv * e);
      if (A) a += t->c * ((*A)[t->eq] + ca * e);
    }
  }
}

template <class Extra>
void DofMap::setNodeTrial(Node& n, const Eigen::VectorXd& U, const Eigen::VectorXd* V,
                          const Eigen::VectorXd* A, const Extra& extra, double cv, double ca) const {
  const int base = nodeBase(n.tag());
  for (int k = 0; k < n.ndf(); ++k) {
    double u, v, a;
    dofValues(base + k, U, V, A, extra, cv, ca, u, v, a);
    n.trialDisp[k] = u;
    if (V) n.trialVel[k] = v;
    if (A) n.trialAccel[k] = a;
  }
}

}  // namespace wrisees
