// Analysis core: the factorisation of a linear model is reused for a whole Newmark run,
// and a model with a nonlinear element is refactorised every iteration.
#include <gtest/gtest.h>

#include "ElasticBeam3d.h"
#include "wrisees/Analysis.h"
#include "wrisees/Domain.h"
#include "wrisees/Error.h"

using namespace wrisees;

namespace {

/// Four beams of type Beam (ElasticBeam3d or a subclass) fixed at node 1, loaded at the tip.
template <class Beam = ElasticBeam3d>
void buildCantilever(Domain& d, CrdTransf::Kind kind, double axial = -1e4, double lateral = 100.0) {
  for (int i = 0; i <= 4; ++i) {
    auto n = std::make_unique<Node>(i + 1, 3, 6, Eigen::Vector3d(i * 1.0, 0, 0));
    n->setMass(Eigen::VectorXd::Constant(6, 10.0).asDiagonal());
    d.addNode(std::move(n));
  }
  for (int k = 0; k < 6; ++k) d.addSP(SPConstraint{0, 1, k, 0.0, true, -1, 0.0});
  CrdTransf t;
  t.kind = kind;
  BeamSection3d s{0.01, 2e11, 8e10, 1e-5, 1e-5, 1e-5};
  for (int i = 1; i <= 4; ++i)
    d.addElement(std::make_unique<Beam>(i, i, i + 1, s, t, 0.0, false, 0, 0));
  auto p = std::make_unique<LoadPattern>(1, std::make_unique<ConstantSeries>(1, 1.0), 1.0);
  Eigen::VectorXd f = Eigen::VectorXd::Zero(6);
  f[0] = axial;
  f[1] = lateral;
  p->loads.push_back({5, f});
  d.addPattern(std::move(p));
}

/// A P-Delta beam that claims to be linear: its forces are not K U + C V + M A.
class MislabelledBeam : public ElasticBeam3d {
 public:
  using ElasticBeam3d::ElasticBeam3d;
  bool isLinear() const override { return true; }
};

}  // namespace

TEST(Analysis, LinearModelFactorisesOnce) {
  Domain d;
  buildCantilever(d, CrdTransf::Kind::Linear);
  Analysis an(d, true, HandlerOptions{}, NumbererType::RCM);
  an.setSolver(makeLinearSolver("UmfPack"));
  an.setTest(std::make_unique<ConvergenceTest>(ConvergenceTest::Kind::NormUnbalance, 1e-6, 10, 0, 2, 1e300));
  // 150 steps: past the first check of the residuals formed from the matrices (step 100).
  ASSERT_EQ(an.analyze(150, 0.01), 0);
  EXPECT_EQ(an.model().factorizations(), 1);
  EXPECT_EQ(an.stats().steps, 150);
  EXPECT_GT(an.model().incrementalResiduals(), 100);
}

TEST(Analysis, NonlinearModelRefactorises) {
  Domain d;
  buildCantilever(d, CrdTransf::Kind::PDelta);
  Analysis an(d, false, HandlerOptions{}, NumbererType::Plain);
  an.setSolver(makeLinearSolver("UmfPack"));
  an.setTest(std::make_unique<ConvergenceTest>(ConvergenceTest::Kind::NormUnbalance, 1e-8, 20, 0, 2, 1e300));
  ASSERT_EQ(an.analyze(1, 0.0), 0);
  EXPECT_GE(an.model().factorizations(), 2);
  // Compression softens: the lateral tip deflection exceeds the linear one.
  const double linear = 100.0 * 64.0 / (3 * 2e11 * 1e-5);
  EXPECT_GT(d.node(5)->commitDisp[1], linear);
}


// docs/fe-core.md §5b: residuals formed from the committed one with K, C, M are checked against
// an assembled residual every 100 steps; an element whose isLinear() is wrong stops the run
// with that error instead of a wrong answer.
TEST(Analysis, WrongLinearClaimIsCaught) {
  Domain d;
  buildCantilever<MislabelledBeam>(d, CrdTransf::Kind::PDelta, -1e5, 1000.0);
  Analysis an(d, true, HandlerOptions{}, NumbererType::RCM);
  an.setSolver(makeLinearSolver("UmfPack"));
  an.setTest(std::make_unique<ConvergenceTest>(ConvergenceTest::Kind::NormUnbalance, 1e-6, 10, 0, 2, 1e300));
  try {
    an.analyze(150, 0.01);
    FAIL() << "the mislabelled element went unnoticed";
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("isLinear"), std::string::npos) << e.what();
    // Caught at the first check, after kFullResidualEvery steps of residuals from the matrices.
    EXPECT_EQ(an.stats().steps, AnalysisModel::kFullResidualEvery) << e.what();
  }
}
