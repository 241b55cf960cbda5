#include "wrisees/Algorithm.h"

#include <Eigen/QR>
#include <cmath>
#include <iostream>

#include "wrisees/AnalysisModel.h"
#include "wrisees/ConvergenceTest.h"
#include "wrisees/Integrator.h"

namespace wrisees {

namespace {

/// The low-rank shortcut residual assumes the last solve was exact (docs/fe-core.md §5b). When
/// it is not (an ill-conditioned capacitance matrix from a poor BP tangent, a wheel jumping
/// off its segment in a diverging iterate), the shortcut can report convergence far from
/// equilibrium — measured: a step accepted at norm 0.0 with every wheel of the ML95 vehicle
/// off its rail. So a step is never accepted on it: when the shortcut passes the test's
/// tolerance, the full residual is formed and that is what the test measures (one assembly per
/// converged step; the element updates it needs are due before the commit anyway).
void confirmResidual(AnalysisModel& m, Integrator& in, ConvergenceTest* test, const Eigen::VectorXd& dx) {
  if (m.residualIsShortcut() && test->measure(m.R, dx) <= test->tolerance()) in.formUnbalance(m);
}
void confirmResidual(AnalysisModel& m, Integrator& in, ConvergenceTest* test,
                     const ConvergenceTest::Increment& dx) {
  if (m.residualIsShortcut() && test->measure(m.R, dx) <= test->tolerance()) in.formUnbalance(m);
}

}  // namespace

int LinearAlgorithm::solveStep(AnalysisModel& m, Integrator& in, ConvergenceTest*) {
  in.formUnbalance(m);
  if (!(factorOnce_ && factored_)) {
    in.formTangent(m, initial_ ? TangentKind::Initial : TangentKind::Current);
    factored_ = true;
  }
  m.solve();
  in.update(m);
  // OpenSees' Linear forms no residual after the solve; an all-linear model gets it for one
  // matrix product, and the commit keeps it so that the next step's residual is formed from it
  // and the matrices instead of from every element (docs/fe-core.md §5b).
  if (m.exactResidualShortcut()) in.formUnbalance(m);
  lastIterations = 1;
  return 0;
}

int NewtonAlgorithm::solveStep(AnalysisModel& m, Integrator& in, ConvergenceTest* test) {
  in.formUnbalance(m);
  test->start();
  int iter = 0, result = -1;
  do {
    bool form = true;
    if (factorOnce_ && factored_) form = false;
    if (modified_ && iter > 0) {
      form = false;
      // -reformRatio: the last iteration contracted too slowly for the kept tangent to pay.
      const std::vector<double>& r = test->norms();
      if (reformRatio_ > 0.0 && r.size() >= 2 && r[r.size() - 1] > reformRatio_ * r[r.size() - 2]) form = true;
    }
    if (modified_ && tangent_ == Tangent::Initial && factored_) form = false;
    if (form) {
      TangentKind kind = TangentKind::Current;
      if (tangent_ == Tangent::Initial || (tangent_ == Tangent::InitialThenCurrent && iter == 0))
        kind = TangentKind::Initial;
      in.formTangent(m, kind);
      factored_ = true;
    }
    m.solve();
    in.update(m);
    in.formUnbalance(m);
    // The correction is formed only if the test reads it (docs/fe-core.md §5d).
    const ConvergenceTest::Increment dx = [&m]() -> const Eigen::VectorXd& { return m.increment(); };
    confirmResidual(m, in, test, dx);
    result = test->test(m.R, dx);
    ++iter;
  } while (result == -1);
  lastIterations = iter;
  return result == -2 ? -3 : result;
}

KrylovNewtonAlgorithm::KrylovNewtonAlgorithm(bool iterateInitial, bool incrementInitial, int maxDim)
    : iterInitial_(iterateInitial), incrInitial_(incrementInitial), maxDim_(maxDim) {}

int KrylovNewtonAlgorithm::solveStep(AnalysisModel& m, Integrator& in, ConvergenceTest* test) {
  const int n = m.map.numEquations();
  if (static_cast<int>(v_.size()) != maxDim_ + 2) {
    v_.assign(maxDim_ + 2, Eigen::VectorXd());
    Av_.assign(maxDim_ + 2, Eigen::VectorXd());
  }
  for (auto& x : v_) x.setZero(n);
  for (auto& x : Av_) x.setZero(n);
  work_.setZero(n);
  AvMat_.resize(n, maxDim_ + 1);
  int dim = 0;
  in.formUnbalance(m);
  in.formTangent(m, incrInitial_ ? TangentKind::Initial : TangentKind::Current);
  test->start();
  int iter = 0, result = -1;
  do {
    m.solve();
    // Krylov acceleration of the modified-Newton correction (OpenSees KrylovAccelerator).
    Eigen::VectorXd& r = work_;
    r = m.increment();
    Av_[dim] = r;
    if (dim > 0) {
      Av_[dim - 1] -= r;
      auto Amat = AvMat_.leftCols(dim);
      for (int i = 0; i < dim; ++i) Amat.col(i) = Av_[i];
      Eigen::VectorXd c = Amat.colPivHouseholderQr().solve(r);
      for (int j = 0; j < dim; ++j) {
        r += c[j] * v_[j];
        r -= c[j] * Av_[j];
      }
    }
    v_[dim] = r;
    ++dim;
    // The test reads the system's solution, as OpenSees' does; the update applies the accelerated
    // correction (at the first dimension the solution itself, so the model's shortcuts hold).
    soeX_ = m.increment();
    if (dim > 1) m.replaceCorrection() = r;
    in.update(m);
    in.formUnbalance(m);
    confirmResidual(m, in, test, soeX_);
    result = test->test(m.R, soeX_);
    ++iter;
    if (result == -1 && dim > maxDim_) {
      dim = 0;
      in.formTangent(m, iterInitial_ ? TangentKind::Initial : TangentKind::Current);
    }
  } while (result == -1);
  lastIterations = iter;
  return result == -2 ? -3 : result;
}

NewtonLineSearchAlgorithm::NewtonLineSearchAlgorithm(Type t, double tol, int maxIter, double minEta,
                                                     double maxEta, bool print)
    : type_(t), tol_(tol), maxIter_(maxIter), minEta_(minEta), maxEta_(maxEta), print_(print) {}

int NewtonLineSearchAlgorithm::solveStep(AnalysisModel& m, Integrator& in, ConvergenceTest* test) {
  in.formUnbalance(m);
  test->start();
  int iter = 0, result = -1;
  do {
    in.formTangent(m, TangentKind::Current);
    m.solve();
    dx_ = m.increment();
    const double sInit = -dx_.dot(m.R);
    in.update(m);
    in.formUnbalance(m);
    confirmResidual(m, in, test, dx_);
    // OpenSees asks a copy of the test; the measure alone avoids copying its history
    // (an allocation per iteration) and printing the probe's lines.
    const bool converged = test->measure(m.R, dx_) <= test->tolerance();
    if (!converged) {
      // Interpolated line search on s(eta) = -dx . R(U0 + eta dx) (Crisfield).
      double s = -dx_.dot(m.R);
      double r0 = sInit != 0.0 ? std::fabs(s / sInit) : 0.0;
      double eta = 1.0, etaPrev = 1.0, r = r0;
      int count = 0;
      double sa = sInit, etaA = 0.0;  // bracket end for regula falsi / bisection
      while (r0 > tol_ && s != sInit && r > tol_ && count < maxIter_) {
        ++count;
        double etaNew;
        switch (type_) {
          case Type::Bisection:
            // Bracket [etaA, eta] with s(etaA) of the other sign: halve it.
            etaNew = s * sa < 0 ? 0.5 * (etaA + eta) : 2.0 * eta;
            break;
          case Type::Secant:
          case Type::RegulaFalsi:
            etaNew = eta - s * (eta - etaA) / (s - sa);
            break;
          default: etaNew = eta * (-sInit / (s - sInit)); break;
        }
        if (etaNew > maxEta_) etaNew = maxEta_;
        if (r > r0) etaNew = 1.0;
        if (etaNew < minEta_) etaNew = minEta_;
        if (etaNew == etaPrev) break;
        if ((type_ == Type::RegulaFalsi || type_ == Type::Bisection) && s * sa > 0) {
          sa = s;
          etaA = eta;
        } else if (type_ == Type::Secant) {
          sa = s;
          etaA = eta;
        }
        m.replaceCorrection() = (etaNew - etaPrev) * dx_;
        in.update(m);
        in.formUnbalance(m);
        confirmResidual(m, in, test, dx_);
        s = -dx_.dot(m.R);
        r = sInit != 0.0 ? std::fabs(s / sInit) : 0.0;
        etaPrev = eta = etaNew;
        if (print_)
          std::cerr << "LineSearch - iteration: " << count << " , eta(j) : " << eta
                    << " , Ratio |sj/s0| = " << r << "\n";
      }
      step_ = eta * dx_;
    } else {
      step_ = dx_;
    }
    result = test->test(m.R, step_);
    ++iter;
  } while (result == -1);
  lastIterations = iter;
  return result == -2 ? -3 : result;
}

}  // namespace wrisees
