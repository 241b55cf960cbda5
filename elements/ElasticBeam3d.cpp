#include "ElasticBeam3d.h"

#include <string>

#include "wrisees/Domain.h"
#include "wrisees/Error.h"

namespace wrisees {

namespace {

/// Bending block [[k11,k12],[k12,k22]] with releases (1: end I, 2: end J, 3: both) and an
/// optional Timoshenko shear factor (docs/commands.md, elasticBeamColumn).
Eigen::Matrix2d bendingBlock(double EI, double L, double GAv, int release) {
  double k11 = 4 * EI / L, k12 = 2 * EI / L;
  if (GAv > 0) {
    double phi = 3 * EI / (GAv * L * L), a = 1 + phi, b = 1 - 2 * phi;
    double f = 3.0 / (4 * a * a - b * b);
    k11 *= a * f;
    k12 *= b * f;
  }
  Eigen::Matrix2d k;
  k << k11, k12, k12, k11;
  if (release == 1) k << 0, 0, 0, 3 * EI / L;
  if (release == 2) k << 3 * EI / L, 0, 0, 0;
  if (release == 3) k.setZero();
  return k;
}

}  // namespace

ElasticBeam3d::ElasticBeam3d(int tag, int iNode, int jNode, const BeamSection3d& s,
                             const CrdTransf& t, double rho, bool cMass, int releaseZ, int releaseY)
    : Element(tag, {iNode, jNode}), s_(s), transf_(t), rho_(rho), cMass_(cMass),
      releaseZ_(releaseZ), releaseY_(releaseY) {}

void ElasticBeam3d::setUp(Domain&) {
  const std::string who = "element elasticBeamColumn " + std::to_string(tag());
  if (nodes_[0]->ndf() != 6 || nodes_[1]->ndf() != 6 || nodes_[0]->ndm() != 3)
    throw InputError(who + ": needs 3D nodes with 6 DOFs (model -ndm 3 -ndf 6)");
  Eigen::Vector3d dx = nodes_[1]->crd() - nodes_[0]->crd();
  L_ = dx.norm();
  if (L_ <= 1e-14 * std::max(1.0, nodes_[0]->crd().norm()))
    throw InputError(who + ": zero length (nodes " + std::to_string(nodeTags()[0]) + " and " +
                     std::to_string(nodeTags()[1]) + " coincide)");
  Eigen::Vector3d x = dx / L_;
  Eigen::Vector3d y = transf_.vecxz.cross(x);
  if (y.norm() < 1e-12 * transf_.vecxz.norm())
    throw InputError(who + ": vecxz of geomTransf " + std::to_string(transf_.tag) +
                     " is parallel to the element axis");
  y.normalize();
  Eigen::Vector3d z = x.cross(y);
  R_.row(0) = x;
  R_.row(1) = y;
  R_.row(2) = z;
  Tgl_.setZero();
  for (int b = 0; b < 4; ++b) Tgl_.block<3, 3>(3 * b, 3 * b) = R_;

  // Basic deformations from local displacements (OpenSees LinearCrdTransf3d).
  Eigen::Matrix<double, 6, 12> Tlb = Eigen::Matrix<double, 6, 12>::Zero();
  const double iL = 1.0 / L_;
  Tlb(0, 0) = -1; Tlb(0, 6) = 1;
  Tlb(1, 5) = 1; Tlb(1, 1) = iL; Tlb(1, 7) = -iL;
  Tlb(2, 11) = 1; Tlb(2, 1) = iL; Tlb(2, 7) = -iL;
  Tlb(3, 4) = 1; Tlb(3, 2) = -iL; Tlb(3, 8) = iL;
  Tlb(4, 10) = 1; Tlb(4, 2) = -iL; Tlb(4, 8) = iL;
  Tlb(5, 3) = -1; Tlb(5, 9) = 1;
  Ab_ = Tlb * Tgl_;

  kb_.setZero();
  kb_(0, 0) = s_.E * s_.A / L_;
  kb_.block<2, 2>(1, 1) = bendingBlock(s_.E * s_.Iz, L_, s_.G * s_.Avy, releaseZ_);
  kb_.block<2, 2>(3, 3) = bendingBlock(s_.E * s_.Iy, L_, s_.G * s_.Avz, releaseY_);
  kb_(5, 5) = s_.G * s_.J / L_;
  K0_ = Ab_.transpose() * kb_ * Ab_;
  K_ = K0_;

  M_.setZero();
  if (rho_ > 0) {
    if (!cMass_) {
      const double m = 0.5 * rho_ * L_;
      for (int i : {0, 1, 2, 6, 7, 8}) M_(i, i) = m;
    } else {
      Mat12 ml = Mat12::Zero();
      const double m = rho_ * L_ / 420.0, LL = L_ * L_;
      ml(0, 0) = ml(6, 6) = 140 * m;
      ml(0, 6) = ml(6, 0) = 70 * m;
      ml(3, 3) = ml(9, 9) = (s_.J / s_.A) * 140 * m;
      ml(3, 9) = ml(9, 3) = (s_.J / s_.A) * 70 * m;
      ml(2, 2) = ml(8, 8) = 156 * m;
      ml(2, 8) = ml(8, 2) = 54 * m;
      ml(4, 4) = ml(10, 10) = 4 * LL * m;
      ml(4, 10) = ml(10, 4) = -3 * LL * m;
      ml(2, 4) = ml(4, 2) = -22 * L_ * m;
      ml(8, 10) = ml(10, 8) = 22 * L_ * m;
      ml(2, 10) = ml(10, 2) = 13 * L_ * m;
      ml(4, 8) = ml(8, 4) = -13 * L_ * m;
      ml(1, 1) = ml(7, 7) = 156 * m;
      ml(1, 7) = ml(7, 1) = 54 * m;
      ml(5, 5) = ml(11, 11) = 4 * LL * m;
      ml(5, 11) = ml(11, 5) = -3 * LL * m;
      ml(1, 5) = ml(5, 1) = 22 * L_ * m;
      ml(7, 11) = ml(11, 7) = -22 * L_ * m;
      ml(1, 11) = ml(11, 1) = -13 * L_ * m;
      ml(5, 7) = ml(7, 5) = 13 * L_ * m;
      M_ = Tgl_.transpose() * ml * Tgl_;
    }
  }
  // Staged construction: deformation is measured from the displacement at creation.
  for (int i = 0; i < 6; ++i) {
    u0_[i] = nodes_[0]->commitDisp[i];
    u0_[6 + i] = nodes_[1]->commitDisp[i];
  }
  update();
}

void ElasticBeam3d::update() {
  for (int i = 0; i < 6; ++i) {
    u_[i] = nodes_[0]->trialDisp[i] - u0_[i];
    u_[6 + i] = nodes_[1]->trialDisp[i] - u0_[6 + i];
  }
  v_ = Ab_ * u_;
  q_ = kb_ * v_;
  P_ = Ab_.transpose() * q_;
  if (transf_.kind == CrdTransf::Kind::PDelta) {
    // String stiffness N/L on the local transverse translations (PDeltaCrdTransf3d).
    const double NL = q_[0] / L_;
    Vec12 ul = Tgl_ * u_;
    Vec12 pl = Vec12::Zero();
    Mat12 kl = Mat12::Zero();
    for (auto [i, j] : {std::pair<int, int>{1, 7}, {2, 8}}) {
      pl[i] += NL * (ul[i] - ul[j]);
      pl[j] += NL * (ul[j] - ul[i]);
      kl(i, i) += NL; kl(j, j) += NL; kl(i, j) -= NL; kl(j, i) -= NL;
    }
    P_ += Tgl_.transpose() * pl;
    K_ = K0_ + Tgl_.transpose() * kl * Tgl_;
  }
}

MatRef ElasticBeam3d::tangent() { return K_; }

VecRef ElasticBeam3d::resistingForce() { return P_; }

VecRef ElasticBeam3d::resistingForceIncInertia() {
  if (rho_ == 0.0 && !hasRayleigh()) return P_;
  Pinertia_ = P_;
  if (rho_ > 0.0) {
    for (int i = 0; i < 6; ++i) {
      a_[i] = nodes_[0]->trialAccel[i];
      a_[6 + i] = nodes_[1]->trialAccel[i];
    }
    if (cMass_) {
      Pinertia_.noalias() += M_ * a_;
    } else {
      const double m = 0.5 * rho_ * L_;
      for (int i : {0, 1, 2, 6, 7, 8}) Pinertia_[i] += m * a_[i];
    }
  }
  if (hasRayleigh()) {
    // Rayleigh force C_R * v (OpenSees Element base; K is constant for Linear).
    Vec12 v;
    for (int i = 0; i < 6; ++i) {
      v[i] = nodes_[0]->trialVel[i];
      v[6 + i] = nodes_[1]->trialVel[i];
    }
    Vec12 f = Vec12::Zero();
    if (alphaM_ != 0.0) f += alphaM_ * (M_ * v);
    if (betaK_ != 0.0) f += betaK_ * (K_ * v);
    if (betaK0_ != 0.0) f += betaK0_ * (K0_ * v);
    if (betaKc_ != 0.0) f += betaKc_ * (Kcommit_.size() ? Vec12(Kcommit_ * v) : Vec12(K0_ * v));
    Pinertia_ += f;
  }
  return Pinertia_;
}

bool ElasticBeam3d::response(const std::vector<std::string>& args, std::vector<double>& out) {
  if (args.empty()) return false;
  const std::string& a = args[0];
  if (a == "force" || a == "forces" || a == "globalForce" || a == "globalForces") {
    out.assign(P_.data(), P_.data() + 12);
  } else if (a == "localForce" || a == "localForces") {
    const double Vy = (q_[1] + q_[2]) / L_, Vz = -(q_[3] + q_[4]) / L_;
    out = {-q_[0], Vy, Vz, -q_[5], q_[3], q_[1], q_[0], -Vy, -Vz, q_[5], q_[4], q_[2]};
  } else if (a == "basicForce" || a == "basicForces") {
    out.assign(q_.data(), q_.data() + 6);
  } else if (a == "deformations" || a == "basicDeformations" || a == "basicDeformation") {
    out.assign(v_.data(), v_.data() + 6);
  } else if (a == "basicStiffness") {
    out.clear();
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) out.push_back(kb_(i, j));
  } else {
    return false;
  }
  return true;
}

}  // namespace wrisees
