#include "wrisees/Integrator.h"

#include <algorithm>
#include <cmath>

#include "wrisees/AnalysisModel.h"
#include "wrisees/Domain.h"
#include "wrisees/Error.h"
#include "ScopeTimer.h"

namespace wrisees {

void Integrator::start(AnalysisModel& m) {
  m.map.gatherCommitted(m.Uc, m.Vc, m.Ac);
  m.U = m.Uc;
  m.V = m.Vc;
  m.A = m.Ac;
}

void Integrator::commit(AnalysisModel& m) {
  // Condensed iterations leave nodes and vectors behind (docs/fe-core.md §5d): the vectors
  // are completed first; the nodes are pushed and committed in one pass unless an element
  // update needs them pushed before (then the domain commits them as usual).
  m.keepCommittedResidual();
  m.syncElementsForCommit();
  const bool nodesCommitted = m.syncAndCommitNodes();
  detail::ScopeTimer timer(m.times.commit);
  m.Uc = m.U;
  m.Vc = m.V;
  m.Ac = m.A;
  m.domain.commit(nodesCommitted);
  m.domain.record();
}

void Integrator::formTangent(AnalysisModel& m, TangentKind kind) {
  m.formAndFactor(c1_, c2_, c3_, kind);
}

void Integrator::formUnbalance(AnalysisModel& m) {
  m.formResidual(isTransient());
}

LoadControl::LoadControl(double dLambda, int Jd, double minLambda, double maxLambda)
    : dLambda_(dLambda), Jd_(Jd), min_(minLambda), max_(maxLambda) {}

void LoadControl::newStep(AnalysisModel& m, double) {
  // OpenSees: dLambda <- dLambda * Jd / (iterations of the last step), clipped.
  if (lastIterations > 0) {
    dLambda_ *= static_cast<double>(Jd_) / lastIterations;
    dLambda_ = std::clamp(dLambda_, std::min(min_, max_), std::max(min_, max_));
  }
  m.U = m.Uc;
  m.domain.time = m.domain.committedTime + dLambda_;
  m.domain.applyLoads(m.domain.time);
  m.pushPredictor(false);
}

void LoadControl::update(AnalysisModel& m) { m.applyCorrection(false, c1_, c2_, c3_); }

Newmark::Newmark(double gamma, double beta, Predictor p) : gamma_(gamma), beta_(beta), predictor_(p) {
  if (beta <= 0.0) throw InputError("integrator Newmark: beta must be > 0 for the displacement form");
}

void Newmark::newStep(AnalysisModel& m, double dt) {
  if (dt <= 0.0) throw InputError("analyze: a transient analysis needs a time step dt > 0");
  c1_ = 1.0;
  c2_ = gamma_ / (beta_ * dt);
  c3_ = 1.0 / (beta_ * dt * dt);
  // Predictor with the displacement kept (OpenSees Newmark::newStep), V and A from Newmark's
  // relations for it; or U extrapolated by dU = dt V and V, A from the same relations (the
  // corrector applied to dU) — docs/fe-core.md §4.
  m.U = m.Uc;
  m.V = (1.0 - gamma_ / beta_) * m.Vc + dt * (1.0 - 0.5 * gamma_ / beta_) * m.Ac;
  m.A = (1.0 - 0.5 / beta_) * m.Ac - m.Vc / (beta_ * dt);
  if (predictor_ != Predictor::Kept) {
    // in place, no temporary: U += dU, V += c2 dU, A += c3 dU with dU = dt Vc
    m.U.noalias() += dt * m.Vc;
    m.V.noalias() += c2_ * (dt * m.Vc);
    m.A.noalias() += c3_ * (dt * m.Vc);
  }
  // Averaged: dU gains dt^2 (Ac + A_{n-1}) / 4 when the state before the committed one is a
  // step of this dt back in the same numbering (else the extrapolated predictor: first step,
  // after sub-steps, after the model changed between analyze calls).
  if (predictor_ == Predictor::Averaged && builtPrev_ == m.builtVersion && aPrev_.size() == m.Ac.size() &&
      std::fabs((m.domain.committedTime - tPrev_) - dt) <= 1e-9 * dt) {
    const double q = 0.25 * dt * dt;
    m.U.noalias() += q * (m.Ac + aPrev_);
    m.V.noalias() += (c2_ * q) * (m.Ac + aPrev_);
    m.A.noalias() += (c3_ * q) * (m.Ac + aPrev_);
  }
  m.domain.time = m.domain.committedTime + dt;
  m.domain.applyLoads(m.domain.time);
  m.pushPredictor(true);
}

void Newmark::update(AnalysisModel& m) { m.applyCorrection(true, c1_, c2_, c3_); }

void Newmark::commit(AnalysisModel& m) {
  if (predictor_ == Predictor::Averaged) {
    aPrev_ = m.Ac;  // (no allocation once sized)
    tPrev_ = m.domain.committedTime;
    builtPrev_ = m.builtVersion;
  }
  Integrator::commit(m);
}

}  // namespace wrisees
