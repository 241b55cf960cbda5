#include "wrisees/Analysis.h"

#include <algorithm>
#include <iostream>

#include "wrisees/Domain.h"
#include "wrisees/EigenSolver.h"
#include "wrisees/Error.h"

namespace wrisees {

Analysis::Analysis(Domain& d, bool transient, HandlerOptions h, NumbererType n)
    : domain_(d), transient_(transient), handler_(h), numberer_(n), model_(d) {}

void Analysis::setSolver(std::unique_ptr<LinearSolver> s) { model_.setSolver(std::move(s)); }

void Analysis::setAlgorithm(std::unique_ptr<Algorithm> a) { algorithm_ = std::move(a); }

void Analysis::ensureSetUp() {
  const int before = model_.builtVersion;
  model_.setUp(handler_, numberer_);
  if (!model_.solver()) model_.setSolver(makeLinearSolver("ProfileSPD"));
  if (!test_)
    test_ = std::make_unique<ConvergenceTest>(ConvergenceTest::Kind::NormUnbalance, 1e-6, 25, 0,
                                              2.0, 1.7e307);
  if (!algorithm_)
    algorithm_ = std::make_unique<NewtonAlgorithm>(NewtonAlgorithm::Tangent::Current, false, false);
  if (!integrator_) {
    if (transient_) integrator_ = std::make_unique<Newmark>(0.5, 0.25);
    else integrator_ = std::make_unique<LoadControl>(1.0, 1, 1.0, 1.0);
  }
  if (before != model_.builtVersion) algorithm_->reset();
}

int Analysis::analyze(int n, double dt) {
  ensureSetUp();
  if (transient_ && !integrator_->isTransient())
    throw InputError("analyze: the transient analysis has a static integrator");
  if (!transient_ && integrator_->isTransient())
    throw InputError("analyze: the static analysis has a transient integrator (use LoadControl)");
  // The model's list (the domain's elements as of the set-up just made), not the domain's map:
  // scripts call `analyze 1` once a step, and walking the map cost 2.5 % of a vehicle's run.
  for (Element* e : model_.elements) e->startAnalysis(transient_, domain_.committedTime);
  integrator_->start(model_);
  // Switch every element to (or back from) its reference tangent; true if any has one.
  auto useReference = [&](bool on) {
    bool any = false;
    for (Element* e : model_.elements) any = e->useReferenceTangent(on) || any;
    return any;
  };
  for (int step = 0; step < n; ++step) {
    int rc;
    bool redone = false;
    std::string why;
    for (;;) {
      try {
        integrator_->newStep(model_, dt);
        rc = algorithm_->solveStep(model_, *integrator_, test_.get());
      } catch (const StepFailure& e) {
        rc = -3;
        why = e.what();
      } catch (...) {
        if (redone) useReference(false);
        domain_.revertToLastCommit();
        model_.invalidateElementSync();
        integrator_->start(model_);
        domain_.flushRecorders();
        throw;
      }
      if (rc < 0 && !redone && useReference(true)) {
        // Redo the step from the committed state with the reference tangent.
        ++stats_.fallbackSteps;
        stats_.abandonedIterations += std::max(0, test_->iterations() - 1);  // the test counts one ahead
        domain_.revertToLastCommit();
        model_.invalidateElementSync();
        integrator_->start(model_);
        redone = true;
        continue;
      }
      break;
    }
    if (rc < 0) {
      if (redone) useReference(false);
      domain_.revertToLastCommit();
      model_.invalidateElementSync();
      integrator_->start(model_);
      domain_.flushRecorders();
      std::cerr << "WARNING: analyze - the algorithm failed at step " << step + 1 << " of " << n
                << " (time " << domain_.committedTime + (transient_ ? dt : 0.0)
                << "); the domain is back at the last committed state (time "
                << domain_.committedTime << ")"
                << (redone ? ", also with the reference tangent" : "")
                << (why.empty() ? "" : " -- " + why) << "\n";
      return -3;
    }
    integrator_->lastIterations = algorithm_->lastIterations;
    integrator_->commit(model_);
    if (redone) useReference(false);
    ++stats_.steps;
    stats_.iterations += algorithm_->lastIterations;
    if (onStepCommitted) onStepCommitted(domain_.committedTime);
  }
  stats_.factorizations = model_.factorizations();
  domain_.flushRecorders();
  return 0;
}

std::vector<double> Analysis::eigen(int n) {
  ensureSetUp();
  model_.invalidateFactorization();
  return solveGeneralizedEigen(model_, n);
}

}  // namespace wrisees
