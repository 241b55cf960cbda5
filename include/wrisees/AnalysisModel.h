// The state an analysis works on: DOF map, assembler, solver and the equation-level
// trial/committed vectors. Owns the reuse of symbolic and numeric factorisations.
#pragma once
#include <Eigen/Dense>
#include <memory>
#include <vector>

#include "wrisees/Assembler.h"
#include "wrisees/DofMap.h"
#include "wrisees/FullSystem.h"
#include "wrisees/LinearSolver.h"
#include "wrisees/LowRankSystem.h"
#include "wrisees/SharedProducts.h"
#include "wrisees/SolverOptions.h"

namespace wrisees {

class Domain;
class Element;

/// Wall time of the analysis phases, summed over the model's life (seconds). `element` is the
/// element state update (pushTrial), `residual` the residual assembly including the elements'
/// resisting forces, `tangent` the tangent formation with its factorisation, `solve` the solves.
struct TimeBreakdown {
  double element = 0, residual = 0, tangent = 0, solve = 0, commit = 0;
};

class AnalysisModel {
 public:
  /// The last condition estimate made (0: none yet).
  double lastCondition() const { return full_.lastCondition(); }
  explicit AnalysisModel(Domain& d) : domain(d) {}
  /// Leaves the domain's elements up to date (they may be read after the analysis is gone).
  ~AnalysisModel();
  AnalysisModel(const AnalysisModel&) = delete;
  AnalysisModel& operator=(const AnalysisModel&) = delete;

  /// (Re)build maps, pattern and symbolic factorisation if the domain changed.
  void setUp(const HandlerOptions& h, NumbererType n);
  void setSolver(std::unique_ptr<LinearSolver> s);
  LinearSolver* solver() { return full_.solver(); }

  /// Push U (and V, A) to the nodes and update every element.
  void pushTrial(bool withRates);
  /// Bring every element up to the nodes' trial state (before a commit or a full residual).
  void syncElements();
  /// The correction the next update applies: the last solve's answer, or what replaceCorrection
  /// wrote. A condensed iteration (docs/fe-core.md §5d) holds the answer on the active equations
  /// alone; this forms the whole vector (O(n·m)) when something reads it.
  const Eigen::VectorXd& increment();
  /// An algorithm's own correction (a line-search step, a Krylov-accelerated one): write it into
  /// the returned vector. It is not the solve's answer, so the next update takes no shortcut.
  Eigen::VectorXd& replaceCorrection() {
    correction_.replaced = true;
    correction_.implicit = false;
    return dU;
  }
  /// Apply the last correction as the integrator's update: U += dU, and with rates V += c2 dU,
  /// A += c3 dU; then as pushCorrection. A condensed correction is kept pending (added to the
  /// vectors at the step's end, §5d) and only the nonlinear elements' nodes see it.
  void applyCorrection(bool withRates, double c1, double c2, double c3);
  /// Add pending corrections to U, V, A and push the trial state to every node (before a
  /// commit, or anything that reads all nodes).
  void syncNodes();
  /// At the commit: add pending corrections, then push and commit every node in one pass when
  /// they were behind (true: the domain's commit must leave its nodes alone) — else false.
  bool syncAndCommitNodes();
  /// Condensed iterations (default on; `system … -fullIterations` turns them off, for
  /// comparison): the corrections after a step's first are kept on the active equations.
  void setCondensedIterations(bool on) { condensed_ = on; }
  bool condensedIterations() const { return condensed_; }
  /// Corrections applied in condensed form (for the measurements).
  long condensedCorrections() const { return condensedCorrections_; }
  /// Before the domain's commit: an all-linear model whose elements were not updated since
  /// the last exact correction leaves them so (they are brought up to date when read, through
  /// Domain::syncElements, or by the next full residual); everything else is synchronised.
  void syncElementsForCommit();
  /// Steps committed with the linear elements left for later (for the measurements).
  long lazyCommits() const { return lazyCommits_; }
  /// Passes that updated every element, or every linear one (the cost the shortcuts avoid).
  long elementPasses() const { return elementPasses_; }
  /// The last correction was exact on the whole matrix (every element linear, the factorised
  /// matrix the tangent): the residual at the corrected state is one product with that matrix.
  bool exactResidualShortcut() const { return nextResidual_ == ResidualForm::MatrixProduct; }
  /// Residuals formed from the linear part's matrices (for the measurements).
  long matrixResiduals() const { return matrixResiduals_; }
  /// The check's tolerance, relative to the largest entry of the summed terms' magnitudes
  /// (|R_c| + |P| + |R| + |K||U| + |C||V| + |M||A|: the round-off scale of the sum).
  static constexpr double kIncrementalTolerance = 1e-8;
  /// R was formed by the low-rank shortcut (on the active set alone): exact only as far as the
  /// last solve was, so a step is not accepted on it (docs/fe-core.md §5b).
  bool residualIsShortcut() const { return residualForm_ == ResidualForm::ActiveSet; }
  /// After a predictor (newStep): as pushTrial, but when the displacements and prescribed values
  /// are those every element was last updated with, only elements whose state depends on rates
  /// are updated (Newmark and LoadControl keep U in the predictor).
  void pushPredictor(bool withRates);
  /// Element states no longer match the last update (after a revert to the committed state).
  void invalidateElementSync() {
    syncValid_ = false;
    residualKept_ = false;
    // The nodes were reverted and U, V, A are about to be: pending corrections are for a
    // state that is gone.
    lowRank_.discardPending();
    nodesStale_ = false;
    correction_.implicit = false;
  }
  /// The step is being committed: keep R as the residual at the committed state when it is an
  /// accurate one, so that the next step's first residual can be formed from it
  /// (docs/fe-core.md §5b, "First residual of a step").
  void keepCommittedResidual();
  /// First residuals of a step formed from the committed one (for the measurements).
  long incrementalResiduals() const { return incrementalResiduals_; }
  /// Steps between full assemblies of the first residual (bounds the round-off carried over).
  static constexpr int kFullResidualEvery = 100;
  /// Form c1*K + c2*C + c3*M and factorise it, reusing the last factorisation when the
  /// model is linear and the coefficients are unchanged. With few nonlinear DOFs the linear
  /// part is factorised once and the rest solved by a low-rank update (docs/fe-core.md §5b).
  /// Throws NumericalError if singular.
  void formAndFactor(double c1, double c2, double c3, TangentKind kind);
  /// Solve A dU = R with the current factorisation (the correction: increment()).
  void solve();
  /// R = P - F (static) or P - F - C V - M A (dynamic) at the trial state.
  void formResidual(bool dynamic);
  TimeBreakdown times;
  void invalidateFactorization() {
    factorValid_ = false;
    full_.invalidate();
    lowRank_.invalidate();
  }
  /// Full factorisations of A (the low-rank path counts its own in lowRankStats()).
  int factorizations() const { return full_.factorizations(); }
  /// Allow the low-rank update (default on; `system … -fullFactor` turns it off).
  void setLowRankEnabled(bool on);
  bool lowRankEnabled() const { return lowRankEnabled_; }
  /// Take the nonlinear element blocks on their tangent subspaces (default on; `system …
  /// -wholeBlocks` turns it off, for comparison).
  void setLowRankSubspaces(bool on) {
    lowRank_.setUseSubspaces(on);
    factorValid_ = false;
  }
  /// Split a large capacitance matrix at separators of the linear part (default on; `system …
  /// -denseCapacitance` factorises it whole, for comparison; docs/fe-core.md §5f).
  void setLowRankSplit(bool on) {
    lowRank_.setSplit(on);
    factorValid_ = false;
  }
  /// All four switches at once (the `system` command's options).
  void setSolverOptions(const SolverOptions& o) {
    setLowRankEnabled(o.lowRank);
    setLowRankSubspaces(o.subspaces);
    setCondensedIterations(o.condensed);
    setLowRankSplit(o.splitCapacitance);
  }
  const LowRankStats& lowRankStats() const { return lowRank_.stats(); }

  Domain& domain;
  std::vector<Element*> elements;  ///< cached from the domain map at set-up
  DofMap map;
  Assembler assembler;
  Eigen::VectorXd U, V, A, Uc, Vc, Ac, R;
  int builtVersion = -1;

 private:
  /// After a correction U += dU (V += c2 dU, A += c3 dU): when dU is the last solve's exact answer
  /// at the current coefficients (c1, c2, c3), only the nonlinear elements are updated and the
  /// next residual is a shortcut (docs/fe-core.md §5b); otherwise as pushTrial.
  void pushCorrection(bool withRates, double c1, double c2, double c3);
  Eigen::VectorXd dU;
  /// How a residual is formed (docs/fe-core.md "One Newton step, as a state diagram").
  enum class ResidualForm {
    Assembled,      ///< from every element
    FromCommitted,  ///< the kept committed residual and the linear part's matrices (§5b)
    MatrixProduct,  ///< all-linear, after an exact full solve: R − A x
    ActiveSet,      ///< after an exact low-rank solve: on J and the nonlinear equations, zero elsewhere
  };
  ResidualForm residualForm_ = ResidualForm::Assembled;  ///< how R was formed
  ResidualForm nextResidual_ = ResidualForm::Assembled;  ///< the shortcut the last push left, if any
  bool predictorMovedU_ = false;  ///< the predictor left U other than at the kept residual (its K term)
  /// Which elements an exact correction left behind their nodes (brought up by syncElements).
  enum class Lazy { None, LinearElements, AllElements };
  Lazy lazy_ = Lazy::None;
  /// The last solve's answer and what became of it: the shortcuts after a correction rest on its
  /// being applied exactly as the solve gave it.
  struct Correction {
    bool exact = false;     ///< x = A⁻¹ R at the factorised coefficients (rnl_ R's nonlinear part), not applied yet
    bool implicit = false;  ///< held on J's cached columns (a condensed solve, §5d), not in dU
    bool formed = false;    ///< ... and dU now holds it (someone read it)
    bool consumed = false;  ///< ... and it was applied in condensed form
    bool replaced = false;  ///< an algorithm wrote dU (replaceCorrection)
  };
  Correction correction_;
  /// The model qualifies for the incremental first residual: every element linear or in the
  /// low-rank update's nonlinear set (whose part of R is tracked in rnl_).
  bool incrementalEligible() const;
  /// The kept committed residual may start this step's residuals (prescribed values unchanged,
  /// not yet time for an assembled one).
  bool committedResidualUsable() const;
  void buildLinearMatrices();
  /// R = R_c + (P − P_c) − K_lin (U − U_c) − C_lin (V − V_c) − M_lin (A − A_c) − rnl_c + rnl
  /// (the K term only withK: a predictor that keeps U needs none).
  void formIncrementalResidual(bool dynamic, bool withK = false);
  /// At an assembled residual: the incremental one at the same state must agree.
  void checkIncremental();
  /// The current factorisation is for (c1, c2, c3, kind).
  void markFactored(double c1, double c2, double c3, TangentKind kind);
  // The two strategies (docs/fe-core.md §5): the low-rank one when allowed and applicable, else
  // the full one; active_ is the one holding the current factorisation.
  FullSystem full_{assembler, map, elements, U, Uc};
  LowRankSystem lowRank_;
  SystemStrategy* active_ = nullptr;
  bool lowRankActive() const { return active_ == &lowRank_; }
  bool lowRankEnabled_ = true;
  bool lowRankBuilt_ = false;
  bool factorValid_ = false;
  // Residual on the active set (§5b): after an exact low-rank correction the linear part of the
  // residual is known in closed form, R = (B x)_J − rnl_old + rnl_new, zero elsewhere.
  bool rnlValid_ = false;         ///< rnl_ is the nonlinear part of the current R
  // All-linear models: after an exact full solve R_new = R − A x (one sparse product), and the
  // elements are updated once before the commit instead of every iteration.
  Eigen::VectorXd rnl_;
  // Condensed iterations (§5d): nodes behind U, V, A (pending parts included) until syncNodes.
  bool condensed_ = true;
  bool nodesStale_ = false, staleRates_ = false;
  long condensedCorrections_ = 0;
  std::vector<Element*> nonlinearElements_;
  std::vector<Node*> nodeScratch_;
  // The nonlinear elements updated on the worker team (§5g): their active nodes before the
  // update, and whether it returned; sized at set-up, so a Newton iteration allocates nothing.
  std::vector<Element*> concurrent_;
  std::vector<std::vector<Node*>> concurrentBefore_;
  std::vector<char> concurrentOk_;
  std::vector<int> concurrentIndex_;  ///< per nonlinear element: its index in concurrent_, or -1
  /// Push these nodes' trial state from U, V, A and the pending corrections (§5d).
  void pushNodes(const std::vector<Node*>& nodes, bool withRates);
  /// One element's update until its active nodes stay put (pushing them first each time).
  void updateUntilSettled(Element* e, bool withRates);
  /// The node push of the shortcut paths (a kept predictor, an exact correction): with
  /// condensed iterations only the nonlinear elements' nodes, else every node; then those
  /// elements are updated when updateNonlinear.
  void pushForShortcut(bool withRates, bool updateNonlinear);
  /// Push the nonlinear elements' active nodes (pending parts included) and update those
  /// elements; again for an element whose active nodes moved in its update.
  void updateNonlinearFromState(bool withRates);
  // Incremental first residual: R at the last commit and the state and loads it was formed at.
  bool residualAtState_ = false;   ///< R was formed at the current U, V, A (no push since)
  bool residualKept_ = false;      ///< Rc_ etc. hold an accurate committed residual
  bool linearMatricesBuilt_ = false;
  bool loadsAssembled_ = false;  ///< P_ holds this step's nodal loads
  int stepsSinceFull_ = 0;
  long incrementalResiduals_ = 0;
  long lazyCommits_ = 0;
  long elementPasses_ = 0;
  const char* warnedDecline_ = "";  ///< the low-rank decline last warned about
  bool lowRankFormed_ = false;      ///< a formation of this analysis went through the update
  void warnDecline();
  long matrixResiduals_ = 0;
  bool keptUsable_ = false;  ///< residualKept_ and the prescribed values unchanged since
  Eigen::VectorXd Rc_, Rcheck_, checkScale_;
  std::vector<int> rnlKeptEq_;     ///< the nonlinear part of R_c, by equation
  std::vector<double> rnlKeptVal_;
  Eigen::SparseMatrix<double> Klin_;
  /// Domain::syncElements' hook: the model's lists while they match the domain, else the
  /// domain's own linear elements (an element removed since set-up is gone from the lists).
  void syncForQuery();
  Eigen::VectorXd Ur_, Vr_, Ar_, Pr_, P_, dRate_, dRateV_, dRateA_;
  Eigen::SparseMatrix<double> Clin_, Mlin_;
  SharedProducts linearProducts_;  ///< K_lin, C_lin, M_lin (the residual from the matrices)
  SharedProducts fullProduct_;     ///< the assembler's matrix (the residual after an exact solve)
  Assembler linearParts_;
  Eigen::VectorXd Usync_;  ///< U of the last update of every element
  bool syncValid_ = false;
  std::vector<Element*> rateElements_;  ///< elements with dependsOnRates()
  std::vector<int> rnlSupport_, rSupport_;
  double fc1_ = 0, fc2_ = 0, fc3_ = 0;
  TangentKind fkind_ = TangentKind::Current;
};

}  // namespace wrisees
