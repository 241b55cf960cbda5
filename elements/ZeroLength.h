// OpenSees zeroLength: uniaxial materials along the element frame axes (global by
// default) between two coincident nodes; no mass; Rayleigh only with -doRayleigh 1.
#pragma once
#include <Eigen/Dense>
#include <memory>
#include <vector>

#include "wrisees/Element.h"
#include "wrisees/UniaxialMaterial.h"

namespace wrisees {

class ZeroLength : public Element {
 public:
  ZeroLength(int tag, int iNode, int jNode, int ndm, std::vector<std::unique_ptr<UniaxialMaterial>> mats,
             std::vector<int> dirs, const Eigen::Vector3d& x, const Eigen::Vector3d& yp,
             bool doRayleigh);
  const char* typeName() const override { return "zeroLength"; }

  void update() override;
  MatRef tangent() override;
  MatRef initialTangent() override;
  MatRef damping() override;
  VecRef resistingForce() override;
  bool isLinear() const override;
  bool dependsOnRates() const override;
  bool hasElementDamping() const override;
  bool takesRayleigh() const override { return doRayleigh_; }
  void commit() override;
  void revertToLastCommit() override;
  void revertToStart() override;
  bool response(const std::vector<std::string>& args, std::vector<double>& out) override;

 protected:
  void setUp(Domain& d) override;

 private:
  int ndm_;
  std::vector<std::unique_ptr<UniaxialMaterial>> mats_;
  std::vector<int> dirs_;
  Eigen::Vector3d x_, yp_;
  bool doRayleigh_;
  Eigen::MatrixXd B_, K_, C_;  ///< B: basic deformations from global displacements
  Eigen::VectorXd ug_, vg_, eps_, rate_, q_, P_;
};

}  // namespace wrisees
