#include "wrisees/AnalysisModel.h"

#include <cmath>
#include <string>

#include "wrisees/Domain.h"
#include "wrisees/Error.h"

namespace wrisees {

void AnalysisModel::setUp(const HandlerOptions& h, NumbererType n) {
  if (builtVersion == domain.version()) return;
  map.build(domain, h, n);
  elements.clear();
  for (auto& [tag, e] : domain.elements()) elements.push_back(e.get());
  assembler.build(domain, map);
  const int neq = map.numEquations();
  for (Eigen::VectorXd* v : {&U, &V, &A, &Uc, &Vc, &Ac, &R, &dU}) v->setZero(neq);
  patternAnalyzed_ = false;
  factorValid_ = false;
  builtVersion = domain.version();
}

void AnalysisModel::setSolver(std::unique_ptr<LinearSolver> s) {
  solver_ = std::move(s);
  patternAnalyzed_ = false;
  factorValid_ = false;
}

void AnalysisModel::pushTrial(bool withRates) {
  map.refreshPrescribed(domain);
  map.setNodeTrial(U, withRates ? &V : nullptr, withRates ? &A : nullptr);
  for (Element* e : elements) e->update();
}

void AnalysisModel::formAndFactor(double c1, double c2, double c3, TangentKind kind) {
  // A linear model with unchanged coefficients has an unchanged matrix: keep the factors.
  const bool constantMatrix = kind == TangentKind::Initial || assembler.allLinear();
  if (factorValid_ && constantMatrix && c1 == fc1_ && c2 == fc2_ && c3 == fc3_ && kind == fkind_)
    return;
  if (map.numEquations() == 0) throw InputError("the model has no free degrees of freedom");
  assembler.assembleMatrix(c1, c2, c3, kind);
  auto& Amat = assembler.matrix();
  if (solver_->requiresSymmetric() && !assembler.isSymmetric())
    throw NumericalError("system " + solver_->name +
                         ": the tangent is not symmetric, which a symmetric solver would silently "
                         "get wrong; use system UmfPack (or BandGeneral, SparseGeneral, FullGeneral)");
  if (!patternAnalyzed_) {
    solver_->analyzePattern(Amat);
    patternAnalyzed_ = true;
  }
  if (!solver_->factorize(Amat)) {
    factorValid_ = false;
    // Point at a DOF with nothing attached, the usual cause.
    std::string where;
    for (int j = 0; j < Amat.cols() && where.empty(); ++j) {
      double colMax = 0;
      for (Eigen::SparseMatrix<double>::InnerIterator it(Amat, j); it; ++it)
        colMax = std::max(colMax, std::abs(it.value()));
      if (colMax == 0.0) {
        auto [node, dof] = map.equationOwner(j);
        where = " (node " + std::to_string(node) + " dof " + std::to_string(dof + 1) +
                " has no stiffness" + (c3 != 0.0 ? " or mass" : "") + ")";
      }
    }
    throw NumericalError("system " + solver_->name + ": the system of equations is singular" +
                         (solver_->requiresSymmetric() ? " or not positive definite" : "") + where +
                         "; check fix, constraints and element connectivity");
  }
  ++numFactor_;
  factorValid_ = true;
  fc1_ = c1;
  fc2_ = c2;
  fc3_ = c3;
  fkind_ = kind;
}

void AnalysisModel::solve() {
  solver_->solve(R, dU);
  if (!dU.allFinite()) throw NumericalError("system " + solver_->name + ": the solution is not finite");
}

}  // namespace wrisees
