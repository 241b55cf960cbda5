// The low-rank strategy's factors of the nonlinear elements' blocks (docs/fe-core.md §5b):
// B = Ũ Ṽᵀ = Σ_b P_b U_b V_bᵀ P_bᵀ, each block its positions in J and its dense U_b, V_b.
#pragma once
#include <Eigen/Dense>
#include <cstddef>
#include <vector>

namespace wrisees {

class BlockFactors {
 public:
  /// Columns col0 .. col0 + kc of Ũ and Ṽ are zero outside the block's nS positions in J,
  /// where they are U_b and V_b (nS × kc).
  struct Block {
    int col0, kc, nS, posOff;
    std::size_t valOff;
    bool vIdentity;  ///< V_b = I (a block taken whole, or a shift)
  };
  /// Room for `blocks` blocks with `positions` positions and `values` entries of U_b (and of
  /// V_b) in all; maxRows bounds a block's nS, maxColumns the total columns.
  void reserve(std::size_t blocks, std::size_t positions, std::size_t values, int maxRows, int maxColumns);
  /// No blocks (a new formation).
  void clear();
  /// A new block of nS positions and kc columns, appended after the others' columns: the
  /// caller fills its positions, U and V (V = I when vIdentity).
  Block& add(int nS, int kc, bool vIdentity);

  int columns() const { return k_; }  ///< k, Ũ's and Ṽ's column count
  int count() const { return static_cast<int>(blocks_.size()); }
  const Block& block(int b) const { return blocks_[b]; }
  const std::vector<Block>& blocks() const { return blocks_; }
  int* positions(const Block& b) { return pos_.data() + b.posOff; }
  const int* positions(const Block& b) const { return pos_.data() + b.posOff; }
  Eigen::Map<Eigen::MatrixXd> U(const Block& b) { return {u_.data() + b.valOff, b.nS, b.kc}; }
  Eigen::Map<Eigen::MatrixXd> V(const Block& b) { return {v_.data() + b.valOff, b.nS, b.kc}; }
  Eigen::Map<const Eigen::MatrixXd> U(const Block& b) const { return {u_.data() + b.valOff, b.nS, b.kc}; }
  Eigen::Map<const Eigen::MatrixXd> V(const Block& b) const { return {v_.data() + b.valOff, b.nS, b.kc}; }

  /// t = Ṽᵀ y (y indexed by position in J; t of order columns()).
  void applyVt(const Eigen::Ref<const Eigen::VectorXd>& y, Eigen::Ref<Eigen::VectorXd> t) const;
  /// w += Ũ s.
  void addU(const Eigen::Ref<const Eigen::VectorXd>& s, Eigen::Ref<Eigen::VectorXd> w) const;
  /// bx += Ũ Ṽᵀ x, block by block.
  void addProduct(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> bx) const;

 private:
  std::vector<Block> blocks_;
  std::vector<int> pos_;
  std::vector<double> u_, v_;
  int posUsed_ = 0, k_ = 0;
  std::size_t valUsed_ = 0;
  mutable Eigen::VectorXd in_, tv_;  ///< scratch: a block's rows, its columns
};

}  // namespace wrisees
