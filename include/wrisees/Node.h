// A node of the mesh: coordinates, nodal mass and its trial/committed response.
// Response vectors are sized once (ndf) so the Newton loop never reallocates them.
#pragma once
#include <Eigen/Dense>

namespace wrisees {

class Node {
 public:
  Node(int tag, int ndm, int ndf, const Eigen::Vector3d& crd);

  int tag() const { return tag_; }
  int ndm() const { return ndm_; }
  int ndf() const { return ndf_; }
  const Eigen::Vector3d& crd() const { return crd_; }

  void setMass(const Eigen::MatrixXd& m);
  const Eigen::MatrixXd& mass() const { return mass_; }
  bool hasMass() const { return hasMass_; }
  /// Rayleigh alphaM for the nodal mass (set by `rayleigh`).
  double alphaM = 0.0;

  Eigen::VectorXd trialDisp, trialVel, trialAccel;
  Eigen::VectorXd commitDisp, commitVel, commitAccel;
  Eigen::VectorXd load;      ///< applied nodal load at the current time
  Eigen::VectorXd reaction;  ///< stored by `reactions`
  Eigen::MatrixXd eigenvectors;  ///< ndf x nModes, set by `eigen`

  void commit();
  void revertToLastCommit();
  void revertToStart();

 private:
  int tag_, ndm_, ndf_;
  Eigen::Vector3d crd_;
  Eigen::MatrixXd mass_;
  bool hasMass_ = false;
};

}  // namespace wrisees
