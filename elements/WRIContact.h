// One wheel's contact with its rail, free of any FE framework: moving station, active segment,
// kernel evaluation and the tangent policy (CTS / perturbation / BP / auto, fallback), shared by
// the wrisees element (WRIElement) and the OpenSees plugin (elements/opensees/).
#pragma once
#include <Eigen/Dense>
#include <memory>
#include <string>
#include <vector>

#include "WRIOptions.h"
#include "wri/bpts/SampleFile.h"

namespace wrisees {

class WRIContact {
 public:
  /// How far past an end rail node the wheel's own ux may carry the contact (docs/wri-element.md).
  static constexpr double kRailEndTolerance = 1e-3;
  /// -datum contact moves the wheel at most this far to touch; more is a placement error.
  static constexpr double kMaxSeatShift = 5e-3;

  WRIContact(int tag, WRIOptions opt);

  /// Reference coordinates of the wheel node and of the rail nodes (increasing x); builds the
  /// kernel, seats the wheel (-datum contact) and evaluates the reference state. InputError on
  /// bad placement or options.
  void setUp(const Eigen::Vector3d& wheel, const std::vector<Eigen::Vector3d>& rails,
             const std::vector<int>& railTags);
  /// Transient analyses move the contact station at V and roll (creep); static ones do not.
  void startAnalysis(bool transient, double time);
  bool moving() const { return moving_; }

  /// The active segment for domain time t and the wheel's trial ux. InputError when the station
  /// itself has left the rail (or irregularity file), StepFailure when only the trial ux did.
  int locate(double time, double wheelUx);
  /// Contact forces for the trial displacements and velocities of the active nodes
  /// [wheel; rail node seg; rail node seg + 1] (6 each); StepFailure on a non-finite force.
  void evaluate(const wri::Vec18& u, const wri::Vec18& v);

  const Eigen::MatrixXd& force() const { return R_; }  ///< 18 x 1, on the active nodes
  const Eigen::MatrixXd& tangent();                    ///< dR/du of the mode in use
  const Eigen::MatrixXd& damping();                    ///< dR/dv of the mode in use
  /// An orthonormal basis (first k columns of Q; k returned, 0: none) holding the rows or the
  /// columns of the current c1 K + c2 C, candidates in order of preference (docs/fe-core.md §5b):
  /// for the exact CTS first its 9 columns (the force pair, docs/contact-theory.md §4.2), then
  /// span{wheel DOFs, S^T} (12), in which the CTS's rows and the BP tangent's columns lie (the
  /// rail nodes enter only through the virtual rail node; the BP tangent's rail rows are S^T
  /// times its blocks).
  int tangentSubspace(Eigen::Matrix<double, 18, 12>& Q, int candidate) const;

  /// Converged step: counts transient steps, schedules auto training.
  void commit();
  void revertToLastCommit() { bpFormsThisStep_ = 0; }
  /// The analysis asks for the reference tangent (on) for a step redone after a BP failure, or
  /// returns to the network (off). Returns whether anything changed.
  bool useReferenceTangent(bool on);
  /// True while the network's tangent is in use (BP mode, or auto mode once trained).
  bool usingBP() const { return bp_ && moving_ && !reference_; }
  /// True when the state update and the tangent touch this contact's own state only: the
  /// kernel's tangents (CTS, perturbation) without sample recording (a BP network may be shared
  /// by several wheels, and training writes files and the console).
  bool concurrentSafe() const {
    return !bp_ && !recorder_ &&
           (opt_.tangent == WRITangent::CTS || opt_.tangent == WRITangent::Perturb ||
            opt_.tangent == WRITangent::PerturbForward);
  }
  /// Form the tangent now (tangent() and damping() then return it); an error is raised again by
  /// them.
  void prepareTangent() { ensureTangent(); }
  /// -fallback n with an interpreter that cannot redo a step (OpenSees): the (n+1)-th BP
  /// formation of a step switches to the reference tangent for the rest of the step instead of
  /// failing it (same converged answer: R is the kernel's). Counted as a fallback step.
  void setFallbackInStep(bool on) { fallbackInStep_ = on; }

  /// eleResponse / recorder Element names (docs/wri-element.md, "Responses").
  bool response(const std::vector<std::string>& args, std::vector<double>& out);
  /// Why a singular system may be this element's doing (empty: nothing to say): a wheel out of
  /// contact (at the committed state or at an iterate), or a static stage without creep.
  std::string singularHint(int wheelNode, bool atCommitted) const;

  int numSegments() const { return static_cast<int>(railCrd_.size()) - 1; }
  /// The rail segment holding x (clamped to the rail's ends), as locate() picks it.
  int segmentOf(double x) const;
  int segment() const { return seg_; }
  bool hasDamping() const { return opt_.setup.V > 0.0 && opt_.setup.creep != wri::CreepLaw::None; }
  long fallbackSteps() const { return fallbackSteps_; }
  const wri::ContactResult& contact() const { return result_; }
  long recordedSamples() const { return recorder_ ? static_cast<long>(recorder_->count()) : 0; }
  double station() const { return station_; }
  int tag() const { return tag_; }
  const WRIOptions& options() const { return opt_; }

 private:
  std::string who() const { return "element WRI " + std::to_string(tag_); }
  void ensureTangent();
  /// The steepest |contact angle| of the patches at the last evaluation [rad] (0: none).
  double steepestContactAngle() const;
  void bpTangent();
  void trainNow();

  int tag_;
  WRIOptions opt_;
  std::unique_ptr<wri::ContactKernel> kernel_;
  std::unique_ptr<wri::SampleWriter> recorder_;
  wri::BPWorkspace bpWork_;
  std::shared_ptr<const wri::BPNetwork> bp_;  ///< the network in use (null until trained)
  std::vector<wri::Sample> memory_;           ///< auto mode: samples until training
  long transientSteps_ = 0;                   ///< committed transient steps
  int bpFormsThisStep_ = 0;
  bool trainPending_ = false;
  bool reference_ = false;  ///< the analysis asked for the reference tangent (fallback)
  bool fallbackInStep_ = false;
  bool referenceThisStep_ = false;  ///< in-step fallback active until the next commit
  long fallbackSteps_ = 0, abandonedForms_ = 0, bpForms_ = 0;
  long domainForms_ = 0;  ///< reference-tangent formations outside the network's domain
  double trainSeconds_ = 0.0;
  double time_ = 0.0;  ///< domain time of the last locate
  Eigen::Vector3d wheelRef_;
  std::vector<Eigen::Vector3d> railCrd_;
  double seatShift_ = 0.0;  ///< -datum contact: how far the wheel was lowered to touch [m]
  double placement_ = 0.0;  ///< -datum contact: the wheel node's height above its nominal pose [m]
  /// -datum contact: the shift at the nominal pose, the placement kept (docs/wri-element.md).
  void seat();
  bool moving_ = false;
  double t0_ = 0.0;
  bool t0Set_ = false;
  double station_ = 0.0;  ///< reference station x of the contact (without the wheel's ux)
  int seg_ = 0;
  wri::SegmentGeometry geom_;
  wri::Vec18 u_, v_;
  wri::ContactResult result_;
  wri::ContactTangent tan_;
  wri::DampingBlocks damping_;  ///< -damping exact: the kernel's damping at the last update's state
  bool tangentValid_ = false;
  bool exactTangent_ = false;  ///< the tangent in use is the kernel's CTS (rank <= 9)
  Eigen::MatrixXd R_, K_, C_;  // R_ is 18x1
};

}  // namespace wrisees
