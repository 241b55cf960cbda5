// ElasticBeam3d stiffness and mass against closed forms, and the P-Delta string term.
#include <gtest/gtest.h>

#include "ElasticBeam3d.h"
#include "wrisees/Domain.h"

using namespace wrisees;

namespace {

struct Beam {
  Domain d;
  ElasticBeam3d* e = nullptr;
  Beam(const Eigen::Vector3d& xj, const Eigen::Vector3d& vecxz, double rho, bool cMass,
       CrdTransf::Kind kind = CrdTransf::Kind::Linear) {
    d.addNode(std::make_unique<Node>(1, 3, 6, Eigen::Vector3d::Zero()));
    d.addNode(std::make_unique<Node>(2, 3, 6, xj));
    BeamSection3d s{0.02, 2e11, 8e10, 3e-5, 2e-5, 1e-5};
    CrdTransf t;
    t.vecxz = vecxz;
    t.kind = kind;
    auto b = std::make_unique<ElasticBeam3d>(1, 1, 2, s, t, rho, cMass, 0, 0);
    e = b.get();
    d.addElement(std::move(b));
  }
};

}  // namespace

TEST(ElasticBeam3d, StiffnessMatchesClosedFormAlongX) {
  Beam b({4, 0, 0}, {0, 0, 1}, 0, false);
  const double L = 4, E = 2e11, A = 0.02, G = 8e10, J = 3e-5, Iy = 2e-5, Iz = 1e-5;
  Eigen::MatrixXd K = b.e->tangent();
  EXPECT_NEAR(K(0, 0), E * A / L, 1e-6 * E * A / L);
  EXPECT_NEAR(K(0, 6), -E * A / L, 1e-6 * E * A / L);
  EXPECT_NEAR(K(1, 1), 12 * E * Iz / (L * L * L), 1e-9 * E * Iz);
  EXPECT_NEAR(K(1, 5), 6 * E * Iz / (L * L), 1e-9 * E * Iz);
  EXPECT_NEAR(K(2, 2), 12 * E * Iy / (L * L * L), 1e-9 * E * Iy);
  EXPECT_NEAR(K(2, 4), -6 * E * Iy / (L * L), 1e-9 * E * Iy);
  EXPECT_NEAR(K(3, 3), G * J / L, 1e-9 * G * J);
  EXPECT_NEAR(K(5, 5), 4 * E * Iz / L, 1e-9 * E * Iz);
  EXPECT_NEAR(K(5, 11), 2 * E * Iz / L, 1e-9 * E * Iz);
  EXPECT_LT((K - K.transpose()).norm(), 1e-9 * K.norm());
  // Rigid-body translation and rotation give no force.
  Eigen::VectorXd rigid(12);
  rigid << 1, 2, 3, 0, 0, 0, 1, 2, 3, 0, 0, 0;
  EXPECT_LT((K * rigid).norm(), 1e-6);
  Eigen::VectorXd rot = Eigen::VectorXd::Zero(12);
  rot[5] = rot[11] = 1e-3;  // rotation about z: uy_J = L * theta
  rot[7] = L * 1e-3;
  EXPECT_LT((K * rot).norm(), 1e-6 * K.norm() * 1e-3);
}

TEST(ElasticBeam3d, RotatedElementIsRotatedStiffness) {
  // Same beam along Y with vecxz = Z: K' = T^T K T with the rotation x->y.
  Beam bx({4, 0, 0}, {0, 0, 1}, 0, false);
  Beam by({0, 4, 0}, {0, 0, 1}, 0, false);
  Eigen::Matrix3d R;
  R << 0, -1, 0, 1, 0, 0, 0, 0, 1;  // global from the x-beam frame to the y-beam frame
  Eigen::MatrixXd T = Eigen::MatrixXd::Zero(12, 12);
  for (int k = 0; k < 4; ++k) T.block(3 * k, 3 * k, 3, 3) = R;
  Eigen::MatrixXd expected = T * Eigen::MatrixXd(bx.e->tangent()) * T.transpose();
  EXPECT_LT((Eigen::MatrixXd(by.e->tangent()) - expected).norm(), 1e-9 * expected.norm());
}

TEST(ElasticBeam3d, LumpedAndConsistentMassTotals) {
  const double rho = 100, L = 4;
  Beam lumped({4, 0, 0}, {0, 0, 1}, rho, false);
  Eigen::MatrixXd M = lumped.e->mass();
  EXPECT_DOUBLE_EQ(M(0, 0), rho * L / 2);
  EXPECT_DOUBLE_EQ(M(3, 3), 0.0);  // no rotary inertia in the lumped matrix
  Beam cons({4, 0, 0}, {0, 0, 1}, rho, true);
  Eigen::MatrixXd Mc = cons.e->mass();
  EXPECT_NEAR(Mc(1, 1), 156 * rho * L / 420, 1e-12);
  EXPECT_NEAR(Mc(1, 5), 22 * L * rho * L / 420, 1e-12);
  EXPECT_NEAR(Mc(2, 4), -22 * L * rho * L / 420, 1e-12);
  // A unit rigid translation carries the whole mass in each direction.
  for (int dir = 0; dir < 3; ++dir) {
    Eigen::VectorXd u = Eigen::VectorXd::Zero(12);
    u[dir] = u[6 + dir] = 1;
    EXPECT_NEAR(u.dot(Mc * u), rho * L, 1e-9);
    EXPECT_NEAR(u.dot(M * u), rho * L, 1e-9);
  }
}

TEST(ElasticBeam3d, PDeltaAddsAxialForceOverLength) {
  Beam b({4, 0, 0}, {0, 0, 1}, 0, false, CrdTransf::Kind::PDelta);
  Node* n2 = b.d.node(2);
  n2->trialDisp[0] = 1e-4;  // tension N = EA/L * 1e-4
  b.e->update();
  const double N = 2e11 * 0.02 / 4 * 1e-4;
  Beam lin({4, 0, 0}, {0, 0, 1}, 0, false);
  Eigen::MatrixXd dK = Eigen::MatrixXd(b.e->tangent()) - Eigen::MatrixXd(lin.e->tangent());
  EXPECT_NEAR(dK(1, 1), N / 4, 1e-9 * N);
  EXPECT_NEAR(dK(2, 8), -N / 4, 1e-9 * N);
  EXPECT_FALSE(b.e->isLinear());
}
