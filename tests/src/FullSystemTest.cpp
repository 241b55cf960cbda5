// FullSystem (docs/fe-core.md §5): the assembled A factorised whole solves A x = r, a kept SPD
// matrix goes to CHOLMOD, and a model with a free rigid-body motion is reported singular with
// the DOF that has nothing attached.
#include <gtest/gtest.h>

#include "ElasticBeam3d.h"
#include "wrisees/Domain.h"
#include "wrisees/Error.h"
#include "wrisees/FullSystem.h"

using namespace wrisees;

namespace {

/// Two beams along x from node 1 (fixed when `fixed`) to node 3; node 4 floats, unattached.
void buildBeams(Domain& d, bool fixed, bool floatingNode) {
  for (int i = 0; i < 3; ++i) d.addNode(std::make_unique<Node>(i + 1, 3, 6, Eigen::Vector3d(i * 1.0, 0, 0)));
  if (floatingNode) d.addNode(std::make_unique<Node>(4, 3, 6, Eigen::Vector3d(5.0, 0, 0)));
  if (fixed)
    for (int k = 0; k < 6; ++k) d.addSP(SPConstraint{0, 1, k, 0.0, true, -1, 0.0});
  CrdTransf t;
  BeamSection3d s{0.01, 2e11, 8e10, 1e-5, 1e-5, 1e-5};
  for (int i = 1; i <= 2; ++i) d.addElement(std::make_unique<ElasticBeam3d>(i, i, i + 1, s, t, 0.0, false, 0, 0));
}

struct Fixture {
  Domain d;
  DofMap map;
  Assembler assembler;
  std::vector<Element*> elements;
  Eigen::VectorXd U, Uc;
  FullSystem full{assembler, map, elements, U, Uc};
  Fixture(bool fixed, bool floatingNode) {
    buildBeams(d, fixed, floatingNode);
    map.build(d, HandlerOptions{}, NumbererType::RCM);
    assembler.build(d, map);
    for (auto& [tag, e] : d.elements()) elements.push_back(e.get());
    U.setZero(map.numEquations());
    Uc = U;
    full.setSolver(makeLinearSolver("UmfPack"));
  }
};

}  // namespace

TEST(FullSystem, SolvesTheAssembledMatrix) {
  Fixture f(true, false);
  for (TangentKind kind : {TangentKind::Current, TangentKind::Initial}) {
    ASSERT_TRUE(f.full.formAndFactor(1.0, 0.0, 0.0, kind));
    ASSERT_TRUE(f.full.matrixCurrent());
    const int n = f.map.numEquations();
    Eigen::VectorXd r = Eigen::VectorXd::LinSpaced(n, 1.0, 2.0), x(n);
    f.full.solve(r, x);
    const Eigen::VectorXd res = f.assembler.matrix() * x - r;
    EXPECT_LT(res.lpNorm<Eigen::Infinity>(), 1e-9 * r.lpNorm<Eigen::Infinity>());
    EXPECT_GT(f.full.lastCondition(), 1.0);
  }
  // Every formation factorises anew (the caller decides when a factorisation may be kept).
  EXPECT_EQ(f.full.factorizations(), 2);
  f.full.invalidate();
  EXPECT_FALSE(f.full.matrixCurrent());
}

TEST(FullSystem, SingularNamesTheFreeDof) {
  // Fixed cantilever plus a node with nothing attached: its first DOF is named.
  Fixture f(true, true);
  try {
    f.full.formAndFactor(1.0, 0.0, 0.0, TangentKind::Current);
    FAIL() << "a singular system was factorised";
  } catch (const NumericalError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("singular"), std::string::npos) << what;
    EXPECT_NE(what.find("node 4 dof 1 has no stiffness"), std::string::npos) << what;
  }
  EXPECT_FALSE(f.full.matrixCurrent());
  Eigen::VectorXd r = Eigen::VectorXd::Ones(f.map.numEquations()), x;
  // A solve after the failure is a clear error, not a read of a stale factor.
  EXPECT_THROW(f.full.solve(r, x), std::logic_error);
}

TEST(FullSystem, UnsupportedModelIsSingular) {
  Fixture f(false, false);
  EXPECT_THROW(f.full.formAndFactor(1.0, 0.0, 0.0, TangentKind::Current), NumericalError);
}
