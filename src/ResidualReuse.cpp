// AnalysisModel, the reuse of residuals (docs/fe-core.md §5b, "First residual of a step" and
// "Residual from the matrices"): the committed residual kept, the next ones formed from it and the
// linear part's matrices, and their periodic check against a full assembly.
#include <cmath>
#include <cstdio>

#include "AnalysisModelDetail.h"
#include "wrisees/AnalysisModel.h"
#include "wrisees/Error.h"

namespace wrisees {

using detail::ScopeTimer;

bool AnalysisModel::committedResidualUsable() const {
  return keptUsable_ && stepsSinceFull_ < kFullResidualEvery && incrementalEligible();
}

bool AnalysisModel::incrementalEligible() const {
  return lowRankEnabled_ && (assembler.allLinear() || (lowRankBuilt_ && lowRank_.applicable() && rnlValid_));
}

void AnalysisModel::buildLinearMatrices() {
  // The linear elements' and nodal masses' K, C and M, nonzeros only (a fastener damps three
  // directions of its twelve DOFs; lumped masses are diagonal).
  linearParts_.build(domain, map, AssemblyPart::LinearOnly);
  linearParts_.assembleMatrix(0.0, 1.0, 0.0, TangentKind::Current);
  Clin_ = linearParts_.matrix();
  Clin_.prune(0.0);
  linearParts_.assembleMatrix(0.0, 0.0, 1.0, TangentKind::Current);
  Mlin_ = linearParts_.matrix();
  Mlin_.prune(0.0);
  linearParts_.assembleMatrix(1.0, 0.0, 0.0, TangentKind::Current);
  Klin_ = linearParts_.matrix();
  Klin_.prune(0.0);
  linearParts_ = Assembler();  // its pattern is not needed any more
  linearProducts_.prepare({&Klin_, &Clin_, &Mlin_});
  linearMatricesBuilt_ = true;
}

void AnalysisModel::keepCommittedResidual() {
  lowRank_.flushPending();
  residualKept_ = keptUsable_ = false;
  ++stepsSinceFull_;
  if (!(residualAtState_ && residualForm_ != ResidualForm::ActiveSet && incrementalEligible())) return;
  Ur_ = U;
  Vr_ = V;
  Ar_ = A;
  Rc_ = R;
  rnlKeptEq_.assign(rnlSupport_.begin(), rnlSupport_.end());
  rnlKeptVal_.resize(rnlKeptEq_.size());
  for (std::size_t k = 0; k < rnlKeptEq_.size(); ++k) rnlKeptVal_[k] = rnl_[rnlKeptEq_[k]];
  if (loadsAssembled_) Pr_ = P_;  // loads do not change within a step
  else assembler.assembleLoads(Pr_);
  residualKept_ = true;
}

void AnalysisModel::formIncrementalResidual(bool dynamic, bool withK) {
  ScopeTimer timer(times.residual);
  lowRank_.flushPending();  // U, V, A whole
  if (!linearMatricesBuilt_) buildLinearMatrices();
  // Linear elements' forces are affine in (U, V, A) with the Jacobians K, C, M they report
  // (the premise of §5b): R = R_c + (P − P_c) − K ΔU − C ΔV − M ΔA − rnl_c + rnl, with Δ from
  // the committed state — small increments, so the products carry little round-off.
  R = Rc_;
  if (!loadsAssembled_) {
    assembler.assembleLoads(P_);
    loadsAssembled_ = true;
  }
  R += P_;
  R -= Pr_;
  if (withK) dRate_ = U - Ur_;
  if (dynamic) {
    dRateV_ = V - Vr_;
    dRateA_ = A - Ar_;
  }
  // R −= K ΔU; R −= C ΔV; R −= M ΔA, by rows on the worker team (§5g), bit for bit one thread's.
  linearProducts_.subtract({withK ? &dRate_ : nullptr, dynamic ? &dRateV_ : nullptr, dynamic ? &dRateA_ : nullptr},
                           R);
  for (std::size_t k = 0; k < rnlKeptEq_.size(); ++k) R[rnlKeptEq_[k]] -= rnlKeptVal_[k];
  for (int eq : rnlSupport_) rnl_[eq] = 0.0;
  rnlSupport_.clear();
  if (!assembler.allLinear()) {
    lowRank_.addNonlinearResidual(dynamic, rnl_, rnlSupport_);
    for (int eq : rnlSupport_) R[eq] += rnl_[eq];
    rnlValid_ = true;
  }
  residualForm_ = ResidualForm::FromCommitted;
  residualAtState_ = true;
  ++(withK ? matrixResiduals_ : incrementalResiduals_);
}

void AnalysisModel::checkIncremental() {
  // Every kFullResidualEvery steps the residual is assembled from the elements: the one from
  // the committed residual and the matrices must be the same up to round-off. Its scale is that
  // of the terms summed (|R_c| + |P| + |R| and |K| |U| + |C| |V| + |M| |A| entry by entry): very
  // stiff members (a rigid-beam axle, EA/L ~ 1e14) make K U a difference of large numbers.
  // A real disagreement means an element claims isLinear() while its forces are not affine in
  // U, V, A: every step since the last check was solved with that element's wrong residual
  // and matrix (an all-linear model keeps one factorisation), so the committed state is already
  // wrong — an error, not a switch to the assembled residual.
  Rcheck_ = R;
  formIncrementalResidual(true, true);
  --matrixResiduals_;
  checkScale_ = Rc_.cwiseAbs() + P_.cwiseAbs() + Rcheck_.cwiseAbs();
  auto addAbsProduct = [&](const Eigen::SparseMatrix<double>& M, const Eigen::VectorXd& x) {
    for (int c = 0; c < M.outerSize(); ++c)
      for (Eigen::SparseMatrix<double>::InnerIterator it(M, c); it; ++it)
        checkScale_[it.row()] += std::abs(it.value() * x[c]);
  };
  addAbsProduct(Klin_, U);
  addAbsProduct(Clin_, V);
  addAbsProduct(Mlin_, A);
  Eigen::Index at = 0;
  const double scale = checkScale_.maxCoeff(), worst = (R - Rcheck_).cwiseAbs().maxCoeff(&at);
  R = Rcheck_;
  if (!(worst > kIncrementalTolerance * scale)) return;
  auto [node, dof] = map.equationOwner(static_cast<int>(at));
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "analysis: the linear elements' forces are not affine in U, V, A (the residual from their matrices "
                "differs by %.6g from the assembled one at node %d dof %d, %.1e of the summed terms' scale %.3g); an "
                "element reports isLinear() wrongly",
                worst, node, dof + 1, worst / scale, scale);
  throw NumericalError(buf);
}

}  // namespace wrisees
