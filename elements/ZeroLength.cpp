#include "ZeroLength.h"

#include <string>

#include "wrisees/Domain.h"
#include "wrisees/Error.h"

namespace wrisees {

ZeroLength::ZeroLength(int tag, int iNode, int jNode, int ndm,
                       std::vector<std::unique_ptr<UniaxialMaterial>> mats, std::vector<int> dirs,
                       const Eigen::Vector3d& x, const Eigen::Vector3d& yp, bool doRayleigh)
    : Element(tag, {iNode, jNode}), ndm_(ndm), mats_(std::move(mats)), dirs_(std::move(dirs)),
      x_(x), yp_(yp), doRayleigh_(doRayleigh) {}

void ZeroLength::setUp(Domain&) {
  const std::string who = "element zeroLength " + std::to_string(tag());
  const int ndf = nodes_[0]->ndf();
  if (nodes_[1]->ndf() != ndf) throw InputError(who + ": the two nodes have different numbers of DOFs");
  Eigen::Vector3d z = x_.cross(yp_);
  Eigen::Vector3d y = z.cross(x_);
  if (x_.norm() == 0 || z.norm() < 1e-14) throw InputError(who + ": invalid -orient vectors");
  Eigen::Matrix3d t;
  t.row(0) = x_.normalized();
  t.row(1) = y.normalized();
  t.row(2) = z.normalized();
  const int nd = static_cast<int>(dirs_.size());
  B_.setZero(nd, 2 * ndf);
  // Translational and rotational DOF blocks of a node for this ndm/ndf.
  const int nTrans = std::min(ndm_, ndf);
  const int nRot = ndf - nTrans;
  for (int i = 0; i < nd; ++i) {
    const int d = dirs_[i];
    bool rot = d >= 3 || (ndm_ == 2 && d == 2);
    int axis = ndm_ == 2 ? (rot ? 2 : d) : (rot ? d - 3 : d);
    if ((!rot && d >= nTrans) || (rot && (nRot == 0 || (ndm_ == 3 && axis >= nRot))))
      throw InputError(who + ": -dir " + std::to_string(d + 1) + " does not exist for ndf " + std::to_string(ndf));
    for (int k = 0; k < (rot ? nRot : nTrans); ++k) {
      double c = ndm_ == 2 ? (rot ? 1.0 : t(axis, k)) : t(axis, k);
      int off = rot ? nTrans + k : k;
      B_(i, off) = -c;
      B_(i, ndf + off) = c;
    }
  }
  K_.setZero(2 * ndf, 2 * ndf);
  C_.setZero(2 * ndf, 2 * ndf);
  for (Eigen::VectorXd* v : {&ug_, &vg_, &P_}) v->setZero(2 * ndf);
  for (Eigen::VectorXd* v : {&eps_, &rate_, &q_}) v->setZero(nd);
  update();
}

void ZeroLength::update() {
  gatherTrialDisp(ug_);
  gatherTrialVel(vg_);
  eps_.noalias() = B_ * ug_;
  rate_.noalias() = B_ * vg_;
  for (std::size_t i = 0; i < mats_.size(); ++i) mats_[i]->setTrial(eps_[i], rate_[i]);
}

MatRef ZeroLength::tangent() {
  K_.setZero();
  for (std::size_t i = 0; i < mats_.size(); ++i)
    K_.noalias() += mats_[i]->tangent() * B_.row(i).transpose() * B_.row(i);
  return K_;
}

MatRef ZeroLength::initialTangent() {
  K_.setZero();
  for (std::size_t i = 0; i < mats_.size(); ++i)
    K_.noalias() += mats_[i]->initialTangent() * B_.row(i).transpose() * B_.row(i);
  return K_;
}

MatRef ZeroLength::damping() {
  C_.setZero();
  if (doRayleigh_) {
    // OpenSees: with -doRayleigh 1 only the Rayleigh matrix enters C.
    if (hasRayleigh()) addRayleighDamping(C_);
    return C_;
  }
  for (std::size_t i = 0; i < mats_.size(); ++i)
    C_.noalias() += mats_[i]->dampTangent() * B_.row(i).transpose() * B_.row(i);
  return C_;
}

VecRef ZeroLength::resistingForce() {
  for (std::size_t i = 0; i < mats_.size(); ++i) q_[i] = mats_[i]->stress();
  P_.noalias() = B_.transpose() * q_;
  return P_;
}

bool ZeroLength::isLinear() const {
  for (auto& m : mats_) {
    if (!m->isLinear()) return false;
    // -doRayleigh 1 reports the Rayleigh matrix alone as C (OpenSees) while the material's own
    // damping stays in the force: the force is then not K u + C v with the reported matrices,
    // so the residual cannot be formed from them (docs/fe-core.md §5b).
    if (doRayleigh_ && m->dampTangent() != 0.0) return false;
  }
  return true;
}

bool ZeroLength::dependsOnRates() const {
  for (auto& m : mats_)
    if (m->rateDependent()) return true;
  return false;
}

bool ZeroLength::hasElementDamping() const {
  if (doRayleigh_) return false;
  for (auto& m : mats_)
    if (m->dampTangent() != 0.0) return true;
  return false;
}

void ZeroLength::commit() {
  for (auto& m : mats_) m->commit();
  Element::commit();
}
void ZeroLength::revertToLastCommit() {
  for (auto& m : mats_) m->revertToLastCommit();
}
void ZeroLength::revertToStart() {
  for (auto& m : mats_) m->revertToStart();
}

bool ZeroLength::response(const std::vector<std::string>& args, std::vector<double>& out) {
  if (args.empty()) return false;
  const std::string& a = args[0];
  if (a == "force" || a == "globalForce" || a == "globalForces") {
    resistingForce();
    out.assign(P_.data(), P_.data() + P_.size());
  } else if (a == "basicForce" || a == "basicForces") {
    resistingForce();
    out.assign(q_.data(), q_.data() + q_.size());
  } else if (a == "deformation" || a == "deformations") {
    out.assign(eps_.data(), eps_.data() + eps_.size());
  } else {
    return false;
  }
  return true;
}

}  // namespace wrisees
