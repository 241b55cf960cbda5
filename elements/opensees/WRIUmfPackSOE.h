// `system WRIUmfPack` in OpenSees (WRIUmfPack.so): a general sparse system on the host's own
// UMFPACK that can be rebuilt during an analysis and assembles an entry in O(log column length).
#pragma once
#include <LinearSOE.h>
#include <LinearSOESolver.h>
#include <Vector.h>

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

  int n_ = 0;
  std::vector<int> Ap_, Ai_;
  std::vector<double> Ax_;
  Vector X_, B_;
  bool factored_ = false;
  long rebuilds_ = 0;
};

/// UMFPACK behind WRIUmfPackSOE: the symbolic analysis once per structure, the numeric
/// factorisation once per assembled matrix, OpenSees' UmfPack settings (symmetric strategy,
/// partial pivoting).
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

 private:
  void freeFactors();
  WRIUmfPackSOE* soe_ = nullptr;
  void* symbolic_ = nullptr;
  void* numeric_ = nullptr;
  double control_[20];
};

}  // namespace wrisees
