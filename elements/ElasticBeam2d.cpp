#include "ElasticBeam2d.h"

#include <string>

#include "wrisees/Domain.h"
#include "wrisees/Error.h"

namespace wrisees {

ElasticBeam2d::ElasticBeam2d(int tag, int iNode, int jNode, double A, double E, double I,
                             const CrdTransf& t, double rho, bool cMass, int release)
    : Element(tag, {iNode, jNode}), A_(A), E_(E), I_(I), transf_(t), rho_(rho), cMass_(cMass),
      release_(release) {}

void ElasticBeam2d::setUp(Domain&) {
  const std::string who = "element elasticBeamColumn " + std::to_string(tag());
  if (nodes_[0]->ndf() != 3 || nodes_[1]->ndf() != 3)
    throw InputError(who + ": the 2D form needs nodes with 3 DOFs (model -ndm 2 -ndf 3)");
  Eigen::Vector2d dx = (nodes_[1]->crd() - nodes_[0]->crd()).head<2>();
  L_ = dx.norm();
  if (L_ <= 1e-14 * std::max(1.0, nodes_[0]->crd().norm()))
    throw InputError(who + ": zero length (nodes " + std::to_string(nodeTags()[0]) + " and " +
                     std::to_string(nodeTags()[1]) + " coincide)");
  const double c = dx[0] / L_, s = dx[1] / L_;
  Tgl_.setZero();
  for (int b = 0; b < 2; ++b) {
    Tgl_(3 * b, 3 * b) = c; Tgl_(3 * b, 3 * b + 1) = s;
    Tgl_(3 * b + 1, 3 * b) = -s; Tgl_(3 * b + 1, 3 * b + 1) = c;
    Tgl_(3 * b + 2, 3 * b + 2) = 1;
  }
  Eigen::Matrix<double, 3, 6> Tlb = Eigen::Matrix<double, 3, 6>::Zero();
  const double iL = 1.0 / L_;
  Tlb(0, 0) = -1; Tlb(0, 3) = 1;
  Tlb(1, 2) = 1; Tlb(1, 1) = iL; Tlb(1, 4) = -iL;
  Tlb(2, 5) = 1; Tlb(2, 1) = iL; Tlb(2, 4) = -iL;
  Ab_ = Tlb * Tgl_;
  const double EI = E_ * I_;
  kb_.setZero();
  kb_(0, 0) = E_ * A_ / L_;
  kb_(1, 1) = kb_(2, 2) = 4 * EI / L_;
  kb_(1, 2) = kb_(2, 1) = 2 * EI / L_;
  if (release_ == 1) { kb_(1, 1) = kb_(1, 2) = kb_(2, 1) = 0; kb_(2, 2) = 3 * EI / L_; }
  if (release_ == 2) { kb_(2, 2) = kb_(1, 2) = kb_(2, 1) = 0; kb_(1, 1) = 3 * EI / L_; }
  if (release_ == 3) kb_.block<2, 2>(1, 1).setZero();
  K0_ = Ab_.transpose() * kb_ * Ab_;
  K_ = K0_;
  M_.setZero();
  if (rho_ > 0) {
    if (!cMass_) {
      const double m = 0.5 * rho_ * L_;
      for (int i : {0, 1, 3, 4}) M_(i, i) = m;
    } else {
      Mat6 ml = Mat6::Zero();
      const double m = rho_ * L_ / 420.0, LL = L_ * L_;
      ml(0, 0) = ml(3, 3) = 140 * m;
      ml(0, 3) = ml(3, 0) = 70 * m;
      ml(1, 1) = ml(4, 4) = 156 * m;
      ml(1, 4) = ml(4, 1) = 54 * m;
      ml(2, 2) = ml(5, 5) = 4 * LL * m;
      ml(2, 5) = ml(5, 2) = -3 * LL * m;
      ml(1, 2) = ml(2, 1) = 22 * L_ * m;
      ml(4, 5) = ml(5, 4) = -22 * L_ * m;
      ml(1, 5) = ml(5, 1) = -13 * L_ * m;
      ml(2, 4) = ml(4, 2) = 13 * L_ * m;
      M_ = Tgl_.transpose() * ml * Tgl_;
    }
  }
  uWork_.resize(6);
  for (int i = 0; i < 3; ++i) {
    u0_[i] = nodes_[0]->commitDisp[i];
    u0_[3 + i] = nodes_[1]->commitDisp[i];
  }
  update();
}

void ElasticBeam2d::update() {
  gatherTrialDisp(uWork_);
  u_ = uWork_ - u0_;
  v_ = Ab_ * u_;
  q_ = kb_ * v_;
  P_ = Ab_.transpose() * q_;
  if (transf_.kind == CrdTransf::Kind::PDelta) {
    const double NL = q_[0] / L_;
    Vec6 ul = Tgl_ * u_;
    Vec6 pl = Vec6::Zero();
    Mat6 kl = Mat6::Zero();
    pl[1] = NL * (ul[1] - ul[4]);
    pl[4] = -pl[1];
    kl(1, 1) = kl(4, 4) = NL;
    kl(1, 4) = kl(4, 1) = -NL;
    P_ += Tgl_.transpose() * pl;
    K_ = K0_ + Tgl_.transpose() * kl * Tgl_;
  }
}

bool ElasticBeam2d::response(const std::vector<std::string>& args, std::vector<double>& out) {
  if (args.empty()) return false;
  const std::string& a = args[0];
  if (a == "force" || a == "forces" || a == "globalForce" || a == "globalForces") {
    out.assign(P_.data(), P_.data() + 6);
  } else if (a == "localForce" || a == "localForces") {
    const double V = (q_[1] + q_[2]) / L_;
    out = {-q_[0], V, q_[1], q_[0], -V, q_[2]};
  } else if (a == "basicForce" || a == "basicForces") {
    out.assign(q_.data(), q_.data() + 3);
  } else if (a == "deformations" || a == "basicDeformations" || a == "basicDeformation") {
    out.assign(v_.data(), v_.data() + 3);
  } else {
    return false;
  }
  return true;
}

}  // namespace wrisees
