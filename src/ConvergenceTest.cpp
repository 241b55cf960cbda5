#include "wrisees/ConvergenceTest.h"

#include <cmath>
#include <iostream>

namespace wrisees {

ConvergenceTest::ConvergenceTest(Kind k, double tol, int maxIter, int printFlag, double normType,
                                 double maxTol)
    : kind_(k), tol_(tol), maxIter_(maxIter), printFlag_(printFlag), normType_(normType),
      maxTol_(maxTol) {
  norms_.reserve(maxIter > 0 ? maxIter : 1);
}

const char* ConvergenceTest::name() const {
  switch (kind_) {
    case Kind::NormUnbalance: return "CTestNormUnbalance";
    case Kind::NormDispIncr: return "CTestNormDispIncr";
    default: return "CTestEnergyIncr";
  }
}

void ConvergenceTest::start() {
  iter_ = 1;
  norms_.clear();
}

double ConvergenceTest::norm(const Eigen::VectorXd& x) const {
  // OpenSees Vector::pNorm: p > 0 -> (sum |x|^p)^(1/p), else the max norm.
  if (normType_ <= 0) return x.size() ? x.cwiseAbs().maxCoeff() : 0.0;
  if (normType_ == 2.0) return x.norm();
  double s = 0;
  for (Eigen::Index i = 0; i < x.size(); ++i) s += std::pow(std::fabs(x[i]), normType_);
  return std::pow(s, 1.0 / normType_);
}

double ConvergenceTest::measure(const Eigen::VectorXd& R, const Eigen::VectorXd& dU) const {
  return measure(R, [&dU]() -> const Eigen::VectorXd& { return dU; });
}

double ConvergenceTest::measure(const Eigen::VectorXd& R, const Increment& dU) const {
  if (kind_ == Kind::NormUnbalance) return norm(R);
  if (kind_ == Kind::NormDispIncr) return norm(dU());
  return 0.5 * std::fabs(dU().dot(R));
}

int ConvergenceTest::test(const Eigen::VectorXd& R, const Eigen::VectorXd& dU) {
  return test(R, [&dU]() -> const Eigen::VectorXd& { return dU; });
}

int ConvergenceTest::test(const Eigen::VectorXd& R, const Increment& dU) {
  std::ostream& os = std::cerr;
  const double value = measure(R, dU);
  norms_.push_back(value);

  // The other norm is printed only: formed only then (NormUnbalance need not see dU at all).
  double nX = 0.0, nR = 0.0;
  if (printFlag_ == 1 || printFlag_ == 2 || printFlag_ == 4 || printFlag_ == 6) {
    nX = norm(dU());
    nR = norm(R);
  }
  auto line = [&](const char* what) {
    os << name() << "::test() - iteration: " << iter_ << " current " << what << ": " << value;
  };
  auto tail = [&]() {
    if (kind_ == Kind::NormUnbalance) os << " (max: " << tol_ << ", Norm deltaX: " << nX << ")\n";
    else if (kind_ == Kind::NormDispIncr) os << " (max: " << tol_ << ", Norm R: " << nR << ")\n";
    else os << " (max: " << tol_ << " norm x: " << nX << " norm b: " << nR << ")\n";
  };
  const char* what = kind_ == Kind::EnergyIncr ? "EnergyIncr" : "Norm";
  if (printFlag_ == 1) {
    line(what);
    tail();
  } else if (printFlag_ == 4) {
    line(what);
    os << " (max: " << tol_ << ")\n\tNorm deltaX: " << nX << ", Norm R: " << nR << "\n";
    os << "\tdeltaX: " << dU().transpose() << "\n\tdeltaR: " << R.transpose() << "\n";
  }

  if (value <= tol_) {
    if (printFlag_ == 1 || printFlag_ == 4) os << "\n";
    else if (printFlag_ == 2 || printFlag_ == 6) {
      // OpenSees' final-iteration lines differ slightly from the per-iteration ones.
      if (kind_ == Kind::EnergyIncr) {
        os << name() << "::test() - iteration: " << iter_ << " last EnergyIncr: " << value
           << " (max: " << tol_ << " norm x: " << nX << " norm b: " << nR << ")\n";
      } else if (kind_ == Kind::NormDispIncr) {
        line(what);
        os << " (max: " << tol_ << ", Norm deltaR: " << nR << ")\n";
      } else {
        line(what);
        tail();
      }
    }
    return iter_;
  }
  if ((printFlag_ == 5 || printFlag_ == 6) && iter_ >= maxIter_) {
    os << "WARNING: " << name() << "::test() - failed to converge but going on - current "
       << what << ": " << value << " (max: " << tol_ << ")\n";
    return iter_;
  }
  if (iter_ >= maxIter_ || value > maxTol_ || std::isnan(value)) {
    os << "WARNING: " << name() << "::test() - failed to converge \nafter: " << iter_
       << " iterations  current " << what << ": " << value << " (max: " << tol_ << ")\n";
    ++iter_;
    return -2;
  }
  ++iter_;
  return -1;
}

}  // namespace wrisees
