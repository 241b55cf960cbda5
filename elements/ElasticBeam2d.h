// 2D elastic beam-column (OpenSees ElasticBeam2d, ndm 2 / ndf 3): axial + bending,
// lumped or consistent mass, Linear or PDelta transformation.
#pragma once
#include <Eigen/Dense>

#include "CrdTransf.h"
#include "wrisees/Element.h"

namespace wrisees {

class ElasticBeam2d : public Element {
 public:
  using Mat6 = Eigen::Matrix<double, 6, 6>;
  using Vec6 = Eigen::Matrix<double, 6, 1>;

  ElasticBeam2d(int tag, int iNode, int jNode, double A, double E, double I, const CrdTransf& t,
                double rho, bool cMass, int release);
  const char* typeName() const override { return "elasticBeamColumn"; }

  void update() override;
  MatRef tangent() override { return K_; }
  MatRef initialTangent() override { return K0_; }
  MatRef mass() override { return M_; }
  VecRef resistingForce() override { return P_; }
  bool isLinear() const override { return transf_.kind == CrdTransf::Kind::Linear; }
  bool dependsOnRates() const override { return false; }
  bool hasMass() const override { return rho_ > 0.0; }
  bool response(const std::vector<std::string>& args, std::vector<double>& out) override;

 protected:
  void setUp(Domain& d) override;

 private:
  double A_, E_, I_;
  CrdTransf transf_;
  double rho_;
  bool cMass_;
  int release_;
  double L_ = 0;
  Eigen::Matrix<double, 3, 6> Ab_;
  Eigen::Matrix3d kb_;
  Mat6 Tgl_, K0_, K_, M_;
  Vec6 u0_, u_, P_;
  Eigen::Vector3d v_, q_;
  Eigen::VectorXd uWork_;
};

}  // namespace wrisees
