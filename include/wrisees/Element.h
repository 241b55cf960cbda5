// The element interface of the FE core: tangent, damping, mass and resisting force
// over the element's DOFs, plus Rayleigh damping exactly as OpenSees' Element base.
#pragma once
#include <Eigen/Dense>
#include <string>
#include <vector>

namespace wrisees {

class Domain;
class Node;

using MatRef = Eigen::Ref<const Eigen::MatrixXd>;
using VecRef = Eigen::Ref<const Eigen::VectorXd>;

class Element {
 public:
  Element(int tag, std::vector<int> nodeTags);
  virtual ~Element() = default;
  Element(const Element&) = delete;
  Element& operator=(const Element&) = delete;

  int tag() const { return tag_; }
  const std::vector<int>& nodeTags() const { return nodeTags_; }
  const std::vector<Node*>& nodes() const { return nodes_; }
  virtual const char* typeName() const = 0;

  /// Resolve node pointers and build constant data; throws InputError on bad geometry.
  void setDomain(Domain& d);
  int numDOF() const { return numDOF_; }

  /// Recompute the trial state from the nodes' trial response.
  virtual void update() {}
  /// True when update() and prepareTangent() touch only this element's own state and read only
  /// its nodes and the domain's time: the analysis may run them for several such elements at
  /// once, on different threads (docs/fe-core.md §5g).
  virtual bool concurrentUpdate() const { return false; }
  /// Form now what tangent() and damping() will return, for an element that forms them on
  /// demand; an error here is left for tangent() to raise again.
  virtual void prepareTangent() {}
  virtual MatRef tangent() = 0;
  virtual MatRef initialTangent() { return tangent(); }
  /// Damping matrix: Rayleigh part (if the element takes part) plus element damping.
  virtual MatRef damping();
  virtual MatRef mass();
  /// Static resisting force (includes material viscous stresses).
  virtual VecRef resistingForce() = 0;
  /// Resisting force including inertia and Rayleigh damping forces.
  virtual VecRef resistingForceIncInertia();

  /// True when K, C and M are constant and the state has no history (a function of the nodes'
  /// trial response): lets the analysis reuse a factorisation, form residuals from K, C, M and
  /// update the element only when it is read (docs/fe-core.md §5b).
  virtual bool isLinear() const { return false; }
  /// True when update() reads the nodes' velocities or accelerations; false lets an analysis skip
  /// the update after a predictor that keeps the displacements (Newmark, LoadControl).
  virtual bool dependsOnRates() const { return true; }
  virtual bool hasMass() const { return false; }
  virtual bool hasElementDamping() const { return false; }
  virtual void commit();
  virtual void revertToLastCommit() {}
  virtual void revertToStart() {}

  /// Elements whose active connectivity moves during an analysis (the WRI element's active
  /// portion) expose segments: node subsets of which one is active. tangent(), damping(),
  /// mass() and the resisting forces are then over the active segment's DOFs.
  virtual int numSegments() const { return 1; }
  virtual int activeSegment() const { return 0; }
  /// Indices into nodeTags() of a segment's nodes (default: all nodes).
  virtual std::vector<int> segmentNodes(int seg) const;
  /// Node pointers of the active segment (default: all nodes).
  virtual const std::vector<Node*>& activeNodes() const { return nodes_; }
  /// An orthonormal basis (the first k columns of Q, which has numDOF of the active segment
  /// rows and as many columns) that contains the row space or the column space of the
  /// element's c1 K + c2 C + c3 M in its current state; false when the element knows none.
  /// Candidates 0, 1, … in order of preference (smallest first): the low-rank solve checks
  /// which (if either) holds for each until one does, and then works on k columns instead of
  /// the segment's size (docs/fe-core.md §5b).
  virtual bool tangentSubspace(Eigen::Ref<Eigen::MatrixXd> /*Q*/, int& /*k*/, int /*candidate*/) const {
    return false;
  }
  /// Called at the start of every analyze command with the kind of analysis and the time.
  virtual void startAnalysis(bool /*transient*/, double /*time*/) {}

  /// Elements with an approximate tangent (the WRI element's BPTS) switch to their reference
  /// tangent (CTS) while `on`; true when the element has one to switch to in this step.
  /// The analysis uses this to redo a failed or abandoned step (docs/fe-core.md §5a).
  virtual bool useReferenceTangent(bool /*on*/) { return false; }

  /// Why this element may make the system singular in its current state ("" if nothing to say);
  /// added to the singular-system error (the WRI element: the wheel is not in contact, or a static
  /// stage gives it no creep). atCommitted: the state factorised is the committed one, not an iterate.
  virtual std::string singularHint(bool /*atCommitted*/) const { return ""; }

  /// Named response for recorders and eleResponse; false when the name is unknown.
  virtual bool response(const std::vector<std::string>& args, std::vector<double>& out);

  void setRayleigh(double alphaM, double betaK, double betaK0, double betaKc);
  bool hasRayleigh() const { return alphaM_ != 0 || betaK_ != 0 || betaK0_ != 0 || betaKc_ != 0; }
  /// twoNodeLink and zeroLength only take part with -doRayleigh.
  virtual bool takesRayleigh() const { return true; }
  bool dampingIsNonzero() const { return (takesRayleigh() && hasRayleigh()) || hasElementDamping(); }

  /// Element DOF vector of the nodes' trial displacement / velocity / acceleration.
  void gatherTrialDisp(Eigen::VectorXd& u) const;
  void gatherTrialVel(Eigen::VectorXd& v) const;
  void gatherTrialAccel(Eigen::VectorXd& a) const;

 protected:
  virtual void setUp(Domain& d) = 0;
  /// Rayleigh matrix aM*M + bK*K + bK0*K0 + bKc*Kc into C.
  void addRayleighDamping(Eigen::MatrixXd& C);

  std::vector<Node*> nodes_;
  int numDOF_ = 0;
  double alphaM_ = 0, betaK_ = 0, betaK0_ = 0, betaKc_ = 0;
  Eigen::MatrixXd Kcommit_;    ///< committed tangent, kept only when betaKc != 0
  Eigen::MatrixXd workC_, workM_;
  Eigen::VectorXd workP_, workV_, workA_;

 private:
  int tag_;
  std::vector<int> nodeTags_;
};

}  // namespace wrisees
