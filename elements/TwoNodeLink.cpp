#include "TwoNodeLink.h"

#include <iostream>
#include <string>

#include "wrisees/Domain.h"
#include "wrisees/Error.h"

namespace wrisees {

TwoNodeLink::TwoNodeLink(int tag, int iNode, int jNode, int ndm,
                         std::vector<std::unique_ptr<UniaxialMaterial>> mats, std::vector<int> dirs,
                         TwoNodeLinkOptions opt)
    : Element(tag, {iNode, jNode}), ndm_(ndm), mats_(std::move(mats)), dirs_(std::move(dirs)),
      opt_(std::move(opt)) {}

void TwoNodeLink::setUp(Domain&) {
  const std::string who = "element twoNodeLink " + std::to_string(tag());
  const int ndf = nodes_[0]->ndf();
  if (nodes_[1]->ndf() != ndf) throw InputError(who + ": the two nodes have different numbers of DOFs");
  const bool ok = (ndm_ == 2 && (ndf == 2 || ndf == 3)) || (ndm_ == 3 && (ndf == 3 || ndf == 6));
  if (!ok) throw InputError(who + ": cannot handle ndm " + std::to_string(ndm_) + " with ndf " + std::to_string(ndf));
  const int maxDir = ndm_ == 2 ? (ndf == 3 ? 3 : 2) : ndf;
  for (int d : dirs_)
    if (d < 0 || d >= maxDir)
      throw InputError(who + ": -dir " + std::to_string(d + 1) + " is out of range 1.." + std::to_string(maxDir));

  Eigen::Vector3d xp = nodes_[1]->crd() - nodes_[0]->crd();
  if (ndm_ == 2) xp[2] = 0;
  L_ = xp.norm();
  Eigen::Vector3d x;
  if (opt_.x) {
    x = opt_.x->normalized();
    if (L_ > 1e-14 && (xp / L_ - x).norm() > 1e-12)
      std::cerr << "WARNING " << who << ": ignoring nodes and using the -orient x vector\n";
  } else {
    if (L_ <= 1e-14)
      throw InputError(who + ": zero length needs -orient x1 x2 x3 y1 y2 y3 (OpenSees would give NaN)");
    x = xp / L_;
  }
  Eigen::Vector3d y;
  if (ndm_ == 2) {
    y = Eigen::Vector3d(-x[1], x[0], 0);
  } else if (opt_.yp) {
    y = *opt_.yp;
  } else {
    y = Eigen::Vector3d(0, 1, 0);
    if ((x - Eigen::Vector3d(0, 1, 0)).norm() < 1e-14) y = Eigen::Vector3d(-1, 0, 0);
    if ((x + Eigen::Vector3d(0, 1, 0)).norm() < 1e-14) y = Eigen::Vector3d(1, 0, 0);
  }
  Eigen::Vector3d z = x.cross(y);
  y = z.cross(x);
  if (y.norm() < 1e-14 || z.norm() < 1e-14)
    throw InputError(who + ": invalid orientation vectors (y is parallel to x)");
  trans_.row(0) = x.normalized();
  trans_.row(1) = y.normalized();
  trans_.row(2) = z.normalized();

  const int n = numDOF_, half = ndf;
  Tgl_.setZero(n, n);
  for (int node = 0; node < 2; ++node) {
    const int o = node * half;
    if (ndm_ == 2) {
      Tgl_.block(o, o, 2, 2) = trans_.block<2, 2>(0, 0);
      if (ndf == 3) Tgl_(o + 2, o + 2) = trans_(2, 2);
    } else {
      Tgl_.block(o, o, 3, 3) = trans_;
      if (ndf == 6) Tgl_.block(o + 3, o + 3, 3, 3) = trans_;
    }
  }
  const int nd = static_cast<int>(dirs_.size());
  Tlb_.setZero(nd, n);
  for (int i = 0; i < nd; ++i) {
    const int d = dirs_[i];
    Tlb_(i, d) = -1.0;
    Tlb_(i, d + half) = 1.0;
    if (ndm_ == 2 && ndf == 3 && d == 1) {
      Tlb_(i, 2) = -opt_.shearDistY * L_;
      Tlb_(i, 5) = -(1.0 - opt_.shearDistY) * L_;
    }
    if (ndm_ == 3 && ndf == 6) {
      if (d == 1) {
        Tlb_(i, 5) = -opt_.shearDistY * L_;
        Tlb_(i, 11) = -(1.0 - opt_.shearDistY) * L_;
      } else if (d == 2) {
        Tlb_(i, 4) = opt_.shearDistZ * L_;
        Tlb_(i, 10) = (1.0 - opt_.shearDistZ) * L_;
      }
    }
  }
  B_ = Tlb_ * Tgl_;
  K_.setZero(n, n);
  K0_.setZero(n, n);
  C_.setZero(n, n);
  Cmat_.setZero(n, n);
  kl_.setZero(n, n);
  work_.setZero(n, n);
  M_.setZero(n, n);
  if (opt_.mass != 0.0)
    for (int i = 0; i < ndm_; ++i) M_(i, i) = M_(i + half, i + half) = 0.5 * opt_.mass;
  for (Eigen::VectorXd* v : {&ug_, &vg_, &ul_, &uldot_, &ql_, &P_}) v->setZero(n);
  for (Eigen::VectorXd* v : {&ub_, &ubdot_, &q_}) v->setZero(nd);
  update();
  // Linear materials: K, K0 and the material damping are constant; form them once.
  cacheValid_ = false;
  formLocal(K_, 0, true);
  formLocal(K0_, 1, false);
  formLocal(Cmat_, 2, false);
  cacheValid_ = true;
}

void TwoNodeLink::update() {
  gatherTrialDisp(ug_);
  gatherTrialVel(vg_);
  ub_.noalias() = B_ * ug_;
  ubdot_.noalias() = B_ * vg_;
  if (!opt_.pDelta.empty()) ul_.noalias() = Tgl_ * ug_;  // P-Delta needs local displacements
  for (std::size_t i = 0; i < mats_.size(); ++i) mats_[i]->setTrial(ub_[i], ubdot_[i]);
}

void TwoNodeLink::addPDelta(Eigen::VectorXd* pl, Eigen::MatrixXd* kl) const {
  // OpenSees TwoNodeLink::addPDeltaForces / addPDeltaStiff (3D 12-DOF and 2D forms).
  if (opt_.pDelta.empty()) return;
  double N = 0.0;
  for (std::size_t i = 0; i < dirs_.size(); ++i)
    if (dirs_[i] == 0) N = mats_[i]->stress();
  if (N == 0.0) return;
  const int half = numDOF_ / 2;
  std::vector<double> r(4, 0.0);
  if (opt_.pDelta.size() == 4) r = opt_.pDelta;
  else { r[2] = opt_.pDelta[0]; r[3] = opt_.pDelta[1]; }
  const double d1 = ul_[1 + half] - ul_[1];
  const double d2 = ndm_ > 2 ? ul_[2 + half] - ul_[2] : 0.0;
  for (int d : dirs_) {
    if (d == 1) {
      double f = (1.0 - r[2] - r[3]) * N / L_;
      if (pl) { (*pl)[1] -= f * d1; (*pl)[1 + half] += f * d1; }
      if (kl) { (*kl)(1, 1) += f; (*kl)(1, 1 + half) -= f; (*kl)(1 + half, 1) -= f; (*kl)(1 + half, 1 + half) += f; }
    } else if (d == 2 && ndm_ == 3) {
      double f = (1.0 - r[0] - r[1]) * N / L_;
      if (pl) { (*pl)[2] -= f * d2; (*pl)[2 + half] += f * d2; }
      if (kl) { (*kl)(2, 2) += f; (*kl)(2, 2 + half) -= f; (*kl)(2 + half, 2) -= f; (*kl)(2 + half, 2 + half) += f; }
    } else if (d == 2 && ndm_ == 2 && half == 3) {
      if (pl) { (*pl)[2] += r[2] * N * d1; (*pl)[5] += r[3] * N * d1; }
      if (kl) { (*kl)(2, 1) -= r[2] * N; (*kl)(2, 4) += r[2] * N; (*kl)(5, 1) -= r[3] * N; (*kl)(5, 4) += r[3] * N; }
    } else if (d == 4 && half == 6) {
      if (pl) { (*pl)[4] -= r[0] * N * d2; (*pl)[10] -= r[1] * N * d2; }
      if (kl) { (*kl)(4, 2) += r[0] * N; (*kl)(4, 8) -= r[0] * N; (*kl)(10, 2) += r[1] * N; (*kl)(10, 8) -= r[1] * N; }
    } else if (d == 5 && half == 6) {
      if (pl) { (*pl)[5] += r[2] * N * d1; (*pl)[11] += r[3] * N * d1; }
      if (kl) { (*kl)(5, 1) -= r[2] * N; (*kl)(5, 7) += r[2] * N; (*kl)(11, 1) -= r[3] * N; (*kl)(11, 7) += r[3] * N; }
    }
  }
}

void TwoNodeLink::formLocal(Eigen::MatrixXd& out, int which, bool withPDelta) {
  // which: 0 tangent, 1 initial tangent, 2 damping tangent (diagonal basic matrices).
  kl_.setZero();
  for (std::size_t i = 0; i < mats_.size(); ++i) {
    const double k = which == 0 ? mats_[i]->tangent()
                     : which == 1 ? mats_[i]->initialTangent() : mats_[i]->dampTangent();
    if (k != 0.0) kl_.noalias() += k * (Tlb_.row(i).transpose() * Tlb_.row(i));
  }
  if (withPDelta) addPDelta(nullptr, &kl_);
  work_.noalias() = kl_ * Tgl_;
  out.noalias() = Tgl_.transpose() * work_;
}

MatRef TwoNodeLink::tangent() {
  if (!cacheValid_ || !isLinear()) formLocal(K_, 0, true);
  return K_;
}

MatRef TwoNodeLink::initialTangent() {
  if (!cacheValid_ || !isLinear()) formLocal(K0_, 1, false);
  return K0_;
}

MatRef TwoNodeLink::damping() {
  if (cacheValid_ && isLinear() && !(opt_.doRayleigh && hasRayleigh())) return Cmat_;
  formLocal(Cmat_, 2, false);
  C_ = Cmat_;
  if (opt_.doRayleigh && hasRayleigh()) addRayleighDamping(C_);
  return C_;
}

VecRef TwoNodeLink::resistingForce() {
  for (std::size_t i = 0; i < mats_.size(); ++i) q_[i] = mats_[i]->stress();
  if (opt_.pDelta.empty()) {
    P_.noalias() = B_.transpose() * q_;
    return P_;
  }
  ql_.noalias() = Tlb_.transpose() * q_;
  addPDelta(&ql_, nullptr);
  P_.noalias() = Tgl_.transpose() * ql_;
  return P_;
}

VecRef TwoNodeLink::resistingForceIncInertia() {
  resistingForce();
  workP_ = P_;
  if (opt_.doRayleigh && hasRayleigh()) {
    gatherTrialVel(workV_);
    workC_.setZero();
    addRayleighDamping(workC_);
    workP_.noalias() += workC_ * workV_;
  }
  if (opt_.mass != 0.0) {
    gatherTrialAccel(workA_);
    workP_.noalias() += M_ * workA_;
  }
  return workP_;
}

bool TwoNodeLink::isLinear() const {
  if (!opt_.pDelta.empty()) return false;
  for (auto& m : mats_)
    if (!m->isLinear()) return false;
  return true;
}

bool TwoNodeLink::dependsOnRates() const {
  for (auto& m : mats_)
    if (m->rateDependent()) return true;
  return false;
}

bool TwoNodeLink::hasElementDamping() const {
  for (auto& m : mats_)
    if (m->dampTangent() != 0.0) return true;
  return false;
}

void TwoNodeLink::commit() {
  for (auto& m : mats_) m->commit();
  Element::commit();
}
void TwoNodeLink::revertToLastCommit() {
  for (auto& m : mats_) m->revertToLastCommit();
}
void TwoNodeLink::revertToStart() {
  for (auto& m : mats_) m->revertToStart();
}

bool TwoNodeLink::response(const std::vector<std::string>& args, std::vector<double>& out) {
  if (args.empty()) return false;
  const std::string& a = args[0];
  if (a == "force" || a == "globalForce" || a == "globalForces") {
    resistingForce();
    out.assign(P_.data(), P_.data() + P_.size());
  } else if (a == "localForce" || a == "localForces") {
    resistingForce();
    ql_.noalias() = Tlb_.transpose() * q_;
    addPDelta(&ql_, nullptr);
    out.assign(ql_.data(), ql_.data() + ql_.size());
  } else if (a == "basicForce" || a == "basicForces") {
    resistingForce();
    out.assign(q_.data(), q_.data() + q_.size());
  } else if (a == "localDisplacement") {
    ul_.noalias() = Tgl_ * ug_;
    out.assign(ul_.data(), ul_.data() + ul_.size());
  } else if (a == "deformation" || a == "deformations" || a == "basicDeformation" ||
             a == "basicDisplacement") {
    out.assign(ub_.data(), ub_.data() + ub_.size());
  } else if (a == "defoANDforce") {
    resistingForce();
    out.assign(ub_.data(), ub_.data() + ub_.size());
    out.insert(out.end(), q_.data(), q_.data() + q_.size());
  } else if (a == "xaxis" || a == "yaxis" || a == "zaxis") {
    int r = a[0] - 'x';
    out = {trans_(r, 0), trans_(r, 1), trans_(r, 2)};
  } else {
    return false;
  }
  return true;
}

}  // namespace wrisees
