#include "WRIContact.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "wri/bpts/BPTraining.h"
#include "wri/contact/TangentColumns.h"
#include "wrisees/Error.h"

namespace wrisees {

WRIContact::WRIContact(int tag, WRIOptions opt) : tag_(tag), opt_(std::move(opt)) {
  R_.setZero(18, 1);
  K_.setZero(18, 18);
  C_.setZero(18, 18);
  u_.setZero();
  v_.setZero();
}

void WRIContact::setUp(const Eigen::Vector3d& wheel, const std::vector<Eigen::Vector3d>& rails,
                       const std::vector<int>& railTags) {
  if (rails.size() < 2) throw InputError(who() + ": -rail needs at least two rail nodes");
  for (std::size_t k = 1; k < rails.size(); ++k)
    if (!(rails[k].x() > rails[k - 1].x()))
      throw InputError(who() + ": rail nodes must be listed in increasing x (node " +
                       std::to_string(k < railTags.size() ? railTags[k] : 0) + " at x = " +
                       std::to_string(rails[k].x()) + ")");
  railCrd_ = rails;
  wheelRef_ = wheel;
  // Nominal lateral position (docs/wri-element.md): the wheel node is the tread datum; the
  // rail-profile origin sits where the gauge rule puts it relative to the datum.
  wri::ContactSetup s = opt_.setup;
  const double side = s.side;
  double dNominal = 0.0;
  if (opt_.railOffsetGiven) dNominal = opt_.railOffset;
  else if (opt_.standardGauge) dNominal = wri::railOriginForGauge(*s.rail, s.cant) - 0.75;
  const double relative = side * (rails[0].y() - wheelRef_.y());
  s.railOffset = dNominal - relative;
  kernel_ = std::make_unique<wri::ContactKernel>(s);
  if (opt_.tangent == WRITangent::BP) {
    if (!opt_.bp) throw InputError(who() + ": -tangent BP needs -bp networkFile");
    bp_ = opt_.bp;
    try {
      wri::layoutOf(*opt_.bp);
    } catch (const std::exception& e) {
      throw InputError(who() + ": -bp: " + e.what());
    }
  }
  if (!opt_.recordFile.empty()) {
    try {
      recorder_ = std::make_unique<wri::SampleWriter>(opt_.recordFile, opt_.kernelMode(), s.side);
    } catch (const std::exception& e) {
      throw InputError(who() + ": -record: " + e.what());
    }
  }
  locate(time_, 0.0);
  if (opt_.seatOnRail) seat();
  locate(time_, 0.0);  // the seated wheel's geometry
  evaluate(wri::Vec18::Zero(), wri::Vec18::Zero());
}

void WRIContact::seat() {
  // docs/wri-element.md, "Vertical datum": the shift is found at the nominal pose — the wheel
  // centre r0 above the rail top at the station, no roll or yaw — so it is what the profiles'
  // datums (and the irregularity at the station) disagree by; the user's own overlap or gap,
  // the wheel node's height above or below that pose, is kept on top of it.
  const double xi = (station_ - geom_.railI.x()) / (geom_.railJ.x() - geom_.railI.x());
  const double zNominal = (1.0 - xi) * geom_.railI.z() + xi * geom_.railJ.z() + opt_.setup.railTop + opt_.setup.r0;
  placement_ = wheelRef_.z() - zNominal;
  // A wheel on its nominal height up to the round-off of that sum: the pose as placed (what the
  // shift was always computed from there, so such models keep their numbers bit for bit).
  const bool atNominal = std::fabs(placement_) <= 1e-12;
  if (atNominal) placement_ = 0.0;
  wri::SegmentGeometry nominal = geom_;
  nominal.wheel.z() = atNominal ? wheelRef_.z() : zNominal;
  const double total = kernel_->touchingShift(nominal);
  double profiles = total;
  if (opt_.setup.irregularity) {
    wri::ContactSetup plain = kernel_->setup();
    plain.irregularity.reset();
    profiles = wri::ContactKernel(plain).touchingShift(nominal);
  }
  char msg[400];
  if (std::fabs(profiles) > kMaxSeatShift) {
    std::snprintf(msg, sizeof msg,
                  ": at the nominal pose (wheel centre r0 = %.4g m above the rail top) the wheel profile is %.2f mm %s "
                  "the rail profile (more than %.0f mm): check -r0, -railTop and the profiles' datums "
                  "(-wheelFileDatum, -railFileDatum), or give -datum nodes to keep the coordinates as they are",
                  opt_.setup.r0, 1e3 * std::fabs(profiles), profiles > 0 ? "above" : "into", 1e3 * kMaxSeatShift);
    throw InputError(who() + msg);
  }
  if (std::fabs(placement_) > kMaxSeatShift) {
    std::snprintf(msg, sizeof msg,
                  ": the wheel node is %.2f mm %s its nominal height (wheel centre r0 = %.4g m above the rail top; "
                  "more than %.0f mm, a placement error); place it there (a deliberate overlap or gap of up to %.0f mm "
                  "is kept), or give -datum nodes to keep the coordinates as they are",
                  1e3 * std::fabs(placement_), placement_ > 0 ? "above" : "below", opt_.setup.r0,
                  1e3 * kMaxSeatShift, 1e3 * kMaxSeatShift);
    throw InputError(who() + msg);
  }
  seatShift_ = total;
  wheelRef_.z() -= seatShift_;
}

void WRIContact::startAnalysis(bool transient, double time) {
  moving_ = transient;
  if (transient && !t0Set_) {
    t0_ = time;
    t0Set_ = true;
  }
}

int WRIContact::segmentOf(double x) const {
  const int nseg = numSegments();
  int k = seg_;  // the search starts from the last segment: O(1) while rolling
  while (k > 0 && x < railCrd_[k].x()) --k;
  while (k < nseg - 1 && x >= railCrd_[k + 1].x()) ++k;
  return k;
}

int WRIContact::locate(double time, double ux) {
  time_ = time;
  // Station: x = x_wheel + V (t - t0) during transient analyses (the wheel's own ux is added
  // by the kernel so that the shape-function dependence is in the tangent).
  station_ = wheelRef_.x() + ((moving_ && t0Set_) ? opt_.setup.V * (time - t0_) : 0.0);
  double x = station_;
  const double xFirst = railCrd_.front().x(), xLast = railCrd_.back().x();
  auto range = [&] {
    return " (rail nodes from x = " + std::to_string(xFirst) + " to " + std::to_string(xLast) + ")";
  };
  // The station (time and speed alone) beyond the rail is the model's end: an error. The wheel's
  // own ux may carry the contact up to kRailEndTolerance past an end node, where the end
  // segment's shape functions extend smoothly (a wheel starting on the first node must survive
  // a nanometre of backward motion); further, it is a diverging iterate: a failed step.
  if (x < xFirst - 1e-12 || x > xLast + 1e-12)
    throw InputError(who() + ": the wheel's station x = " + std::to_string(x) + " m at t = " + std::to_string(time) +
                     " s has run past the end of its rail" + range() + "; extend the rail or stop the run earlier");
  if (x + ux < xFirst - kRailEndTolerance || x + ux > xLast + kRailEndTolerance)
    throw StepFailure(who() + ": the trial wheel displacement ux = " + std::to_string(ux) + " m carries the contact more than " +
                      std::to_string(kRailEndTolerance) + " m past the end of the rail (a diverging iteration)" + range());
  // docs/wri-element.md, "Irregularity": the file must cover every station the wheel reaches.
  if (const auto& irr = opt_.setup.irregularity) {
    if (x < irr->xmin() - 1e-12 || x > irr->xmax() + 1e-12)
      throw InputError(who() + ": the wheel's station x = " + std::to_string(x) + " m at t = " + std::to_string(time) +
                       " s is outside its -irregularity file (x from " + std::to_string(irr->xmin()) + " to " +
                       std::to_string(irr->xmax()) + " m); extend the file or stop the run earlier");
    if (x + ux < irr->xmin() - kRailEndTolerance || x + ux > irr->xmax() + kRailEndTolerance)
      throw StepFailure(who() + ": the trial wheel displacement ux = " + std::to_string(ux) +
                        " m carries the contact past the end of its -irregularity file (a diverging iteration)");
  }
  x += ux;
  const int k = segmentOf(x);
  seg_ = k;
  geom_.wheel = wheelRef_;
  geom_.railI = railCrd_[k];
  geom_.railJ = railCrd_[k + 1];
  geom_.xStation = station_;
  // Static stages: no rolling, so no creep, unless -staticCreep rolling (docs/wri-element.md).
  geom_.rolling = moving_ || opt_.staticRolling;
  return seg_;
}

void WRIContact::evaluate(const wri::Vec18& u, const wri::Vec18& v) {
  u_ = u;
  v_ = v;
  // -damping exact: the creep damping comes with the force at little extra cost (the BP
  // tangent of this state uses it; static stages have no creep, so it is zero there).
  if (opt_.exactDamping) result_ = kernel_->evaluate(geom_, u_, v_, damping_);
  else result_ = kernel_->evaluate(geom_, u_, v_);
  if (!result_.R.allFinite()) throw StepFailure(who() + ": non-finite contact force (diverging iteration)");
  R_ = result_.R;
  tangentValid_ = false;
}

void WRIContact::bpTangent() {
  // BPTS (paper Eq. 4) in transient analyses (the network is trained on them; static stages
  // such as the gravity preload use the reference tangent): the network gives dR_w/du and
  // dR_r/du (and /dv); the rail-node rows follow from the shape functions, R_b = S^T R_r.
  // R itself stays the kernel's, so converged answers are exact.
  ++bpFormsThisStep_;
  ++bpForms_;
  const wri::Mat6x12 S = kernel_->shapeMatrix(geom_, u_);
  wri::predictTangentBlocks(*bp_, u_, v_, result_.xi, S, bpWork_, tan_.dRw_du, tan_.dRr_du, tan_.dRw_dv,
                            tan_.dRr_dv);
  if (opt_.exactDamping) {  // the kernel's damping (docs/contact-theory.md §4.1)
    wri::expandToRailNodes(damping_.dRw, S, tan_.dRw_dv);
    wri::expandToRailNodes(damping_.dRr, S, tan_.dRr_dv);
  }
  K_.topRows(6) = tan_.dRw_du;
  K_.bottomRows(12).noalias() = S.transpose() * tan_.dRr_du;
  C_.topRows(6) = tan_.dRw_dv;
  C_.bottomRows(12).noalias() = S.transpose() * tan_.dRr_dv;
  if (result_.nPatches == 0) {  // lift-off: exactly zero, whatever the network says
    K_.setZero();
    C_.setZero();
  }
}

int WRIContact::tangentSubspace(Eigen::Matrix<double, 18, 12>& Q, int candidate) const {
  if (candidate > (exactTangent_ ? 1 : 0)) return 0;
  wri::Mat6x12 S;
  if (exactTangent_ && candidate == 0) {
    const wri::Mat6x12 dS = kernel_->shapeSlope(geom_, u_, &S);
    Eigen::Matrix<double, 18, 9> basis;
    wri::exactTangentColumns(result_, S, dS, basis);
    Q.leftCols<9>() = basis;
    return 9;
  }
  S = kernel_->shapeMatrix(geom_, u_);
  const Eigen::HouseholderQR<Eigen::Matrix<double, 12, 6>> qr(S.transpose());
  Q.setZero();
  Q.topLeftCorner<6, 6>().setIdentity();
  Q.bottomRightCorner<12, 6>() = qr.householderQ() * Eigen::Matrix<double, 12, 6>::Identity();
  return 12;
}

double WRIContact::steepestContactAngle() const {
  double a = 0.0;
  for (int k = 0; k < result_.nPatches; ++k) a = std::max(a, std::fabs(result_.patch[k].contactAngle));
  return a;
}

void WRIContact::ensureTangent() {
  if (tangentValid_) return;
  if (trainPending_ && moving_) trainNow();
  // A network trained on a contact regime (wriTrain -maxContactAngle) is not asked outside it:
  // this formation takes the reference tangent (result_ is this very state's evaluation).
  const bool networkAsked = usingBP() && !referenceThisStep_;
  const bool outsideDomain = networkAsked && bp_->maxContactAngle() > 0 &&
                             steepestContactAngle() > bp_->maxContactAngle();
  if (outsideDomain) ++domainForms_;
  if (networkAsked && !outsideDomain) {
    if (opt_.fallbackIter > 0 && bpFormsThisStep_ >= opt_.fallbackIter) {
      ++abandonedForms_;
      if (!fallbackInStep_)
        throw StepFailure(who() + ": the BP tangent did not converge in " + std::to_string(opt_.fallbackIter) +
                          " iterations");
      referenceThisStep_ = true;
      ++fallbackSteps_;
    } else {
      bpTangent();
      tangentValid_ = true;
      exactTangent_ = false;
      return;
    }
  }
  // Same state as the last update: its search is reused.
  kernel_->evaluate(geom_, u_, v_, opt_.kernelMode(), tan_, opt_.perturbStep, &result_.peaks);
  K_ = tan_.K;
  C_ = tan_.C;
  tangentValid_ = true;
  exactTangent_ = opt_.kernelMode() == wri::TangentMode::CTS;
  const bool collect = opt_.tangent == WRITangent::Auto && !bp_ && moving_;
  if ((recorder_ || collect) && result_.nPatches > 0) {
    // One sample per Newton iteration (paper §2.2 step 1): X = [u; v], Y = the blocks of Eq. (4).
    wri::Sample smp;
    smp.time = time_;
    smp.xi = result_.xi;
    smp.segment = seg_;
    smp.L = geom_.railJ.x() - geom_.railI.x();
    smp.contactAngle = steepestContactAngle();
    smp.u = u_;
    smp.v = v_;
    smp.dRw_du = tan_.dRw_du;
    smp.dRr_du = tan_.dRr_du;
    smp.dRw_dv = tan_.dRw_dv;
    smp.dRr_dv = tan_.dRr_dv;
    if (recorder_) {
      try {
        recorder_->write(smp);
      } catch (const std::exception& e) {
        throw InputError(who() + ": -record: " + e.what());
      }
    }
    if (collect) memory_.push_back(smp);
  }
}

void WRIContact::commit() {
  bpFormsThisStep_ = 0;
  referenceThisStep_ = false;
  if (!moving_) return;
  ++transientSteps_;
  // Train at the next tangent formation (inside the analysis' error handling, not here).
  if (opt_.tangent == WRITangent::Auto && !bp_ && transientSteps_ >= opt_.trainAfter) trainPending_ = true;
}

void WRIContact::trainNow() {
  // Paper §2.2, end: train once enough samples exist, then continue with the network.
  wri::TrainingSummary sum;
  std::shared_ptr<wri::BPNetwork> net;
  try {
    net = std::make_shared<wri::BPNetwork>(wri::trainFromSamples(memory_, opt_.trainInputs, opt_.train, &sum));
    if (!opt_.bpOut.empty()) net->save(opt_.bpOut);
  } catch (const std::exception& e) {
    throw NumericalError(who() + ": -tangent auto: training after " + std::to_string(transientSteps_) +
                         " steps failed: " + e.what());
  }
  trainSeconds_ = sum.seconds;
  std::string domain;
  if (sum.maxContactAngle > 0)
    domain = ", on the states up to " + std::to_string(sum.maxContactAngle) + " rad (" +
             std::to_string(sum.outsideDomain) + " steeper left out)";
  std::fprintf(stderr,
               "%s: trained the BP tangent on %d samples%s after %ld steps in %.1f s (validation MSE K %.2e-%.2e, "
               "C %.2e-%.2e); continuing with the BPTS\n",
               who().c_str(), sum.samples, domain.c_str(), transientSteps_, sum.seconds, sum.mseK[0], sum.mseK[1],
               sum.mseC[0], sum.mseC[1]);
  bp_ = net;
  trainPending_ = false;
  memory_.clear();
  memory_.shrink_to_fit();
}

bool WRIContact::useReferenceTangent(bool on) {
  if (!on) {
    reference_ = false;
    return false;
  }
  if (opt_.fallbackIter < 0 || !usingBP()) return false;
  reference_ = true;
  bpFormsThisStep_ = 0;
  ++fallbackSteps_;
  return true;
}

const Eigen::MatrixXd& WRIContact::tangent() {
  ensureTangent();
  return K_;
}

const Eigen::MatrixXd& WRIContact::damping() {
  ensureTangent();
  return C_;
}

bool WRIContact::response(const std::vector<std::string>& args, std::vector<double>& out) {
  if (args.empty()) return false;
  const std::string& a = args[0];
  const wri::ContactResult& r = result_;
  const bool c = r.nPatches > 0;
  const wri::PatchInfo& p = r.patch[0];
  out.clear();
  if (a == "contactForce") {
    // N, Fx, Fy, Mz of each patch (the second patch is zero when there is none).
    for (int k = 0; k < 2; ++k) {
      const wri::PatchInfo& q = r.patch[k];
      const bool on = k < r.nPatches;
      out.insert(out.end(), {on ? q.N : 0.0, on ? q.Fx : 0.0, on ? q.Fy : 0.0, on ? q.Mz : 0.0});
    }
  } else if (a == "globalForce" || a == "force") {
    // Force and moment exerted on the wheel node by the rail (= -R_w).
    for (int i = 0; i < 6; ++i) out.push_back(-r.Rw[i]);
  } else if (a == "penetration") {
    out = {c ? p.penetration : 0.0, c ? p.normalApproach : 0.0};
  } else if (a == "contactPoint") {
    out = {c ? p.sWheel : 0.0, c ? p.uRail : 0.0, c ? p.contactAngle : 0.0, c ? p.rollingRadius : 0.0};
  } else if (a == "contactPatches") {
    // Every patch (kMaxPatches, largest normal force first; zeros without): s on the wheel, u on
    // the rail, contact angle, lead ahead of the axle plane, semi-axes a, b, Hertz peak pressure
    // p0, and the global contact point (docs/wri-element.md, "Responses").
    for (int k = 0; k < wri::kMaxPatches; ++k) {
      const wri::PatchInfo& q = r.patch[k];
      if (k >= r.nPatches) {
        out.insert(out.end(), 10, 0.0);
        continue;
      }
      out.insert(out.end(), {q.sWheel, q.uRail, q.contactAngle, q.lead, q.a, q.b, q.p0, q.point.x(),
                             q.point.y(), q.point.z()});
    }
  } else if (a == "creepage") {
    out = {c ? p.xi_x : 0.0, c ? p.xi_y : 0.0, c ? p.spin : 0.0};
  } else if (a == "QP") {
    // P: vertical wheel load; Q: lateral force of the wheel on the rail, + towards the
    // field side (flange pushing the rail outwards). Q/P is the derailment quotient.
    const double P = r.Rr[2];
    const double Q = -opt_.setup.side * r.Rr[1];
    out = {P > 0.0 ? Q / P : 0.0, P};
  } else if (a == "state") {
    // Everything the kernel saw at the last update, to replay it (tools/wri_continuity_scan
    // replay): station, wheel and rail-node reference coordinates, u (18), v (18), rolling,
    // and the rail-profile offset the element derived from the nodes.
    out = {geom_.xStation};
    for (const Eigen::Vector3d* x : {&geom_.wheel, &geom_.railI, &geom_.railJ})
      out.insert(out.end(), {x->x(), x->y(), x->z()});
    for (int i = 0; i < 18; ++i) out.push_back(u_[i]);
    for (int i = 0; i < 18; ++i) out.push_back(v_[i]);
    out.push_back(geom_.rolling ? 1.0 : 0.0);
    out.push_back(kernel_->setup().railOffset);
  } else if (a == "patchForce") {
    // Force of the wheel on the rail of the two largest patches in global (= track) axes:
    // -(N n + Fx t1 + Fy t2), t1 = x, t2 = n x t1 (docs/wri-element.md).
    for (int k = 0; k < 2; ++k) {
      const wri::PatchInfo& q = r.patch[k];
      if (k >= r.nPatches) {
        out.insert(out.end(), {0.0, 0.0, 0.0});
        continue;
      }
      const Eigen::Vector3d t1(1.0, 0.0, 0.0), t2 = q.normal.cross(t1);
      const Eigen::Vector3d F = -(q.N * q.normal + q.Fx * t1 + q.Fy * t2);
      out.insert(out.end(), {F.x(), F.y(), F.z()});
    }
  } else if (a == "flangeAngle") {
    // The wheel profile's steepest flange-face angle to the axle [rad] (Nadal's beta): sampled
    // every 0.05 mm where the radius grows towards the flange (dF/ds < 0).
    const wri::Profile& w = *opt_.setup.wheel;
    double beta = 0.0;
    for (double s = w.xmin; s <= w.xmax; s += 5e-5) beta = std::max(beta, std::atan(-w.eval(s).f1));
    out = {beta};
  } else if (a == "datum") {
    // how far -datum contact lowered the wheel (at the nominal pose it then just touches) and
    // the user's placement above (+) or below (-) that pose, kept [m]
    out = {seatShift_, placement_};
  } else if (a == "segment") {
    out = {static_cast<double>(seg_), r.xi};
  } else if (a == "samples") {
    out = {static_cast<double>(recordedSamples())};
  } else if (a == "fallbacks" || a == "bpStats") {
    // steps redone with the reference tangent, BP tangent formations (all, abandoned),
    // whether the network is in use, training time [s], reference-tangent formations at
    // states outside the network's domain (-maxContactAngle)
    out = {static_cast<double>(fallbackSteps_), static_cast<double>(bpForms_), static_cast<double>(abandonedForms_),
           bp_ ? 1.0 : 0.0, trainSeconds_, static_cast<double>(domainForms_)};
  } else if (a == "patches") {
    out = {static_cast<double>(r.nPatches)};
  } else if (a == "tangent" || a == "damping") {
    ensureTangent();  // the matrices the element assembles (CTS, perturbation or BP)
    const Eigen::MatrixXd& M = a == "tangent" ? K_ : C_;
    for (int i = 0; i < 18; ++i)
      for (int j = 0; j < 18; ++j) out.push_back(M(i, j));
  } else {
    return false;
  }
  return true;
}

std::string WRIContact::singularHint(int wheelNode, bool atCommitted) const {
  const std::string node = wheelNode >= 0 ? " " + std::to_string(wheelNode) : "";
  if (result_.nPatches > 0) {
    // docs/wri-element.md, "Static stages": without rolling there is no creep, so the contact
    // holds the wheel only along its normals.
    if (moving_ || opt_.setup.creep == wri::CreepLaw::None) return "";
    if (opt_.staticRolling)
      return who() + ": in a static analysis steady-rolling creep (-staticCreep rolling) depends on the wheel's pose and "
                     "velocities, not on its position along the rail, so nothing of it restrains the longitudinal "
                     "displacement (dof 1) of wheel node" + node + "; fix or prescribe it (sp) for the static stage";
    return who() + ": in a static analysis the wheel does not roll, so its contact gives no creep forces and "
                   "restrains neither the longitudinal displacement (dof 1) nor the yaw (dof 6) of wheel node" + node +
           "; if nothing else holds them, fix or prescribe them (sp) for the static stage, add a spring, or give "
           "-staticCreep rolling (steady-rolling creep forces in static analyses)";
  }
  const double c = kernel_ ? kernel_->lastClearance() : 0.0;
  char gap[64] = "";
  if (std::isfinite(c) && c > 0.0) std::snprintf(gap, sizeof gap, " (gap %.3g mm)", 1e3 * c);
  return who() + ": the wheel is not in contact with its rail" + gap + ", so nothing holds it against the rail" +
         (atCommitted ? std::string(" (at the last committed state)")
                      : std::string(" (at the Newton iterate that was factorised, which a diverging iteration may "
                                    "have carried far from any real state)"));
}

}  // namespace wrisees
