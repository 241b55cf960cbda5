// FullSystem: A assembled and factorised whole, with its singularity and conditioning checks
// (docs/fe-core.md §5 and §6).
#include "wrisees/FullSystem.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <stdexcept>
#include <string>

#include "wrisees/Element.h"
#include "wrisees/Error.h"

namespace wrisees {

void FullSystem::setSolver(std::unique_ptr<LinearSolver> s) {
  solver_ = std::move(s);
  spd_.reset();
  spdAnalyzed_ = false;
  factored_ = nullptr;
  patternAnalyzed_ = false;
}

void FullSystem::resetPattern() {
  patternAnalyzed_ = false;
  spdAnalyzed_ = false;  // CHOLMOD's analysis is of the old pattern too
  matrixCurrent_ = exactlySymmetric_ = false;
  condChecked_ = condWarned_ = false;
}

bool FullSystem::factorConstantSPD(const Eigen::SparseMatrix<double>& A) {
  if (!spd_) spd_ = makeConstantSPDSolver();
  if (!spdAnalyzed_) {
    spd_->analyzePattern(A);
    spdAnalyzed_ = true;
  }
  // Not positive definite (or nearly singular): the named solver factorises it and reports.
  if (!spd_->factorize(A) || !(spd_->rcondEstimate() > kSingularRcond)) return false;
  const double kappa = spd_->conditionEstimate(A);
  if (!(kappa < kWarnCondition)) return false;  // the named solver's checks and warnings
  lastCondition_ = kappa;
  return true;
}

bool FullSystem::formAndFactor(double c1, double c2, double c3, TangentKind kind) {
  const bool constantMatrix = kind == TangentKind::Initial || assembler_.allLinear();
  matrixCurrent_ = exactlySymmetric_ = false;
  factored_ = nullptr;
  assembler_.assembleMatrix(c1, c2, c3, kind);
  auto& Amat = assembler_.matrix();
  if (solver_->requiresSymmetric() && !assembler_.isSymmetric())
    throw NumericalError("system " + solver_->name +
                         ": the tangent is not symmetric, which a symmetric solver would silently "
                         "get wrong; use system UmfPack (or BandGeneral, SparseGeneral, FullGeneral)");
  // A matrix kept for the whole run (a linear model, Δt fixed) and symmetric is solved thousands
  // of times: CHOLMOD's solves are faster than an LU's (docs/fe-core.md §6). Same solution up to
  // round-off; anything it cannot take goes to the named solver as before.
  if (constantMatrix && constantSPD_ && !solver_->requiresSymmetric() && assembler_.isSymmetric() &&
      factorConstantSPD(Amat)) {
    factored_ = spd_.get();
    ++numFactor_;
    matrixCurrent_ = true;
    exactlySymmetric_ = assembler_.isExactlySymmetric();
    return true;
  }
  if (!patternAnalyzed_) {
    solver_->analyzePattern(Amat);
    patternAnalyzed_ = true;
  }
  // A numerically singular matrix factorises with round-off pivots and gives garbage (a wheel
  // off its rail, a mechanism): treat it as singular, as the dense LU does.
  if (!solver_->factorize(Amat) || !(solver_->rcondEstimate() > kSingularRcond)) throwSingular(Amat, c3);
  checkCondition(*solver_, Amat, c1, c2, c3);
  factored_ = solver_.get();
  ++numFactor_;
  matrixCurrent_ = true;
  return true;
}

void FullSystem::throwSingular(const Eigen::SparseMatrix<double>& Amat, double c3) {
  // Point at a DOF with nothing attached, the usual cause.
  std::string where;
  for (int j = 0; j < Amat.cols() && where.empty(); ++j) {
    double colMax = 0;
    for (Eigen::SparseMatrix<double>::InnerIterator it(Amat, j); it; ++it)
      colMax = std::max(colMax, std::abs(it.value()));
    if (colMax == 0.0) {
      auto [node, dof] = map_.equationOwner(j);
      where = " (node " + std::to_string(node) + " dof " + std::to_string(dof + 1) + " has no stiffness" +
              (c3 != 0.0 ? " or mass" : "") + ")";
    }
  }
  std::string hints;
  // The state factorised: the committed one (the step's first iteration) or a Newton iterate.
  const bool atCommitted = U_.size() == Uc_.size() && (U_ - Uc_).cwiseAbs().maxCoeff() == 0.0;
  for (Element* e : elements_)
    if (std::string h = e->singularHint(atCommitted); !h.empty()) hints += (hints.empty() ? " -- " : "; ") + h;
  if (where.empty() && solver_->rcondEstimate() > 0.0 && solver_->rcondEstimate() < 1.0) {
    char buf[48];
    std::snprintf(buf, sizeof buf, "%.1e", solver_->rcondEstimate());
    where = std::string(" (reciprocal condition estimate ") + buf + ")";
  }
  throw NumericalError("system " + solver_->name + ": the system of equations is singular" +
                       (solver_->requiresSymmetric() ? " or not positive definite" : "") + where +
                       "; check fix, constraints and element connectivity" + hints);
}

void FullSystem::checkCondition(LinearSolver& s, const Eigen::SparseMatrix<double>& Amat, double c1, double c2,
                                double c3) {
  // A few solves: at the first factorisation of a matrix kind (after set-up or a change of the
  // integrator's coefficients) and every 64th, not at every Newton iteration.
  const bool fresh = !condChecked_ || c1 != cc1_ || c2 != cc2_ || c3 != cc3_;
  if (!fresh && ++condCounter_ % 64 != 0) return;
  condChecked_ = true;
  cc1_ = c1;
  cc2_ = c2;
  cc3_ = c3;
  const double kappa = s.conditionEstimate(Amat);
  lastCondition_ = kappa;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.1e", kappa);
  if (!(kappa < kMaxCondition))
    throw NumericalError("system " + s.name + ": the system of equations is numerically singular (1-norm "
                         "condition estimate " + buf + ": a solution would have no correct digit); "
                         "check supports and constraints, and very short or very stiff elements");
  if (kappa > kWarnCondition && !condWarned_) {
    condWarned_ = true;
    std::cerr << "WARNING system " << s.name << ": the system of equations is ill-conditioned (1-norm "
              << "condition estimate " << buf << "); results may lose up to "
              << static_cast<int>(std::log10(kappa)) << " of 16 digits\n";
  }
}

void FullSystem::solve(const Eigen::VectorXd& r, Eigen::VectorXd& x) {
  if (!factored_) throw std::logic_error("system: a solve without a factorisation (the last one failed)");
  factored_->solve(r, x);
}

}  // namespace wrisees
