// The wheel-rail interaction element: a wheel node and the rail nodes it may pass; only the
// active portion (wheel + two rail nodes, 18 DOFs) is assembled, via the shared contact kernel.
#pragma once
#include <Eigen/Dense>
#include <memory>
#include <string>
#include <vector>

#include "WRIOptions.h"
#include "wri/SampleFile.h"
#include "wrisees/Element.h"

namespace wrisees {

class WRIElement : public Element {
 public:
  /// How far past an end rail node the wheel's own ux may carry the contact (docs/wri-element.md).
  static constexpr double kRailEndTolerance = 1e-3;
  /// -datum contact moves the wheel at most this far to touch; more is a placement error.
  static constexpr double kMaxSeatShift = 5e-3;
  WRIElement(int tag, int wheelNode, std::vector<int> railNodes, WRIOptions opt);
  const char* typeName() const override { return "WRI"; }

  void update() override;
  MatRef tangent() override;
  MatRef damping() override;
  VecRef resistingForce() override { return R_; }
  VecRef resistingForceIncInertia() override { return R_; }
  bool isLinear() const override { return false; }
  bool hasElementDamping() const override { return opt_.setup.V > 0.0 && opt_.setup.creep != wri::CreepLaw::None; }
  bool takesRayleigh() const override { return false; }

  int numSegments() const override { return static_cast<int>(railX_.size()) - 1; }
  int activeSegment() const override { return seg_; }
  std::vector<int> segmentNodes(int seg) const override { return {0, seg + 1, seg + 2}; }
  const std::vector<Node*>& activeNodes() const override { return active_; }
  void startAnalysis(bool transient, double time) override;
  bool response(const std::vector<std::string>& args, std::vector<double>& out) override;
  void commit() override;
  void revertToLastCommit() override { bpFormsThisStep_ = 0; }
  bool useReferenceTangent(bool on) override;
  std::string singularHint() const override;

  /// True while the network's tangent is in use (BP mode, or auto mode once trained).
  bool usingBP() const { return bp_ && moving_ && !reference_; }
  long fallbackSteps() const { return fallbackSteps_; }

  const wri::ContactResult& contact() const { return result_; }
  /// Samples written so far (0 when not recording).
  long recordedSamples() const { return recorder_ ? static_cast<long>(recorder_->count()) : 0; }
  double station() const { return station_; }

 protected:
  void setUp(Domain& d) override;

 private:
  /// Active segment for the station x moved by the wheel's trial ux.
  void locate(double x, double ux);
  void ensureTangent();
  void bpTangent();
  void trainNow();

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
  long fallbackSteps_ = 0, abandonedForms_ = 0, bpForms_ = 0;
  double trainSeconds_ = 0.0;
  Domain* domain_ = nullptr;
  std::vector<double> railX_;
  Eigen::Vector3d wheelRef_;
  double seatShift_ = 0.0;  ///< -datum contact: how far the wheel was lowered to touch [m]
  bool moving_ = false;
  double t0_ = 0.0;
  bool t0Set_ = false;
  double station_ = 0.0;  ///< reference station x of the contact (without the wheel's ux)
  int seg_ = 0;
  std::vector<Node*> active_;
  wri::SegmentGeometry geom_;
  wri::Vec18 u_, v_;
  wri::ContactResult result_;
  wri::ContactTangent tan_;
  bool tangentValid_ = false;
  Eigen::MatrixXd R_, K_, C_;  // R_ is 18x1
};

}  // namespace wrisees
