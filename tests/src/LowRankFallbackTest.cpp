// The low-rank solve (docs/fe-core.md §5b, §5e) after a formation that gives up: an element
// whose active segment moves and whose tangent throws (as the WRI element's BP tangent does
// when it abandons a step for the fallback) must leave the next formations exact — the same
// iterates and answers as a full factorisation per iteration.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "ElasticBeam3d.h"
#include "wrisees/Analysis.h"
#include "wrisees/Domain.h"
#include "wrisees/Error.h"

using namespace wrisees;

namespace {

/// A hardening spring in z from a mass node (node 0) to one of two rail nodes (segments {0, 1}
/// and {0, 2}): f = k1 d + k3 d³, d = w_z − r_z. Its segment becomes the second after `switchAt`
/// tangent formations, and the formation right after throws StepFailure unless the analysis
/// asked for the reference tangent — the pattern of a WRI element crossing a rail node inside
/// an abandoned BP attempt, then redone on the new segment.
class ScriptedContact : public Element {
 public:
  ScriptedContact(int tag, int wheel, int r0, int r1, int switchAt)
      : Element(tag, {wheel, r0, r1}), switchAt_(switchAt) {}
  const char* typeName() const override { return "ScriptedContact"; }
  void update() override {
    seg_ = forms_ >= switchAt_ ? 1 : 0;
    active_ = {nodes_[0], nodes_[seg_ + 1]};
    d_ = active_[0]->trialDisp[2] - active_[1]->trialDisp[2];
  }
  MatRef tangent() override {
    if (forms_ == switchAt_ && !reference_) {
      ++forms_;
      ++thrown;
      throw StepFailure("ScriptedContact: abandoned");
    }
    ++forms_;
    const double k = k1_ + 3.0 * k3_ * d_ * d_;
    K_.setZero(12, 12);
    K_(2, 2) = K_(8, 8) = k;
    K_(2, 8) = K_(8, 2) = -k;
    return K_;
  }
  MatRef damping() override {
    C_.setZero(12, 12);
    return C_;
  }
  MatRef mass() override {
    M_.setZero(12, 12);
    return M_;
  }
  VecRef resistingForce() override {
    const double f = k1_ * d_ + k3_ * d_ * d_ * d_;
    F_.setZero(12);
    F_[2] = f;
    F_[8] = -f;
    return F_;
  }
  VecRef resistingForceIncInertia() override { return resistingForce(); }
  bool dependsOnRates() const override { return false; }
  bool takesRayleigh() const override { return false; }
  int numSegments() const override { return 2; }
  int activeSegment() const override { return seg_; }
  std::vector<int> segmentNodes(int seg) const override { return {0, seg + 1}; }
  const std::vector<Node*>& activeNodes() const override { return active_; }
  bool useReferenceTangent(bool on) override {
    reference_ = on;
    return true;
  }
  /// With `offerSubspaces`: candidate 0 misses the block (the wheel's x), candidate 1 holds
  /// its columns (e_z,wheel − e_z,rail), as an element whose smallest basis fits only some
  /// tangents (the WRI element's force-pair columns fit the CTS, not a BP tangent).
  bool tangentSubspace(Eigen::Ref<Eigen::MatrixXd> Q, int& k, int candidate) const override {
    if (!offerSubspaces || candidate > 1) return false;
    Q.col(0).setZero();
    if (candidate == 0) {
      Q(0, 0) = 1.0;
    } else {
      Q(2, 0) = std::sqrt(0.5);
      Q(8, 0) = -std::sqrt(0.5);
    }
    k = 1;
    return true;
  }
  int thrown = 0;
  bool offerSubspaces = false;

 protected:
  void setUp(Domain&) override { update(); }

 private:
  int switchAt_, forms_ = 0, seg_ = 0;
  bool reference_ = false;
  double d_ = 0.0, k1_ = 1e6, k3_ = 1e16;
  std::vector<Node*> active_;
  Eigen::MatrixXd K_, C_, M_;
  Eigen::VectorXd F_;
};

/// A cantilever "rail" of 8 beams (nodes 1..9, node 1 fixed) and a 100 kg mass (node 20)
/// above nodes 4 and 5, free in z only, pulled down by 2 kN through the spring.
ScriptedContact* build(Domain& d, int switchAt) {
  for (int i = 1; i <= 9; ++i) d.addNode(std::make_unique<Node>(i, 3, 6, Eigen::Vector3d(i - 1.0, 0, 0)));
  auto w = std::make_unique<Node>(20, 3, 6, Eigen::Vector3d(3.5, 0, 0.2));
  w->setMass(Eigen::VectorXd::Constant(6, 100.0).asDiagonal());
  d.addNode(std::move(w));
  for (int k = 0; k < 6; ++k) {
    d.addSP(SPConstraint{0, 1, k, 0.0, true, -1, 0.0});
    if (k != 2) d.addSP(SPConstraint{0, 20, k, 0.0, true, -1, 0.0});
  }
  CrdTransf t;
  t.kind = CrdTransf::Kind::Linear;
  BeamSection3d s{0.01, 2e11, 8e10, 1e-5, 1e-5, 1e-5};
  for (int i = 1; i <= 8; ++i) d.addElement(std::make_unique<ElasticBeam3d>(i, i, i + 1, s, t, 0.0, false, 0, 0));
  auto c = std::make_unique<ScriptedContact>(100, 20, 4, 5, switchAt);
  ScriptedContact* contact = c.get();
  d.addElement(std::move(c));
  auto p = std::make_unique<LoadPattern>(1, std::make_unique<ConstantSeries>(1, 1.0), 1.0);
  Eigen::VectorXd f = Eigen::VectorXd::Zero(6);
  f[2] = -2e3;
  p->loads.push_back({20, f});
  d.addPattern(std::move(p));
  return contact;
}

struct RunResult {
  long iterations = 0, formations = 0, fallbacks = 0, subspaceBlocks = 0, wholeBlocks = 0;
  int capacitance = 0;
  int thrown = 0;
  Eigen::VectorXd u;  ///< z of every node at the end
};

RunResult run(bool lowRank, int switchAt, bool offerSubspaces = false) {
  Domain d;
  ScriptedContact* contact = build(d, switchAt);
  contact->offerSubspaces = offerSubspaces;
  Analysis an(d, true, HandlerOptions{}, NumbererType::RCM);
  an.setSolver(makeLinearSolver("UmfPack"));
  an.setTest(std::make_unique<ConvergenceTest>(ConvergenceTest::Kind::NormUnbalance, 1e-6, 30, 0, 2, 1e300));
  an.setIntegrator(std::make_unique<Newmark>(0.5, 0.25));
  an.model().setLowRankEnabled(lowRank);
  EXPECT_EQ(an.analyze(12, 0.002), 0);
  RunResult r;
  r.iterations = an.stats().iterations;
  r.fallbacks = an.stats().fallbackSteps;
  r.formations = an.model().lowRankStats().formations;
  r.subspaceBlocks = an.model().lowRankStats().subspaceBlocks;
  r.wholeBlocks = an.model().lowRankStats().wholeBlocks;
  r.capacitance = an.model().lowRankStats().capacitanceSize;
  r.thrown = contact->thrown;
  r.u.resize(10);
  for (int i = 1; i <= 9; ++i) r.u[i - 1] = d.node(i)->commitDisp[2];
  r.u[9] = d.node(20)->commitDisp[2];
  return r;
}

}  // namespace

TEST(LowRankFallback, AbandonedFormationOnANewSegmentLeavesTheNextExact) {
  // switchAt 3: formations 1-3 on the first segment (gathered), the 4th on the second throws,
  // the redo's formations stay on the second segment — the same active set as the abandoned one.
  // (Before the fix the redo's Woodbury solves used G of the first segment there: the redo
  // diverged and the run failed.) 1e-6 N: well above round-off, so the iteration counts of the
  // two solvers can be compared.
  for (int switchAt : {1, 3, 7}) {
    const RunResult low = run(true, switchAt), full = run(false, switchAt);
    ASSERT_EQ(low.thrown, 1);
    ASSERT_EQ(full.thrown, 1);
    EXPECT_EQ(low.fallbacks, 1);
    EXPECT_GT(low.formations, 10) << "the low-rank path was not used";
    EXPECT_EQ(full.formations, 0);
    EXPECT_EQ(low.iterations, full.iterations) << "switchAt " << switchAt;
    const double scale = full.u.cwiseAbs().maxCoeff();
    ASSERT_GT(scale, 0.0);
    EXPECT_LT((low.u - full.u).cwiseAbs().maxCoeff(), 1e-10 * scale)
        << "switchAt " << switchAt << ": low-rank " << low.u.transpose() << "\nfull " << full.u.transpose();
  }
}

TEST(LowRankFallback, ASubspaceCandidateThatMissesTheBlockGivesWayToTheNext) {
  // docs/fe-core.md §5b: each candidate is checked against the block itself; the first that
  // holds it is taken (here the second, one column), and the answer is the full solve's.
  const RunResult whole = run(true, 3), sub = run(true, 3, true), full = run(false, 3);
  EXPECT_EQ(whole.subspaceBlocks, 0);
  EXPECT_GT(whole.wholeBlocks, 10);
  EXPECT_GT(sub.subspaceBlocks, 10);
  EXPECT_EQ(sub.wholeBlocks, 0);
  EXPECT_EQ(sub.capacitance, 1);
  EXPECT_GT(whole.capacitance, 1);
  EXPECT_EQ(sub.iterations, full.iterations);
  const double scale = full.u.cwiseAbs().maxCoeff();
  EXPECT_LT((sub.u - full.u).cwiseAbs().maxCoeff(), 1e-10 * scale);
}
