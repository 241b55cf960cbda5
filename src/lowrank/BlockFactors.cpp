// BlockFactors: the element blocks' factors Ũ, Ṽ stored block by block, and the products the
// Woodbury solve needs from them (docs/fe-core.md §5b).
#include "wrisees/lowrank/BlockFactors.h"

namespace wrisees {

void BlockFactors::reserve(std::size_t blocks, std::size_t positions, std::size_t values, int maxRows,
                           int maxColumns) {
  blocks_.reserve(blocks);
  pos_.assign(positions, 0);
  u_.assign(values, 0.0);
  v_.assign(values, 0.0);
  in_.resize(maxRows);
  tv_.resize(maxColumns);
  clear();
}

void BlockFactors::clear() {
  blocks_.clear();
  posUsed_ = 0;
  valUsed_ = 0;
  k_ = 0;
}

BlockFactors::Block& BlockFactors::add(int nS, int kc, bool vIdentity) {
  Block blk{k_, kc, nS, posUsed_, valUsed_, vIdentity};
  posUsed_ += nS;
  valUsed_ += static_cast<std::size_t>(nS) * kc;
  k_ += kc;
  blocks_.push_back(blk);
  return blocks_.back();
}

void BlockFactors::applyVt(const Eigen::Ref<const Eigen::VectorXd>& y, Eigen::Ref<Eigen::VectorXd> t) const {
  for (const Block& blk : blocks_) {
    auto in = in_.head(blk.nS);
    const int* p = positions(blk);
    for (int r = 0; r < blk.nS; ++r) in[r] = y[p[r]];
    t.segment(blk.col0, blk.kc).noalias() = V(blk).transpose() * in;
  }
}

void BlockFactors::addU(const Eigen::Ref<const Eigen::VectorXd>& s, Eigen::Ref<Eigen::VectorXd> w) const {
  for (const Block& blk : blocks_) {
    auto out = in_.head(blk.nS);
    out.noalias() = U(blk) * s.segment(blk.col0, blk.kc);
    const int* p = positions(blk);
    for (int r = 0; r < blk.nS; ++r) w[p[r]] += out[r];
  }
}

void BlockFactors::addProduct(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> bx) const {
  for (const Block& blk : blocks_) {
    auto in = in_.head(blk.nS);
    const int* p = positions(blk);
    for (int r = 0; r < blk.nS; ++r) in[r] = x[p[r]];
    auto tv = tv_.head(blk.kc);
    tv.noalias() = V(blk).transpose() * in;
    in.noalias() = U(blk) * tv;
    for (int r = 0; r < blk.nS; ++r) bx[p[r]] += in[r];
  }
}

}  // namespace wrisees
