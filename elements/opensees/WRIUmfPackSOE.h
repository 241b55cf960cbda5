// `system WRIUmfPack` in OpenSees (WRIUmfPack.so): a general sparse system on the host's own
// UMFPACK that can be rebuilt during an analysis, assembles in O(1) per entry and refactorises
// only when more than a few equations' entries changed (a low-rank update otherwise).
#pragma once
#include <LinearSOE.h>
#include <LinearSOESolver.h>
#include <Vector.h>

#include <Eigen/Dense>
#include <vector>

namespace wrisees {

class WRIUmfPackSolver;

/// Compressed sparse columns, rows sorted within each column (docs/opensees-plugin.md §4b).
/// OpenSees' UmfpackGenLinSOE appends a second structure to the first when an analysis is
/// rebuilt (its setSize never clears), and finds each assembled entry by a linear search of its
/// column; this system starts each structure afresh and finds entries by binary search.
class WRIUmfPackSOE : public LinearSOE {
 public:
  static constexpr int kClassTag = 29171;
  explicit WRIUmfPackSOE(WRIUmfPackSolver& solver);

  int setSize(Graph& graph) override;
  int getNumEqn() const override { return n_; }
  int addA(const Matrix& m, const ID& id, double fact = 1.0) override;
  int addB(const Vector& v, const ID& id, double fact = 1.0) override;
  int setB(const Vector& v, double fact = 1.0) override;
  void zeroA() override;
  void zeroB() override;
  const Vector& getX() override { return X_; }
  const Vector& getB() override { return B_; }
  double normRHS() override;
  void setX(int loc, double value) override;
  void setX(const Vector& x) override;
  int sendSelf(int, Channel&) override { return -1; }
  int recvSelf(int, Channel&, FEM_ObjectBroker&) override { return -1; }

  /// Structure rebuilds so far (one per analysis set-up or domain change).
  long rebuilds() const { return rebuilds_; }

 private:
  friend class WRIUmfPackSolver;
  /// Position of (row, col) in Ax, or -1 if the structure has no such entry.
  int find(int row, int col) const;
  /// find() through the trail of the last assembly: OpenSees assembles the same elements in
  /// the same order every time, so the position at this point of the last pass is checked first.
  int locate(int row, int col);

  int n_ = 0;
  std::vector<int> Ap_, Ai_;
  std::vector<double> Ax_;
  Vector X_, B_;
  bool factored_ = false;
  long rebuilds_ = 0;
  std::vector<int> trail_;  ///< positions found by the last assembly, in call order
  std::size_t cursor_ = 0;  ///< where this assembly is in trail_
};

/// UMFPACK behind WRIUmfPackSOE, with OpenSees' UmfPack settings (symmetric strategy, partial
/// pivoting): the symbolic analysis once per structure; a numeric factorisation of A0 = the
/// assembled matrix, and afterwards, while A − A0 is confined to a few equations J (a
/// structure's linear part assembles to the same bits every iteration; only contact blocks
/// change), the Woodbury identity instead of a new factorisation (docs/opensees-plugin.md §4b):
///   A = A0 + P D Pᵀ (D = (A − A0)_JJ),  x = y − Z (I + D Z_J)⁻¹ D y_J,  y = A0⁻¹ b, Z = A0⁻¹ P,
/// the columns of Z cached per equation. Every such solution is checked by its residual; one
/// that misses (or too many changed equations) refactorises A.
class WRIUmfPackSolver : public LinearSOESolver {
 public:
  static constexpr int kClassTag = 29172;
  WRIUmfPackSolver();
  ~WRIUmfPackSolver() override;
  int solve() override;
  int setSize() override;
  int sendSelf(int, Channel&) override { return -1; }
  int recvSelf(int, Channel&, FEM_ObjectBroker&) override { return -1; }
  void setLinearSOE(WRIUmfPackSOE& soe) { soe_ = &soe; }

  /// Changed equations beyond which A is refactorised instead of updated.
  static constexpr int kMaxRank = 320;
  /// Largest accepted backward error |b - A x| / (|A| |x| + |b|) (max norms) of an update.
  static constexpr double kBackwardError = 1e-12;
  /// Numeric factorisations and low-rank updated solves so far (for tests and benchmarks).
  long factorizations() const { return factorizations_; }
  long updates() const { return updates_; }

 private:
  void freeFactors();
  /// Factorises the assembled matrix as the new A0; false (and the reason printed) on failure.
  bool factorize();
  /// The equations whose entries differ from A0 (into changed_); false if more than kMaxRank.
  bool findChanges();
  /// x = A⁻¹ b by the update on A0; false if the result's residual is not small.
  bool updatedSolve();
  int solveA0(const double* b, double* x);

  WRIUmfPackSOE* soe_ = nullptr;
  void* symbolic_ = nullptr;
  void* numeric_ = nullptr;
  double control_[20];
  std::vector<double> A0_;        ///< the factorised matrix's values (same structure as Ax)
  std::vector<int> changed_;      ///< J, sorted
  std::vector<int> slot_;         ///< equation -> its column in Z (-1: not computed)
  Eigen::MatrixXd Z_;             ///< A0⁻¹ e_j for the equations in slot_
  int zCols_ = 0;
  Eigen::VectorXd y_, e_, r_, yJ_, w_;
  Eigen::MatrixXd M_, D_, ZJJ_;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
  std::vector<char> hit_;       ///< work: equation changed
  std::vector<int> pos_;        ///< work: equation -> its place in J (-1 outside)
  std::vector<double> rowSum_;  ///< work: |A|'s row sums
  double normA_ = 0.0;          ///< |A|∞ of the matrix being updated
  long factorizations_ = 0, updates_ = 0;
};

}  // namespace wrisees
