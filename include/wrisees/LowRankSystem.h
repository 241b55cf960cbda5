// Exact Newton solves through the few nonlinear DOFs: the linear elements' part A_lin of the
// effective matrix is factorised once per (c1, c2, c3), and A = A_lin + U B Uᵀ is solved by Woodbury.
#pragma once
#include <Eigen/Dense>
#include <memory>
#include <string>
#include <vector>

#include "wrisees/Assembler.h"
#include "wrisees/GraphSeparators.h"
#include "wrisees/LinearSolver.h"
#include "wrisees/SystemStrategy.h"
#include "wrisees/lowrank/BlockFactors.h"
#include "wrisees/lowrank/CapacitanceTree.h"
#include "wrisees/lowrank/ColumnCache.h"
#include "wrisees/lowrank/LinearPartFactor.h"
#include "wrisees/lowrank/PendingCorrections.h"

namespace wrisees {

class Domain;
class DofMap;
class Element;

struct LowRankStats {
  long formations = 0;            ///< tangent formations solved through the low-rank update
  long linearFactorizations = 0;  ///< numeric factorisations of the linear part
  long columnSolves = 0;          ///< columns A_lin⁻¹ e_j computed (cached while in use)
  int activeEquations = 0;        ///< |J| at the last formation
  int capacitanceSize = 0;        ///< k, the capacitance matrix's order, at the last formation
  long subspaceBlocks = 0;        ///< element blocks taken on their tangent subspace
  long wholeBlocks = 0;           ///< element blocks taken whole (no exact subspace)
  long shiftedFactorizations = 0; ///< of which with the diagonal shift (singular linear part)
  double linearCondition = 0.0;   ///< 1-norm condition estimate of the last linear part
  long combinationSolves = 0;     ///< column combinations formed by a solve (kColumnsPerSolve)
  int capacitanceLeaves = 0;      ///< dense diagonal blocks of the capacitance solve (§5f; 1: one LU)
  int separatorEquations = 0;     ///< Σ of the separators' sizes at the last formation (§5f)
  long hierarchicalFormations = 0;///< formations whose capacitance matrix was split (§5f)
  long declines = 0;              ///< formations declined to the full path after the build
  // Where a formation's time goes (wall seconds, since the build; docs/fe-core.md §5b):
  double blockSeconds = 0.0;       ///< J, the elements' tangents and their blocks' factors
  double columnSeconds = 0.0;      ///< A_lin's factorisation and the new columns of A_lin⁻¹
  double capacitanceSeconds = 0.0; ///< the plan, G's gather and the capacitance factorisation
  const char* lastDecline = "";   ///< why the last one was (a fixed text)
};

/// docs/fe-core.md §5b. With J the equations the nonlinear elements' active segments touch
/// (m = |J|, 18 per WRI element), B the m×m sum of their c1 K + c2 C + c3 M written as
/// B = Ũ Ṽᵀ (m×k factors, from each element's tangent subspace: k = 12 per WRI element),
/// Z = A_lin⁻¹ E_J (the unit columns of J) and G = Z[J, :]:
///   x = y − Z Ũ s,  y = A_lin⁻¹ r,  (I_k + Ṽᵀ G Ũ) s = Ṽᵀ y_J,
/// which is A⁻¹ r exactly (Woodbury with non-square factors; B may be singular).
/// det A = det A_lin · det(I + Ṽᵀ G Ũ), so a singular capacitance matrix means a singular A.
/// When A_lin itself is singular (a static wheel held only by its contact), δ·I is moved from B to
/// A_lin on the equations every segment of a nonlinear element touches (the wheel node): the
/// split changes, A does not.
class LowRankSystem : public SystemStrategy {
 public:
  /// Linear-part assembly, the nonlinear elements' segment terms (taken from the full
  /// assembler `all`, which must outlive this build), and a solver of the same `system` kind.
  void build(Domain& d, const DofMap& map, const Assembler& all, const std::string& solverName);
  /// Nonlinear elements present, on few enough equations for the update to pay.
  bool applicable() const { return applicable_; }
  /// Prepare the solve of A = c1 K + c2 C + c3 M. False when this formation has to take the full
  /// factorisation instead (linear part singular or indefinite for this solver, capacitance matrix
  /// singular, a symmetric solver with a nonsymmetric nonlinear block): the full path then
  /// factorises A and reports exactly what it would report without this method.
  bool formAndFactor(double c1, double c2, double c3, TangentKind kind) override;
  /// x = A⁻¹ r with the last successful formation.
  void solve(const Eigen::VectorXd& r, Eigen::VectorXd& x) override;
  /// The same for an r that is zero outside J (no triangular solves: y = Z r_J).
  void solveOnActiveSet(const Eigen::VectorXd& r, Eigen::VectorXd& x);
  /// The same, leaving x implicit (docs/fe-core.md §5d): x = Σ_a q_a Z e_a over J, with x_J and
  /// B x_J formed (what the shortcut residual needs) but not the n-vector. False when q is
  /// not finite (a diverging iterate).
  bool solveOnActiveSetImplicit(const Eigen::VectorXd& r);
  /// The whole x of the last implicit solve.
  void expandLast(Eigen::VectorXd& x) const;
  /// U += x, V += cv x, A += ca x for the last implicit solve, kept as coefficients of Z's
  /// columns until flushPending (the vectors given to attachState; V, A when non-zero cv, ca).
  void addLastToPending(double cv, double ca);
  /// The pending part of U at equation eq (V's is pendingCv() times it, A's pendingCa()).
  double pendingAt(int eq) const { return pending_.at(eq, pos_[eq]); }
  double pendingCv() const { return pending_.cv(); }
  double pendingCa() const { return pending_.ca(); }
  bool hasPending() const { return !pending_.empty(); }
  /// Add the pending increments into U, V, A (O(n) per pending column).
  void flushPending() { pending_.flush(); }
  /// Forget them (the state they were for was reverted).
  void discardPending() { pending_.discard(); }
  /// Where pending increments go: the analysis' equation vectors.
  void attachState(Eigen::VectorXd* U, Eigen::VectorXd* V, Eigen::VectorXd* A) { pending_.attachState(U, V, A); }
  /// True when equation eq is in the active set J of the last formation.
  bool inActiveSet(int eq) const { return pos_[eq] >= 0; }
  /// After a solve x = A⁻¹ r: R = r + (B x_J on J) − A x is what the residual's linear part
  /// becomes; this adds B_true x_J (B without the shift) into R on J (docs/fe-core.md §5b) and
  /// appends J's equations to support.
  void addBlockProduct(Eigen::VectorXd& R, std::vector<int>& support) const;
  /// The nonlinear elements' contribution to the residual (−F scattered, as the assembler does),
  /// added into rnl; the equations touched are appended to support.
  /// Each equation is appended to support once (the callers pass an empty one).
  void addNonlinearResidual(bool dynamic, Eigen::VectorXd& rnl, std::vector<int>& support) const;
  /// Recompute the trial state of the nonlinear elements only.
  void updateNonlinearElements() const;
  /// Recompute the trial state of the linear elements only.
  void updateLinearElements() const;
  /// Drop the linear factorisation (the matrices may have changed).
  void invalidate() override;
  const LowRankStats& stats() const { return stats_; }
  /// Take each element block on its tangent subspace when the element gives one that holds
  /// (default); off: every block whole, k = Σ segment sizes (for comparison).
  void setUseSubspaces(bool on) { useSubspaces_ = on; }
  /// Split a capacitance matrix of order beyond kLeafOrder where the linear part's graph has a
  /// separator (default); off: one dense LU whatever the order (for comparison; §5f).
  void setSplit(bool on) { split_ = on; }

  /// An element's subspace is used when it reproduces the block to this relative accuracy
  /// (max-norm; the CTS does to round-off, ~1e-16).
  static constexpr double kSubspaceTolerance = 1e-12;

  /// Beyond this many columns, a combination of Z's columns (the first solve of a step, the
  /// pending increments) is formed by one more solve with A_lin instead of reading them.
  static constexpr int kColumnsPerSolve = 48;
  /// Capacitance orders beyond this are split at a separator of the linear part's graph
  /// (docs/fe-core.md §5f); the dense diagonal blocks keep at most about this order.
  static constexpr int kLeafOrder = CapacitanceTree::kLeafOrder;
  /// Separators with more equations than this are not used (the split would not pay).
  static constexpr int kMaxSeparator = CapacitanceTree::kMaxSeparator;
  /// Largest m this method takes on with one dense capacitance LU (beyond it the dense work
  /// outgrows a refactorisation).
  static constexpr int kMaxEquations = 600;
  /// Largest m with the split (§5f; 128 wheels, a sixteen-car train, m = 2304 — at 1200 the
  /// sixteen cars took the full path, ~60 s a step against 0.13 s): a formation beyond
  /// kMaxEquations whose capacitance matrix cannot be split is factorised by one dense LU
  /// while its order k ≤ kMaxUnsplitOrder, else it takes the full path.
  static constexpr int kMaxSplitEquations = 2400;
  /// One dense LU of the capacitance matrix beyond kMaxEquations, where no split is found: at
  /// k = 1200 about 0.6 Gflop (~0.1 s), against seconds for refactorising a model with that
  /// many nonlinear equations (8 cars: 30 000 equations, ~1 s a KLU refactorisation).
  static constexpr int kMaxUnsplitOrder = 1200;
  /// Condition estimate of the last linear factorisation attempted (0: none).
  double linearCondition() const { return factor_.condition(); }

 private:
  // build()'s steps
  void collectNonlinear(Domain& d, const Assembler& all);
  void orderAlongGraph(Domain& d, const DofMap& map, bool manyElements);
  void sizeBuffers();
  void sizeColumnCache();
  using Term = Assembler::VecScatter;
  struct NonlinearElement {
    Element* element;
    std::vector<const std::vector<Term>*> segments;  ///< each segment's terms (the assembler's)
    int size;  ///< DOFs of a segment
    /// Per segment: indices into its terms grouped by equation (one group per distinct equation).
    std::vector<std::vector<std::vector<int>>> groups;
    std::vector<int> common;  ///< its equations in every segment (the wheel node), sorted
    const std::vector<Term>& active() const { return *segments[element->activeSegment()]; }
    const std::vector<std::vector<int>>& activeGroups() const { return groups[element->activeSegment()]; }
  };
  bool factorLinear(double c1, double c2, double c3);
  void ensureColumns();
  void clearColumns();

  /// factor_.factorize, with the condition it estimated (if any) in the stats.
  bool factorAny(const Eigen::SparseMatrix<double>& A);

  Assembler linear_;
  LinearPartFactor factor_;
  std::vector<NonlinearElement> nonlinear_;
  std::vector<int> alwaysActive_;  ///< equations in every segment of a nonlinear element
  double shift_ = 0.0;             ///< δ added to A_lin (and taken from B) on alwaysActive_
  int neq_ = 0, maxM_ = 0;
  mutable std::vector<char> inSupport_;  ///< addNonlinearResidual's marks (all 0 between calls)
  bool applicable_ = false;
  const char* notApplicable_ = "";  ///< why not, when not (a fixed text)

  // The linear factorisation and the coefficients it is for; a failed one is remembered so that
  // a static stage with a singular linear part (a wheel held only by its contact) tries once.
  bool linValid_ = false, linFailed_ = false;
  double lc1_ = 0, lc2_ = 0, lc3_ = 0;

  // Active set J and its blocks; all buffers sized at build for the largest m.
  std::vector<int> J_, pos_;  ///< pos_[eq]: index of eq in J, -1 if absent
  int m_ = 0;
  Eigen::MatrixXd B_, G_, work_;
  Eigen::VectorXd yJ_, xJ_, w_, bx_;  ///< bx_: B_true x_J of the last solve
  std::vector<int> shiftPos_;         ///< positions in J of the shifted equations
  // Ũ and Ṽ by block (the element blocks' factors and the shift).
  using FactorBlock = BlockFactors::Block;
  BlockFactors factors_;
  int maxK_ = 0;
  bool useSubspaces_ = true;
  bool split_ = true;
  std::vector<Element*> linearElements_;
  /// Append an element block W = L Rᵀ (L, R: size × kc, local DOFs) as a block of Ũ, Ṽ.
  void appendFactors(const NonlinearElement& ne, const Eigen::Ref<const Eigen::MatrixXd>& L,
                     const Eigen::Ref<const Eigen::MatrixXd>& R);
  /// Append the shift −δ I on the element's always-active equations (those not shifted yet).
  void appendShift(const NonlinearElement& ne);
  std::vector<char> shiftSeen_;  ///< per position in J: shifted already in this formation
  /// Append an element block whole: its matrix on its equations, V_b = I.
  void appendWhole(const NonlinearElement& ne, const Eigen::Ref<const Eigen::MatrixXd>& W);
  // formAndFactor()'s steps
  /// An element block's matrix and its factors before they are appended (formBlock): W, and
  /// (left, basis) as (L, Q) in the rows form or (basis, left) as (Ũ, Ṽ) in the columns form.
  struct BlockWork {
    enum class Form { Zero, Rows, Columns, Whole };
    Eigen::MatrixXd elem, basis, left, right;
    Form form = Form::Zero;
    int kc = 0;
    char ready = 0;  ///< formed on the team in this formation
  };
  /// The elements that may form their tangents at once do so on the worker team, with their
  /// blocks' factors, each into its own BlockWork (§5g).
  void prepareBlocks(double c1, double c2, double c3, TangentKind kind);
  std::vector<int> teamBlocks_;          ///< nonlinear_ indices formed on the team
  std::vector<BlockWork> blockWork_;     ///< per nonlinear element, sized at build
  BlockWork serialWork_;                 ///< the calling thread's, for the others
  void formBlock(const NonlinearElement& ne, double c1, double c2, double c3, TangentKind kind,
                 BlockWork& w) const;
  void assembleActiveSet();
  void appendElementBlock(const NonlinearElement& ne, double c1, double c2, double c3, TangentKind kind,
                          bool checkSymmetry);
  void appendShiftBlock(bool shiftByElement);
  bool planCapacitance();
  bool factorPlanned();
  /// G = Z[J, J], gathered again where J changed; under a split with one range of positions
  /// per leaf only the leaves' diagonal blocks (all the split reads, §5f).
  void gatherActiveSet();
  /// G's diagonal blocks over the position ranges gBounds_, whole.
  void gatherBlocks();
  std::vector<int> oldJ_, changed_;  ///< J before this formation; positions changed since
  bool gValid_ = false;              ///< G holds the last formation's J in gBounds_' diagonal blocks
  std::vector<int> gBounds_, newBounds_;  ///< ranges p0, p1 of G gathered ({0, m}: all); this plan's
  long jGeneration_ = 0;  ///< counts the formations that changed J
  /// bx_ = B_true x_J.
  void blockProduct(const Eigen::Ref<const Eigen::VectorXd>& xJ);

  // The capacitance solve (docs/fe-core.md §5f): the blocks ordered along the linear part's
  // level structure (order_), split at its separators when there are many.
  GraphSeparators graph_;
  bool hierarchical_ = false;      ///< more elements than one leaf holds: order and split
  std::vector<int> order_;         ///< nonlinear_ indices along the bridge (J and blocks follow it)
  std::vector<double> orderKey_;
  /// Per equation: its node's position along the largest component's principal axis (§5f).
  std::vector<double> eqPosition_;
  /// order_ along the largest component's principal axis (one end of the bridge to the other).
  void orderElements();
  CapacitanceTree tree_{factors_, graph_};
  std::vector<int> gatheredSeps_;  ///< the separators whose X rows and columns the tree holds
  void gProduct(const Eigen::Ref<const Eigen::VectorXd>& q, Eigen::Ref<Eigen::VectorXd> y, bool subtract) {
    tree_.gProduct(q, y, subtract);
  }

  // The last implicit solve: its coefficients and the Z slots they multiply.
  std::vector<double> lastQ_;
  std::vector<int> lastSlot_;
  int lastM_ = 0;
  Eigen::VectorXd lastXJ_;  ///< its x_J = G q
  long lastGeneration_ = -1;
  Eigen::VectorXd combination_;  ///< r − E_J w for a solve with many columns

  ColumnCache columns_;
  PendingCorrections pending_{columns_, factor_, stats_.combinationSolves};

  LowRankStats stats_;
};

}  // namespace wrisees
