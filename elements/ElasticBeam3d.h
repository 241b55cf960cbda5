// 3D elastic Euler-Bernoulli (or Timoshenko with shear areas) beam-column, as OpenSees'
// ElasticBeam3d: basic stiffness, lumped or consistent mass, Linear/PDelta transformation.
#pragma once
#include <Eigen/Dense>

#include "CrdTransf.h"
#include "wrisees/Element.h"

namespace wrisees {

struct BeamSection3d {
  double A = 0, E = 0, G = 0, J = 0, Iy = 0, Iz = 0;
  double Avy = 0, Avz = 0;  ///< 0: no shear deformation
};

class ElasticBeam3d : public Element {
 public:
  using Mat12 = Eigen::Matrix<double, 12, 12>;
  using Vec12 = Eigen::Matrix<double, 12, 1>;
  using Vec6 = Eigen::Matrix<double, 6, 1>;

  ElasticBeam3d(int tag, int iNode, int jNode, const BeamSection3d& s, const CrdTransf& t,
                double rho, bool cMass, int releaseZ, int releaseY);
  const char* typeName() const override { return "elasticBeamColumn"; }

  void update() override;
  MatRef tangent() override;
  MatRef initialTangent() override { return K0_; }
  MatRef mass() override { return M_; }
  VecRef resistingForce() override;
  VecRef resistingForceIncInertia() override;
  bool isLinear() const override { return transf_.kind == CrdTransf::Kind::Linear; }
  bool dependsOnRates() const override { return false; }
  bool hasMass() const override { return rho_ > 0.0; }
  bool response(const std::vector<std::string>& args, std::vector<double>& out) override;

  double length() const { return L_; }
  const Eigen::Matrix3d& rotation() const { return R_; }
  const Vec6& basicForce() const { return q_; }

 protected:
  void setUp(Domain& d) override;

 private:
  BeamSection3d s_;
  CrdTransf transf_;
  double rho_;
  bool cMass_;
  int releaseZ_, releaseY_;
  double L_ = 0;
  Eigen::Matrix3d R_;
  Eigen::Matrix<double, 6, 12> Ab_;  ///< basic deformations from global displacements
  Eigen::Matrix<double, 6, 6> kb_;
  Mat12 Tgl_, K0_, K_, M_;
  Vec12 u0_, u_, P_, Pinertia_, a_;
  Vec6 v_, q_;
};

}  // namespace wrisees
