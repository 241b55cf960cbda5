// The low-rank strategy's capacitance solve (docs/fe-core.md §5b, §5f): C = I + Ṽᵀ G Ũ by one
// dense LU, or split at separators of the linear part into leaves joined by small Woodbury steps.
#pragma once
#include <Eigen/Dense>
#include <cstddef>
#include <exception>
#include <vector>

#include "wrisees/GraphSeparators.h"
#include "wrisees/lowrank/BlockFactors.h"

namespace wrisees {

/// The blocks are in order along the linear part's level structure; a range of blocks whose
/// order exceeds kLeafOrder is split where a level of that structure separates the two halves'
/// equations I: then, exactly, G[J_a, J_b] = X[J_a, I] X[I, I]⁻¹ X[I, J_b] (X = A_lin⁻¹), so
/// the capacitance matrix's off-diagonal blocks are C_ab = P_a Q_b, C_ba = P_b Q_a of rank |I|,
/// and C = diag(C_aa, C_bb) + [P_a 0; 0 P_b] [0 Q_b; Q_a 0] is solved by Woodbury with the two
/// halves' own (recursive) solves and a 2|I| × 2|I| matrix S = [I, Q_b Y_b; Q_a Y_a, I],
/// Y_a = C_aa⁻¹ P_a, Y_b = C_bb⁻¹ P_b.
///
/// Typical steps of a formation: plan (the tree and its separators' equations I) → the caller
/// gathers G = X[J, J] and X at I (xJS, xSJ, xSS) → factor → planProduct; then solve and
/// gProduct as often as needed.
class CapacitanceTree {
 public:
  /// Capacitance orders beyond this are split (the dense leaves keep at most about this order).
  static constexpr int kLeafOrder = 72;
  /// Separators with more equations than this are not used (the split would not pay). 48 was
  /// too few where a long train's middle stood just past an abutment (the smallest front there
  /// between the middle wheelsets is larger; tests/tcl/test_split_abutment.tcl).
  static constexpr int kMaxSeparator = 96;
  /// Split points tried per node, from the middle outward (each a breadth-first search; 3 left a
  /// long train whose middle was at an abutment unsplit — no small separator there — and every
  /// formation took the full path: tests/tcl/test_split_abutment.tcl).
  static constexpr int kSplitTries = 16;

  /// The blocks of Ũ, Ṽ and the linear part's graph; both outlive this object.
  CapacitanceTree(const BlockFactors& factors, GraphSeparators& graph) : factors_(factors), graph_(graph) {}
  /// Buffers for |J| ≤ maxM, k ≤ maxK and blocks of ≤ maxGroups positions; `hierarchical`:
  /// splits may be planned (else every plan is one leaf).
  void reserve(int maxM, int maxK, int maxGroups, bool hierarchical);
  /// The tree for the current blocks: split at separators when `split`, else one leaf. J maps
  /// positions to equations; generation counts J's changes (a failed split search is not
  /// repeated for the same J).
  void plan(const std::vector<int>& J, long generation, bool split);
  bool oneLeaf() const { return hnodes_.size() == 1; }
  int leaves() const;
  /// The separators' equations I of the plan: X's columns there are needed too.
  const std::vector<int>& separatorEquations() const { return sepEqs_; }
  /// Room for the separators' equations of any plan.
  std::size_t separatorCapacity() const { return sepEqs_.capacity(); }
  /// The separators' equations of one plan together stay within this (0: no splits).
  int separatorBudget() const { return sepBudget_; }
  /// X[J, I], X[I, J], X[I, I] for all separator equations I, filled by the caller.
  Eigen::MatrixXd& xJS() { return sepJS_; }
  Eigen::MatrixXd& xSJ() { return sepSJ_; }
  Eigen::MatrixXd& xSS() { return sepSS_; }
  /// Factorise the plan with G (its top-left m × m); false when a leaf, an X[I, I] or an S is singular.
  bool factor(const Eigen::MatrixXd& G, int m);
  /// After factor: G q by the tree when every position of J is in one leaf's range.
  void planProduct();
  /// For the plan and an active set of m positions: true when every position is in exactly one
  /// leaf and each leaf's positions are one range [p0, p1) — then the factorisation and the tree
  /// product read G only within those ranges' diagonal blocks (the caller gathers no more).
  bool leafRanges(int m);
  /// After a true leafRanges: p0, p1 of each leaf, in the plan's order.
  void leafBounds(std::vector<int>& bounds) const;
  /// No tree product until the next planProduct (a new formation began).
  void resetProduct() { treeProduct_ = false; }
  /// w = Ũ C⁻¹ Ṽᵀ y (m-vectors).
  void solve(const Eigen::Ref<const Eigen::VectorXd>& y, Eigen::Ref<Eigen::VectorXd> w);
  /// y = G q (or y −= G q): by the tree after planProduct, else dense.
  void gProduct(const Eigen::Ref<const Eigen::VectorXd>& q, Eigen::Ref<Eigen::VectorXd> y, bool subtract);

 private:
  using FactorBlock = BlockFactors::Block;
  struct HNode {
    int b0, b1, c0, c1;      ///< blocks [b0, b1), capacitance columns [c0, c1)
    int p0 = 0, p1 = 0;      ///< positions [p0, p1) of J its blocks hold (when treeProduct_)
    int left = -1, right = -1;
    int lu = 0;              ///< index in leafLU_ (leaves) or sLU_ and xLU_ (internal nodes)
    int r = 0;               ///< separator size (internal nodes)
    int sepOff = 0;          ///< its equations: sepEqs_[sepOff, sepOff + r)
    std::size_t pa = 0, qa = 0, pb = 0, qb = 0, ya = 0, yb = 0, scratch = 0;  ///< offsets in pool_
  };
  struct NoSplit {
    long generation = -1;
    int b0 = -1, b1 = -1;
  };
  /// The node for blocks [b0, b1), split at a separator while its order exceeds kLeafOrder
  /// (depth < 0: one leaf whatever the order); returns its index in hnodes_.
  int buildTree(int b0, int b1, int depth);
  /// Factorise a node (children first) with thread t's scratch (0: the caller's, sized at
  /// reserve; others sized by factor); inTeam: called from a team job (a lone leaf's products
  /// go on the team only from outside). False when a leaf, X[I, I] or S is singular.
  bool factorNode(int node, int t, bool inTeam);
  /// A leaf's C and its LU; thread t's scratch; with shareBlocks (a call from outside the
  /// team) its blocks' products on the team.
  bool factorLeaf(int node, int t, bool shareBlocks);
  /// An internal node's join of its factorised halves: X[I, I]'s LU, P, Q and Y of each half,
  /// S and its LU; onTeam (from outside the team): the two halves' P, Q, Y as two team calls.
  bool joinHalves(int node, int t, bool onTeam);
  /// Rethrow (and clear) an error a team call stored.
  void raiseThreadError();
  /// X = C_node⁻¹ X in place (the node's rows of the capacitance system).
  void solveNode(int node, Eigen::Ref<Eigen::MatrixXd> X);
  Eigen::Map<Eigen::MatrixXd> poolMat(std::size_t off, int rows, int cols) { return {pool_.data() + off, rows, cols}; }

  const BlockFactors& factors_;
  GraphSeparators& graph_;
  const std::vector<int>* J_ = nullptr;  ///< the plan's active set
  long generation_ = -1;
  const Eigen::MatrixXd* G_ = nullptr;  ///< the factorised G (top-left m_ × m_)
  int m_ = 0;
  std::vector<HNode> hnodes_;
  std::vector<GraphSeparators::Separator> seps_;  ///< per node index, kept while it still separates
  GraphSeparators::Separator trySep_;
  std::vector<NoSplit> noSplit_;  ///< per node index: the J generation and blocks no separator was found for
  std::vector<int> sepEqs_, sideA_, sideB_;
  int sepBudget_ = 0;  ///< room for all separators' equations together
  std::vector<Eigen::PartialPivLU<Eigen::MatrixXd>> leafLU_, sLU_, xLU_;
  std::vector<double> pool_;
  std::size_t poolUsed_ = 0;
  Eigen::MatrixXd T_, cap_, gathered_, rowsT_;  ///< a leaf's T = G Ũ, C; G's columns / T's rows at a block
  // The halves of a split root on the worker team (docs/fe-core.md §5g): the other threads'
  // T, gathered and rowsT (grown to the leaves they meet), S and the X rows and columns of a
  // block (sized as the caller's), an error raised on one.
  struct LeafScratch {
    Eigen::MatrixXd T, gathered, rowsT, smat, xji, xij;
  };
  std::vector<LeafScratch> scratch_;
  std::vector<std::exception_ptr> threadError_;  ///< per thread: an error its calls raised
  Eigen::MatrixXd smat_, xji_, xij_;
  Eigen::MatrixXd sepJS_, sepSJ_, sepSS_;  ///< X[J, I], X[I, J], X[I, I] for all separators I
  Eigen::VectorXd t_, s_, gt_;
  bool treeProduct_ = false;
  std::vector<int> leafMark_;
};

}  // namespace wrisees
