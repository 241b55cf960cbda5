#include "wrisees/AnalysisModel.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <stdexcept>
#include <string>

#include "wrisees/Domain.h"
#include "wrisees/Error.h"
#include "wrisees/WorkerPool.h"
#include "AnalysisModelDetail.h"

namespace wrisees {

using detail::sameBits;
using detail::ScopeTimer;

AnalysisModel::~AnalysisModel() {
  try {
    syncForQuery();
  } catch (const std::exception& e) {
    // A destructor cannot throw; say it, so that element states read later are not trusted.
    std::cerr << "WARNING analysis: the linear elements could not be brought up to date when the "
                 "analysis was removed (" << e.what() << "); their responses are stale\n";
  }
  domain.setElementSync(nullptr);
}

void AnalysisModel::syncForQuery() {
  if (domain.version() == builtVersion) syncNodes();
  if (lazy_ == Lazy::None) return;
  if (domain.version() == builtVersion) {
    syncElements();
    return;
  }
  for (auto& [tag, e] : domain.elements())
    if (e->isLinear()) e->update();
  ++elementPasses_;
  lazy_ = Lazy::None;
  syncValid_ = false;
}

void AnalysisModel::syncElementsForCommit() {
  // All-linear, or the low-rank path (nonlinear elements current) once the residual is formed
  // from the matrices: nothing needs the linear elements until they are read.
  if (lowRankEnabled_ && ((lazy_ == Lazy::AllElements && assembler.allLinear()) ||
                          (lazy_ == Lazy::LinearElements && residualKept_ && incrementalEligible()))) {
    ++lazyCommits_;
    return;
  }
  syncElements();
}

void AnalysisModel::setUp(const HandlerOptions& h, NumbererType n) {
  domain.setElementSync([this] { syncForQuery(); });
  if (builtVersion == domain.version()) return;
  syncForQuery();  // elements left for later by the old set-up (the flags are reset below)
  map.build(domain, h, n);
  elements.clear();
  for (auto& [tag, e] : domain.elements()) elements.push_back(e.get());
  rateElements_.clear();
  nonlinearElements_.clear();
  for (Element* e : elements) {
    if (e->dependsOnRates()) rateElements_.push_back(e);
    if (!e->isLinear()) nonlinearElements_.push_back(e);
  }
  const std::size_t nn = nonlinearElements_.size();
  concurrent_.clear();
  concurrent_.reserve(nn);
  concurrentBefore_.assign(nn, std::vector<Node*>());
  for (auto& b : concurrentBefore_) b.reserve(8);  // a WRI element's 3 active nodes, with room
  concurrentOk_.assign(nn, 0);
  concurrentIndex_.assign(nn, -1);
  lowRank_.discardPending();
  nodesStale_ = false;
  correction_ = Correction();
  syncValid_ = false;
  fullProduct_.clear();  // (before the new pattern: it may reuse the old one's memory)
  linearProducts_.clear();
  assembler.build(domain, map);
  const int neq = map.numEquations();
  for (Eigen::VectorXd* v :
       {&U, &V, &A, &Uc, &Vc, &Ac, &R, &dU, &rnl_, &Ur_, &Vr_, &Ar_, &Pr_, &P_, &dRate_, &dRateV_, &dRateA_})
    v->setZero(neq);
  lowRank_.attachState(&U, &V, &A);
  residualAtState_ = residualKept_ = linearMatricesBuilt_ = keptUsable_ = loadsAssembled_ = false;
  for (Eigen::VectorXd* v : {&Rc_, &Rcheck_}) v->setZero(neq);
  rnlKeptEq_.clear();
  rnlKeptVal_.clear();
  stepsSinceFull_ = 0;
  rnlSupport_.clear();
  rSupport_.clear();
  rnlValid_ = false;
  lazy_ = Lazy::None;
  residualForm_ = nextResidual_ = ResidualForm::Assembled;
  full_.resetPattern();
  factorValid_ = false;
  lowRankBuilt_ = false;
  builtVersion = domain.version();
}

void AnalysisModel::setSolver(std::unique_ptr<LinearSolver> s) {
  full_.setSolver(std::move(s));
  active_ = nullptr;
  factorValid_ = false;
  lowRankBuilt_ = false;
}

void AnalysisModel::setLowRankEnabled(bool on) {
  lowRankEnabled_ = on;
  full_.setConstantSPD(on);
  factorValid_ = false;
}

void AnalysisModel::pushTrial(bool withRates) {
  ScopeTimer timer(times.element);
  lowRank_.flushPending();
  map.refreshPrescribed(domain);
  map.setNodeTrial(U, withRates ? &V : nullptr, withRates ? &A : nullptr);
  nodesStale_ = false;
  for (Element* e : elements) e->update();
  ++elementPasses_;
  lazy_ = Lazy::None;
  correction_.exact = false;
  nextResidual_ = ResidualForm::Assembled;
  residualAtState_ = false;
  Usync_ = U;
  syncValid_ = true;
}

void AnalysisModel::pushPredictor(bool withRates) {
  const bool gChanged = map.refreshPrescribed(domain);
  // The kept residual is for the old prescribed values: not for this step's residuals.
  keptUsable_ = residualKept_ && !gChanged;
  residualAtState_ = false;
  nextResidual_ = ResidualForm::Assembled;
  // The first residual from the committed one: U and the prescribed values as at that residual,
  // the linear elements left for the commit (docs/fe-core.md §5b, "First residual of a step").
  loadsAssembled_ = false;  // the integrator applied this step's loads just before
  if (committedResidualUsable()) {
    // Kept U: the K term is zero. A predictor that moves U (extrapolated) adds it: the linear
    // elements' forces are affine in U as in V and A, so no linear element is updated either.
    predictorMovedU_ = !sameBits(U, Ur_);
    ScopeTimer timer(times.element);
    pushForShortcut(withRates, !assembler.allLinear());
    lazy_ = assembler.allLinear() ? Lazy::AllElements : Lazy::LinearElements;
    syncValid_ = false;
    correction_.exact = false;
    nextResidual_ = ResidualForm::FromCommitted;
    return;
  }
  if (!(syncValid_ && lazy_ == Lazy::None && !gChanged && sameBits(U, Usync_))) {
    pushTrial(withRates);
    return;
  }
  ScopeTimer timer(times.element);
  map.setNodeTrial(U, withRates ? &V : nullptr, withRates ? &A : nullptr);
  nodesStale_ = false;
  for (Element* e : rateElements_) e->update();
  correction_.exact = false;
}

void AnalysisModel::pushCorrection(bool withRates, double c1, double c2, double c3) {
  if (!(correction_.exact && !correction_.replaced && c1 == fc1_ && c2 == fc2_ && c3 == fc3_)) {
    pushTrial(withRates);
    return;
  }
  ScopeTimer timer(times.element);
  residualAtState_ = false;
  const bool full = !lowRankActive();
  pushForShortcut(withRates, !full);
  lazy_ = full ? Lazy::AllElements : Lazy::LinearElements;
  syncValid_ = false;
  correction_.exact = false;
  nextResidual_ = full ? ResidualForm::MatrixProduct : ResidualForm::ActiveSet;
}

void AnalysisModel::pushForShortcut(bool withRates, bool updateNonlinear) {
  if (condensed_) {
    // Only the nonlinear elements read nodes before the commit (§5d).
    nodesStale_ = true;
    staleRates_ = withRates;
    if (updateNonlinear) updateNonlinearFromState(withRates);
  } else {
    map.setNodeTrial(U, withRates ? &V : nullptr, withRates ? &A : nullptr);
    nodesStale_ = false;
    if (updateNonlinear) lowRank_.updateNonlinearElements();
  }
}

void AnalysisModel::syncNodes() {
  if (!nodesStale_ && !lowRank_.hasPending()) return;
  ScopeTimer timer(times.element);
  lowRank_.flushPending();
  if (!nodesStale_) return;
  map.setNodeTrial(U, staleRates_ ? &V : nullptr, staleRates_ ? &A : nullptr);
  nodesStale_ = false;
}

bool AnalysisModel::syncAndCommitNodes() {
  ScopeTimer timer(times.element);
  lowRank_.flushPending();
  if (!nodesStale_) return false;
  // Nodes are behind only between a predictor and its commit, inside one analyze step: the
  // domain cannot have changed (its map would be stale); never commit them silently wrong.
  if (domain.version() != builtVersion)
    throw std::logic_error("analysis: the model changed during a step while its nodes were behind");
  map.setNodeTrialAndCommit(U, staleRates_ ? &V : nullptr, staleRates_ ? &A : nullptr);
  nodesStale_ = false;
  return true;
}

void AnalysisModel::pushNodes(const std::vector<Node*>& nodes, bool withRates) {
  const bool pending = lowRank_.hasPending();
  const double cv = lowRank_.pendingCv(), ca = lowRank_.pendingCa();
  auto extra = [&](int eq) { return pending ? lowRank_.pendingAt(eq) : 0.0; };
  const Eigen::VectorXd* v = withRates ? &V : nullptr;
  const Eigen::VectorXd* a = withRates ? &A : nullptr;
  for (Node* n : nodes) map.setNodeTrial(*n, U, v, a, extra, cv, ca);
}

void AnalysisModel::updateUntilSettled(Element* e, bool withRates) {
  // The active nodes are those of the last update; an update that moves them (the wheel
  // crossing a rail node) read stale nodes: push the new ones and update again.
  bool settled = false;
  for (int pass = 0; pass < 4 && !settled; ++pass) {
    nodeScratch_.assign(e->activeNodes().begin(), e->activeNodes().end());
    pushNodes(nodeScratch_, withRates);
    e->update();
    settled = e->activeNodes() == nodeScratch_;
  }
  if (!settled) {
    // Never seen; the safe answer: every node current, the element updated from them.
    syncNodes();
    e->update();
  }
}

void AnalysisModel::updateNonlinearFromState(bool withRates) {
  WorkerPool& pool = WorkerPool::shared();
  concurrent_.clear();
  if (pool.threads() > 1)
    for (std::size_t k = 0; k < nonlinearElements_.size(); ++k) {
      concurrentIndex_[k] = -1;
      if (nonlinearElements_[k]->concurrentUpdate()) {
        concurrentIndex_[k] = static_cast<int>(concurrent_.size());
        concurrent_.push_back(nonlinearElements_[k]);
      }
    }
  if (concurrent_.size() < 2) {
    for (Element* e : nonlinearElements_) updateUntilSettled(e, withRates);
    return;
  }
  // §5g. The concurrent elements' active nodes are pushed first (a node's pushed values are the
  // same whichever element pushes it, so the order of pushes does not matter), then those
  // elements update on the team, each reading only its own nodes; then, in the elements'
  // order, the others update, and a concurrent one whose update moved its active nodes or
  // raised an error is done again here as above (the error then raised on this thread, as
  // without the team).
  for (std::size_t i = 0; i < concurrent_.size(); ++i) {
    const std::vector<Node*>& act = concurrent_[i]->activeNodes();
    concurrentBefore_[i].assign(act.begin(), act.end());
    pushNodes(concurrentBefore_[i], withRates);
  }
  auto task = [this](int i, int /*thread*/) {
    try {
      concurrent_[i]->update();
      concurrentOk_[i] = 1;
    } catch (...) {
      concurrentOk_[i] = 0;  // raised again below, on this thread
    }
  };
  pool.forEach(static_cast<int>(concurrent_.size()), task);
  for (std::size_t k = 0; k < nonlinearElements_.size(); ++k) {
    Element* e = nonlinearElements_[k];
    const int i = concurrentIndex_[k];
    if (i >= 0 && concurrentOk_[i] && e->activeNodes() == concurrentBefore_[i]) continue;
    updateUntilSettled(e, withRates);
  }
}

const Eigen::VectorXd& AnalysisModel::increment() {
  if (correction_.implicit && !correction_.formed) {
    lowRank_.expandLast(dU);
    correction_.formed = true;
  }
  return dU;
}

void AnalysisModel::applyCorrection(bool withRates, double c1, double c2, double c3) {
  if (correction_.implicit && !correction_.formed && !correction_.consumed && correction_.exact && c1 == fc1_ &&
      c2 == fc2_ && c3 == fc3_) {
    ScopeTimer timer(times.element);
    correction_.consumed = true;
    ++condensedCorrections_;
    lowRank_.addLastToPending(withRates ? c2 : 0.0, withRates ? c3 : 0.0);
    residualAtState_ = false;
    pushForShortcut(withRates, true);  // condensed_ holds: the solve left it implicit
    lazy_ = Lazy::LinearElements;
    syncValid_ = false;
    correction_.exact = false;
    nextResidual_ = ResidualForm::ActiveSet;
    return;
  }
  increment();
  {
    ScopeTimer timer(times.element);
    U += dU;
    if (withRates) {
      V += c2 * dU;
      A += c3 * dU;
    }
  }
  pushCorrection(withRates, c1, c2, c3);
}

void AnalysisModel::syncElements() {
  syncNodes();
  if (lazy_ == Lazy::None) return;
  ScopeTimer timer(times.element);
  if (lazy_ == Lazy::AllElements)
    for (Element* e : elements) e->update();
  else
    lowRank_.updateLinearElements();
  ++elementPasses_;
  lazy_ = Lazy::None;
  // The nonlinear elements were updated at this U by the correction, the linear ones now.
  Usync_ = U;
  syncValid_ = true;
}

void AnalysisModel::formAndFactor(double c1, double c2, double c3, TangentKind kind) {
  ScopeTimer timer(times.tangent);
  // A linear model with unchanged coefficients has an unchanged matrix: keep the factors.
  const bool constantMatrix = kind == TangentKind::Initial || assembler.allLinear();
  if (factorValid_ && constantMatrix && c1 == fc1_ && c2 == fc2_ && c3 == fc3_ && kind == fkind_)
    return;
  if (map.numEquations() == 0) throw InputError("the model has no free degrees of freedom");
  if (lowRankEnabled_ && !constantMatrix) {
    if (!lowRankBuilt_) {
      lowRank_.build(domain, map, assembler, full_.solver()->name);
      lowRankBuilt_ = true;
    }
    if (lowRank_.formAndFactor(c1, c2, c3, kind)) {
      active_ = &lowRank_;
      lowRankFormed_ = true;
      markFactored(c1, c2, c3, kind);
      return;
    }
    warnDecline();
  }
  active_ = &full_;
  try {
    full_.formAndFactor(c1, c2, c3, kind);
  } catch (...) {
    factorValid_ = false;
    throw;
  }
  markFactored(c1, c2, c3, kind);
}

void AnalysisModel::warnDecline() {
  // A run whose low-rank path stops being taken gets many times slower: say so once per reason.
  const LowRankStats& st = lowRank_.stats();
  if (!lowRankFormed_ || st.declines == 0 || st.lastDecline == warnedDecline_) return;
  warnedDecline_ = st.lastDecline;
  std::cerr << "WARNING: analysis: at time " << domain.time << " the low-rank update declined (" << st.lastDecline
            << "); such formations factorise the whole matrix, many times slower (docs/fe-core.md §5b; "
               "analysisStats lowRankDeclines)\n";
}

void AnalysisModel::markFactored(double c1, double c2, double c3, TangentKind kind) {
  factorValid_ = true;
  fc1_ = c1;
  fc2_ = c2;
  fc3_ = c3;
  fkind_ = kind;
}

void AnalysisModel::formResidual(bool dynamic) {
  const ResidualForm next = nextResidual_;
  nextResidual_ = ResidualForm::Assembled;  // a shortcut is taken once
  if (next == ResidualForm::FromCommitted) {
    formIncrementalResidual(dynamic, predictorMovedU_);
    return;
  }
  if (next == ResidualForm::MatrixProduct) {
    // dU is the exact solve's answer as it was applied (pushCorrection took the shortcut on it).
    ScopeTimer timer(times.residual);
    // On the worker team by rows (§5g), bit for bit R −= Aᵀ dU or R −= A dU on one thread.
    if (!fullProduct_.prepared()) fullProduct_.prepare({&assembler.matrix()});
    if (full_.matrixExactlySymmetric()) fullProduct_.subtractTransposed(dU, R);
    else fullProduct_.subtract({&dU}, R);
    residualForm_ = ResidualForm::MatrixProduct;
    residualAtState_ = true;
    return;
  }
  if (next == ResidualForm::ActiveSet) {
    // A x = r exactly, so r − A_lin x = rnl_old + B x_J: the new residual is that minus the old
    // nonlinear part plus the new one, on J and the nonlinear elements' equations only.
    ScopeTimer timer(times.residual);
    if (residualForm_ == ResidualForm::ActiveSet)
      for (int eq : rSupport_) R[eq] = 0.0;
    else
      R.setZero();
    rSupport_.clear();
    // The support must hold every equation written here, so that the next shortcut clears it:
    // J (whose formation may be older than the active segments, as in ModifiedNewton) and the old
    // and new nonlinear supports.
    lowRank_.addBlockProduct(R, rSupport_);
    for (int eq : rnlSupport_) {
      R[eq] -= rnl_[eq];
      rnl_[eq] = 0.0;
    }
    rSupport_.insert(rSupport_.end(), rnlSupport_.begin(), rnlSupport_.end());
    rnlSupport_.clear();
    lowRank_.addNonlinearResidual(dynamic, rnl_, rnlSupport_);
    for (int eq : rnlSupport_) R[eq] += rnl_[eq];
    rSupport_.insert(rSupport_.end(), rnlSupport_.begin(), rnlSupport_.end());
    residualForm_ = ResidualForm::ActiveSet;
    rnlValid_ = true;
    residualAtState_ = true;
    return;
  }
  if (dynamic && committedResidualUsable()) {
    formIncrementalResidual(true, true);
    return;
  }
  syncElements();
  ScopeTimer timer(times.residual);
  assembler.assembleResidual(R, dynamic, U);
  residualForm_ = ResidualForm::Assembled;
  residualAtState_ = true;
  stepsSinceFull_ = 0;
  for (int eq : rnlSupport_) rnl_[eq] = 0.0;
  rnlSupport_.clear();
  rnlValid_ = lowRankBuilt_ && lowRank_.applicable();
  if (rnlValid_) lowRank_.addNonlinearResidual(dynamic, rnl_, rnlSupport_);
  if (dynamic && keptUsable_ && incrementalEligible()) checkIncremental();
}

void AnalysisModel::solve() {
  ScopeTimer timer(times.solve);
  if (lowRankActive()) {
    // The residual's support, J's equations and the nonlinear elements' ones, is ≤ a few dozen.
    bool onJ = residualForm_ == ResidualForm::ActiveSet;
    for (std::size_t k = 0; onJ && k < rSupport_.size(); ++k) onJ = lowRank_.inActiveSet(rSupport_[k]);
    correction_ = Correction();
    if (onJ && condensed_) {
      // Condensed (§5d): the correction stays on the active equations until read.
      if (!lowRank_.solveOnActiveSetImplicit(R))
        throw StepFailure("system " + full_.solver()->name + ": the solution is not finite");
      correction_.implicit = true;
      correction_.exact = rnlValid_;
      return;
    }
    if (onJ) lowRank_.solveOnActiveSet(R, dU);
    else lowRank_.solve(R, dU);
    correction_.exact = rnlValid_;
  } else {
    correction_ = Correction();
    full_.solve(R, dU);
    // With every element linear, the factorised matrix is the tangent itself.
    correction_.exact = lowRankEnabled_ && full_.matrixCurrent() && assembler.allLinear();
  }
  // A failed step, not an error: the caller's retry (or the BPTS fallback) can still recover.
  if (!dU.allFinite()) throw StepFailure("system " + full_.solver()->name + ": the solution is not finite");
}

}  // namespace wrisees
