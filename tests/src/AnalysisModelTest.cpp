// AnalysisModel's correction (docs/fe-core.md "One Newton step, as a state diagram"): the solve's
// own answer, applied as it came, lets the next residual be the matrix product R − A x; a
// correction an algorithm wrote (replaceCorrection) never does — even when it has the same bits.
#include <gtest/gtest.h>

#include "ElasticBeam3d.h"
#include "wrisees/Analysis.h"
#include "wrisees/Domain.h"

using namespace wrisees;

namespace {

/// An all-linear cantilever of two beams, loaded at the tip, solved statically once.
void buildCantilever(Domain& d) {
  for (int i = 0; i <= 2; ++i) d.addNode(std::make_unique<Node>(i + 1, 3, 6, Eigen::Vector3d(i * 1.0, 0, 0)));
  for (int k = 0; k < 6; ++k) d.addSP(SPConstraint{0, 1, k, 0.0, true, -1, 0.0});
  CrdTransf t;
  BeamSection3d s{0.01, 2e11, 8e10, 1e-5, 1e-5, 1e-5};
  for (int i = 1; i <= 2; ++i) d.addElement(std::make_unique<ElasticBeam3d>(i, i, i + 1, s, t, 0.0, false, 0, 0));
  auto p = std::make_unique<LoadPattern>(1, std::make_unique<ConstantSeries>(1, 1.0), 1.0);
  Eigen::VectorXd f = Eigen::VectorXd::Zero(6);
  f[1] = 100.0;
  p->loads.push_back({3, f});
  d.addPattern(std::move(p));
}

/// Move the state off equilibrium (so that the correction is not round-off), form R and the
/// factorisation (kept: the model is linear), solve; the solve's correction.
Eigen::VectorXd solveOffEquilibrium(AnalysisModel& m) {
  m.U[0] += 1e-4;
  m.pushTrial(false);
  m.formResidual(false);
  m.formAndFactor(1.0, 0.0, 0.0, TangentKind::Current);
  m.solve();
  return m.increment();
}

}  // namespace

TEST(AnalysisModel, ReplacedCorrectionTakesNoShortcut) {
  Domain d;
  buildCantilever(d);
  Analysis an(d, false, HandlerOptions{}, NumbererType::RCM);
  an.setSolver(makeLinearSolver("UmfPack"));
  an.setTest(std::make_unique<ConvergenceTest>(ConvergenceTest::Kind::NormUnbalance, 1e-6, 10, 0, 2, 1e300));
  ASSERT_EQ(an.analyze(1, 0.0), 0);
  AnalysisModel& m = an.model();
  const Eigen::VectorXd x = solveOffEquilibrium(m);
  ASSERT_GT(x.lpNorm<Eigen::Infinity>(), 0.0);
  Eigen::VectorXd U0 = m.U;
  m.applyCorrection(false, 1.0, 0.0, 0.0);
  EXPECT_TRUE(m.exactResidualShortcut());  // the solve's answer, applied as it came
  EXPECT_EQ((m.U - (U0 + x)).lpNorm<Eigen::Infinity>(), 0.0);
  m.formResidual(false);
  EXPECT_FALSE(m.exactResidualShortcut());  // a shortcut is taken once
  // The product residual is the equilibrium one: the model is linear and the solve exact.
  EXPECT_LT(m.R.lpNorm<Eigen::Infinity>(), 1e-6);

  // The same vector written back by an algorithm is its correction, not the solve's.
  const Eigen::VectorXd y = solveOffEquilibrium(m);
  m.replaceCorrection() = y;
  U0 = m.U;
  m.applyCorrection(false, 1.0, 0.0, 0.0);
  EXPECT_FALSE(m.exactResidualShortcut());
  EXPECT_EQ((m.U - (U0 + y)).lpNorm<Eigen::Infinity>(), 0.0);
  m.formResidual(false);  // assembled from the elements
  EXPECT_LT(m.R.lpNorm<Eigen::Infinity>(), 1e-6);

  // A half step (a line search's) applies exactly half.
  const Eigen::VectorXd z = solveOffEquilibrium(m);
  m.replaceCorrection() = 0.5 * z;
  U0 = m.U;
  m.applyCorrection(false, 1.0, 0.0, 0.0);
  EXPECT_FALSE(m.exactResidualShortcut());
  EXPECT_EQ((m.U - (U0 + 0.5 * z)).lpNorm<Eigen::Infinity>(), 0.0);
}
