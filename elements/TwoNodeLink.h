// OpenSees twoNodeLink: one uniaxial material per local direction, shear distance,
// P-Delta moments, lumped mass, Rayleigh only with -doRayleigh. docs/commands.md §twoNodeLink.
#pragma once
#include <Eigen/Dense>
#include <memory>
#include <optional>
#include <vector>

#include "wrisees/Element.h"
#include "wrisees/UniaxialMaterial.h"

namespace wrisees {

struct TwoNodeLinkOptions {
  std::optional<Eigen::Vector3d> x;  ///< -orient x (else from the nodes)
  std::optional<Eigen::Vector3d> yp;  ///< -orient yp (else global Y)
  std::vector<double> pDelta;  ///< 4 ratios (3D: My_I My_J Mz_I Mz_J) or 2 (2D)
  double shearDistY = 0.5, shearDistZ = 0.5;
  bool doRayleigh = false;
  double mass = 0.0;
};

class TwoNodeLink : public Element {
 public:
  TwoNodeLink(int tag, int iNode, int jNode, int ndm,
              std::vector<std::unique_ptr<UniaxialMaterial>> mats, std::vector<int> dirs,
              TwoNodeLinkOptions opt);
  const char* typeName() const override { return "twoNodeLink"; }

  void update() override;
  MatRef tangent() override;
  MatRef initialTangent() override;
  MatRef damping() override;
  MatRef mass() override { return M_; }
  VecRef resistingForce() override;
  VecRef resistingForceIncInertia() override;
  bool isLinear() const override;
  bool dependsOnRates() const override;
  bool hasMass() const override { return opt_.mass != 0.0; }
  bool hasElementDamping() const override;
  bool takesRayleigh() const override { return opt_.doRayleigh; }
  void commit() override;
  void revertToLastCommit() override;
  void revertToStart() override;
  bool response(const std::vector<std::string>& args, std::vector<double>& out) override;

 protected:
  void setUp(Domain& d) override;

 private:
  void addPDelta(Eigen::VectorXd* pl, Eigen::MatrixXd* kl) const;
  void formLocal(Eigen::MatrixXd& out, int which, bool withPDelta);

  int ndm_;
  std::vector<std::unique_ptr<UniaxialMaterial>> mats_;
  std::vector<int> dirs_;  ///< 0-based local directions
  TwoNodeLinkOptions opt_;
  double L_ = 0;
  Eigen::Matrix3d trans_;
  Eigen::MatrixXd Tgl_, Tlb_, B_, K_, K0_, C_, Cmat_, M_, kl_, work_;
  Eigen::VectorXd ug_, vg_, ul_, uldot_, ub_, ubdot_, q_, ql_, P_;
  bool cacheValid_ = false;
};

}  // namespace wrisees
