// CapacitanceTree: the capacitance matrix's plan (one leaf or a split tree), its factorisation,
// solve and the tree product G q (docs/fe-core.md §5f).
#include "wrisees/lowrank/CapacitanceTree.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <utility>

#include "wrisees/WorkerPool.h"

namespace wrisees {

void CapacitanceTree::reserve(int maxM, int maxK, int maxGroups, bool hierarchical) {
  T_.resize(maxM, maxK);
  cap_.resize(maxK, maxK);
  gathered_.resize(maxM, maxGroups);
  rowsT_.resize(maxGroups, maxK);
  t_.resize(maxK);
  s_.resize(maxK);
  leafMark_.assign(maxM, -1);
  gt_.resize(kMaxSeparator);
  treeProduct_ = false;
  // At most maxInternal splits (each half keeps more than a quarter of kLeafOrder), each with a
  // separator of at most kMaxSeparator equations.
  const int maxInternal = hierarchical ? 4 * maxK / kLeafOrder + 1 : 0;
  int depth = 1;
  while ((1 << depth) <= maxInternal + 1) ++depth;
  hnodes_.clear();
  hnodes_.reserve(2 * maxInternal + 1);
  seps_.assign(2 * maxInternal + 1, GraphSeparators::Separator{});
  noSplit_.assign(2 * maxInternal + 1, NoSplit{});
  leafLU_.resize(maxInternal + 1);
  sLU_.resize(maxInternal);
  xLU_.resize(maxInternal);
  sepEqs_.clear();
  // All separators together get a quarter of the active equations' room (a cross-section of
  // 18-24 equations per split of ~144 active ones is what a bridge takes, §5f).
  sepBudget_ = hierarchical ? std::max(kMaxSeparator, maxM / 4) : 0;
  sepEqs_.reserve(sepBudget_);
  sideA_.reserve(maxM);
  sideB_.reserve(maxM);
  if (hierarchical) {
    const std::size_t r = kMaxSeparator;
    pool_.assign(static_cast<std::size_t>(depth + 1) * 3 * r * maxK + maxInternal * 2 * r * r, 0.0);
    const std::size_t ns = sepEqs_.capacity();
    sepJS_.resize(maxM, ns);
    sepSJ_.resize(ns, maxM);
    sepSS_.resize(ns, ns);
    smat_.resize(2 * r, 2 * r);
    xji_.resize(maxGroups, r);
    xij_.resize(r, maxGroups);
  }
}

void CapacitanceTree::plan(const std::vector<int>& J, long generation, bool split) {
  J_ = &J;
  generation_ = generation;
  hnodes_.clear();
  sepEqs_.clear();
  poolUsed_ = 0;
  buildTree(0, factors_.count(), split ? 0 : -1);
}

int CapacitanceTree::leaves() const {
  int n = 0;
  for (const HNode& h : hnodes_) n += h.left == -1;
  return n;
}

bool CapacitanceTree::factor(const Eigen::MatrixXd& G, int m) {
  G_ = &G;
  m_ = m;
  if (factors_.columns() == 0) return true;
  WorkerPool& pool = WorkerPool::shared();
  const HNode& root = hnodes_[0];
  if (root.left < 0 || pool.threads() < 2) return factorNode(0, 0, false);
  // A split root: its two halves are independent (their own leaves, separators, LUs and pool
  // blocks), each factorised whole on one thread of the team with that thread's scratch; then
  // the root joins them (its own halves' products on the team again). Each node's arithmetic
  // is the same on whichever thread, so the factors are bit for bit the one-thread ones.
  if (static_cast<int>(scratch_.size()) < pool.threads()) scratch_.resize(pool.threads());
  if (static_cast<int>(threadError_.size()) < pool.threads()) threadError_.resize(pool.threads());
  // (Eigen's resize to the size a matrix has allocates nothing.)
  for (int t = 1; t < pool.threads(); ++t) {
    scratch_[t].smat.resize(smat_.rows(), smat_.cols());
    scratch_[t].xji.resize(xji_.rows(), xji_.cols());
    scratch_[t].xij.resize(xij_.rows(), xij_.cols());
  }
  char ok[2] = {0, 0};
  auto half = [&](int i, int t) {
    try {
      ok[i] = factorNode(i == 0 ? root.left : root.right, t, true);
    } catch (...) {  // (an allocation failing): raised on this thread below
      ok[i] = 0;
      threadError_[t] = std::current_exception();
    }
  };
  pool.forEach(2, half);
  raiseThreadError();
  return ok[0] && ok[1] && joinHalves(0, 0, true);
}

void CapacitanceTree::raiseThreadError() {
  for (std::exception_ptr& e : threadError_)
    if (e) std::rethrow_exception(std::exchange(e, nullptr));
}

int CapacitanceTree::buildTree(int b0, int b1, int depth) {
  const int idx = static_cast<int>(hnodes_.size());
  HNode node;
  node.b0 = b0;
  node.b1 = b1;
  node.c0 = b1 > b0 ? factors_.block(b0).col0 : 0;
  node.c1 = b1 > b0 ? factors_.block(b1 - 1).col0 + factors_.block(b1 - 1).kc : 0;
  hnodes_.push_back(node);
  const int order = node.c1 - node.c0;
  int leafCount = 0, internalCount = 0;
  for (const HNode& h : hnodes_) (h.left == -1 ? leafCount : internalCount) += 1;
  auto makeLeaf = [&]() {
    hnodes_[idx].left = hnodes_[idx].right = -1;
    hnodes_[idx].lu = leafCount - 1;
    return idx;
  };
  // Room: a split adds one internal node and one more leaf.
  if (depth < 0 || order <= kLeafOrder || idx >= static_cast<int>(seps_.size()) ||
      internalCount + 1 > static_cast<int>(sLU_.size()) || leafCount + 1 > static_cast<int>(leafLU_.size()) ||
      hnodes_.size() + 2 > hnodes_.capacity())
    return makeLeaf();
  // Split points from the middle of the order outward, each half keeping a quarter of it; the
  // separator this node had is kept while it still separates the halves (its columns and
  // gathered rows stay), else one is sought.
  // A search that failed for this node's blocks with this J fails again: not repeated until J
  // changes (each attempt is a breadth-first search of the linear part's graph).
  NoSplit& failed = noSplit_[idx];
  if (failed.generation == generation_ && failed.b0 == b0 && failed.b1 == b1) return makeLeaf();
  int mid = b0 + 1;
  while (mid < b1 - 1 && factors_.block(mid).col0 - node.c0 < order / 2) ++mid;
  int split = -1;
  for (int d = 0; split < 0 && d < std::min(b1 - b0, kSplitTries); ++d) {
    for (int sign : {-1, 1}) {
      const int s = mid + sign * d;
      if (split >= 0 || s <= b0 || s >= b1 || (d == 0 && sign > 0)) continue;
      const int ka = factors_.block(s).col0 - node.c0;
      if (4 * ka < order || 4 * (order - ka) < order) continue;
      sideA_.clear();
      sideB_.clear();
      for (int b = b0; b < b1; ++b) {
        std::vector<int>& side = b < s ? sideA_ : sideB_;
        for (int g = 0; g < factors_.block(b).nS; ++g) side.push_back((*J_)[factors_.positions(factors_.block(b))[g]]);
      }
      if (GraphSeparators::stillSeparates(seps_[idx], sideA_, sideB_)) {
        split = s;
      } else if (graph_.separate(sideA_, sideB_, kMaxSeparator, trySep_)) {
        std::swap(seps_[idx], trySep_);
        split = s;
      }
    }
  }
  if (split < 0) {
    failed = NoSplit{generation_, b0, b1};
    return makeLeaf();
  }
  const int r = static_cast<int>(seps_[idx].eqs.size());
  const int ka = factors_.block(split).col0 - node.c0, kb = order - ka;
  // Pool room: P_a, Q_a, Y_a (ka × r each), the same for b, the 2r × r scratch of solves.
  const std::size_t need = 3 * static_cast<std::size_t>(r) * (ka + kb) + 2 * static_cast<std::size_t>(r) * kMaxSeparator;
  if (poolUsed_ + need > pool_.size() || sepEqs_.size() + r > static_cast<std::size_t>(sepBudget_)) return makeLeaf();
  HNode& h = hnodes_[idx];
  h.r = r;
  h.lu = internalCount;
  h.sepOff = static_cast<int>(sepEqs_.size());
  sepEqs_.insert(sepEqs_.end(), seps_[idx].eqs.begin(), seps_[idx].eqs.end());
  auto take = [&](std::size_t count) {
    const std::size_t off = poolUsed_;
    poolUsed_ += count;
    return off;
  };
  const std::size_t sa = static_cast<std::size_t>(ka) * r, sb = static_cast<std::size_t>(kb) * r;
  h.pa = take(sa);
  h.qa = take(sa);
  h.ya = take(sa);
  h.pb = take(sb);
  h.qb = take(sb);
  h.yb = take(sb);
  h.scratch = take(2 * static_cast<std::size_t>(r) * kMaxSeparator);
  // Mark this node internal before the children count the leaves.
  hnodes_[idx].left = hnodes_[idx].right = -2;
  const int left = buildTree(b0, split, depth + 1);
  const int right = buildTree(split, b1, depth + 1);
  hnodes_[idx].left = left;
  hnodes_[idx].right = right;
  return idx;
}

bool CapacitanceTree::factorLeaf(int node, int t, bool shareBlocks) {
  const HNode& h = hnodes_[node];
  const int kl = h.c1 - h.c0;
  Eigen::MatrixXd& Tt = t == 0 ? T_ : scratch_[t].T;
  auto G = G_->topLeftCorner(m_, m_);
  auto cap = cap_.block(h.c0, h.c0, kl, kl);
  // T = G[rows, :] Ũ_leaf block by block (G's columns at the block's positions times U_b),
  // then cap = I + Ṽᵀ T (V_bᵀ times T's rows at the block's positions): dense products of
  // rows × |b| × kc_b and kc_b × |b| × k, O(rows·k·|b|). The rows: all of J for a leaf of every
  // block, else the range of positions the leaf's blocks hold (contiguous but for lifted-off
  // elements', as J follows the blocks' order, §5f).
  int rmin = 0, rmax = m_ - 1;
  if (h.b0 != 0 || h.b1 != factors_.count()) {
    rmin = m_;
    rmax = -1;
    for (int b = h.b0; b < h.b1; ++b)
      for (int g = 0; g < factors_.block(b).nS; ++g) {
        rmin = std::min(rmin, factors_.positions(factors_.block(b))[g]);
        rmax = std::max(rmax, factors_.positions(factors_.block(b))[g]);
      }
  }
  const int nr = rmax - rmin + 1;
  int nsMax = 0;
  for (int b = h.b0; b < h.b1; ++b) nsMax = std::max(nsMax, factors_.block(b).nS);
  // One leaf alone (a single vehicle's matrix, order ≤ kLeafOrder): its blocks' products on the
  // team instead (each block its own columns of T, then its own rows of C; a thread's own
  // gathered columns and rows), the LU after on this thread. Either way each block's products
  // are the same, so C is bit for bit the same.
  WorkerPool& pool = WorkerPool::shared();
  const int nb = h.b1 - h.b0;
  const int team = shareBlocks && nb >= 2 ? pool.threads() : 1;
  // (A leaf on the team, t ≥ 1, finds scratch_ sized by factor(): only the caller resizes it.)
  if (t == 0 && static_cast<int>(scratch_.size()) < team) scratch_.resize(team);
  // Another thread's scratch grows to the leaves it meets (first formations): a leaf's own
  // thread t ≥ 1 needs its T too, the team's helpers only their gathered columns and rows.
  auto grow = [&](LeafScratch& sc, bool withT) {
    if (withT && (sc.T.rows() < nr || sc.T.cols() < kl))
      sc.T.resize(std::max<Eigen::Index>(nr, sc.T.rows()), std::max<Eigen::Index>(kl, sc.T.cols()));
    if (sc.gathered.rows() < nr || sc.gathered.cols() < nsMax)
      sc.gathered.resize(std::max<Eigen::Index>(nr, sc.gathered.rows()), std::max<Eigen::Index>(nsMax, sc.gathered.cols()));
    if (sc.rowsT.rows() < nsMax || sc.rowsT.cols() < kl)
      sc.rowsT.resize(std::max<Eigen::Index>(nsMax, sc.rowsT.rows()), std::max<Eigen::Index>(kl, sc.rowsT.cols()));
  };
  if (t != 0) grow(scratch_[t], true);
  for (int thread = 1; thread < team; ++thread) grow(scratch_[thread], false);
  auto T = Tt.topLeftCorner(nr, kl);
  // (With the team, `thread` is the team's; alone, the caller's own t.)
  auto columnsOfT = [&](int i, int thread) {
    const FactorBlock& blk = factors_.block(h.b0 + i);
    auto GS = (thread == 0 ? gathered_ : scratch_[thread].gathered).topLeftCorner(nr, blk.nS);
    const int* p = factors_.positions(blk);
    for (int c = 0; c < blk.nS; ++c) GS.col(c) = G.col(p[c]).segment(rmin, nr);
    T.middleCols(blk.col0 - h.c0, blk.kc).noalias() = GS * factors_.U(blk);
  };
  auto rowsOfC = [&](int i, int thread) {
    const FactorBlock& blk = factors_.block(h.b0 + i);
    auto TS = (thread == 0 ? rowsT_ : scratch_[thread].rowsT).topLeftCorner(blk.nS, kl);
    const int* p = factors_.positions(blk);
    for (int r = 0; r < blk.nS; ++r) TS.row(r) = T.row(p[r] - rmin);
    if (blk.vIdentity) cap.middleRows(blk.col0 - h.c0, blk.kc) = TS;
    else cap.middleRows(blk.col0 - h.c0, blk.kc).noalias() = factors_.V(blk).transpose() * TS;
  };
  if (team > 1) {
    // The products write preallocated blocks only: nothing in them throws.
    pool.forEach(nb, columnsOfT);
    pool.forEach(nb, rowsOfC);
  } else {
    for (int i = 0; i < nb; ++i) columnsOfT(i, t);
    for (int i = 0; i < nb; ++i) rowsOfC(i, t);
  }
  cap.diagonal().array() += 1.0;
  Eigen::PartialPivLU<Eigen::MatrixXd>& lu = leafLU_[h.lu];
  lu.compute(cap);
  return lu.rcond() > 10 * std::numeric_limits<double>::epsilon();
}

bool CapacitanceTree::factorNode(int node, int t, bool inTeam) {
  const HNode& h = hnodes_[node];
  if (h.left < 0) return factorLeaf(node, t, !inTeam);
  return factorNode(h.left, t, inTeam) && factorNode(h.right, t, inTeam) && joinHalves(node, t, false);
}

bool CapacitanceTree::joinHalves(int node, int t, bool onTeam) {
  const HNode& h = hnodes_[node];
  const int r = h.r;
  if (r == 0) return true;  // the halves are not coupled at all (G's block between them is 0)
  const int cm = hnodes_[h.right].c0;
  const int ka = cm - h.c0, kb = h.c1 - cm;
  // X[I, I] and its LU (X = A_lin⁻¹ is symmetric positive definite here: the split is used
  // only with an SPD linear part, so X[I, I] is too).
  auto XII = sepSS_.block(h.sepOff, h.sepOff, r, r);
  Eigen::PartialPivLU<Eigen::MatrixXd>& xlu = xLU_[h.lu];
  xlu.compute(XII);
  if (!(xlu.rcond() > 10 * std::numeric_limits<double>::epsilon())) return false;
  // P = Ṽᵀ X[J, I] and Q = X[I, I]⁻¹ X[I, J] Ũ of each half, block by block, then Y = C⁻¹ P
  // by the half's own solve: the two halves touch their own pool blocks and subtrees only, so
  // on the team they are two calls, each with its thread's scratch.
  auto halfFactors = [&](int side, int thread) {
    const int bFrom = side == 0 ? h.b0 : hnodes_[h.right].b0, bTo = side == 0 ? hnodes_[h.right].b0 : h.b1;
    const int c0 = side == 0 ? h.c0 : cm, k = side == 0 ? ka : kb;
    auto P = poolMat(side == 0 ? h.pa : h.pb, k, r);
    auto Q = poolMat(side == 0 ? h.qa : h.qb, r, k);
    Eigen::MatrixXd& xjiT = thread == 0 ? xji_ : scratch_[thread].xji;
    Eigen::MatrixXd& xijT = thread == 0 ? xij_ : scratch_[thread].xij;
    for (int b = bFrom; b < bTo; ++b) {
      const FactorBlock& blk = factors_.block(b);
      const int* p = factors_.positions(blk);
      auto XJI = xjiT.topLeftCorner(blk.nS, r);
      auto XIJ = xijT.topLeftCorner(r, blk.nS);
      for (int g = 0; g < blk.nS; ++g) {
        XJI.row(g) = sepJS_.block(p[g], h.sepOff, 1, r);
        XIJ.col(g) = sepSJ_.block(h.sepOff, p[g], r, 1);
      }
      if (blk.vIdentity) P.middleRows(blk.col0 - c0, blk.kc) = XJI;
      else P.middleRows(blk.col0 - c0, blk.kc).noalias() = factors_.V(blk).transpose() * XJI;
      Q.middleCols(blk.col0 - c0, blk.kc).noalias() = XIJ * factors_.U(blk);
    }
    Q = xlu.permutationP() * Q;
    xlu.matrixLU().triangularView<Eigen::UnitLower>().solveInPlace(Q);
    xlu.matrixLU().triangularView<Eigen::Upper>().solveInPlace(Q);
    auto Y = poolMat(side == 0 ? h.ya : h.yb, k, r);
    Y = P;
    solveNode(side == 0 ? h.left : h.right, Y);
  };
  if (onTeam) {
    auto task = [&](int side, int thread) {
      try {
        halfFactors(side, thread);
      } catch (...) {
        threadError_[thread] = std::current_exception();
      }
    };
    WorkerPool::shared().forEach(2, task);
    raiseThreadError();
  } else {
    halfFactors(0, t);
    halfFactors(1, t);
  }
  auto Ya = poolMat(h.ya, ka, r);
  auto Yb = poolMat(h.yb, kb, r);
  Eigen::MatrixXd& smatT = t == 0 ? smat_ : scratch_[t].smat;
  auto S = smatT.topLeftCorner(2 * r, 2 * r);
  S.setIdentity();
  S.topRightCorner(r, r).noalias() = poolMat(h.qb, r, kb) * Yb;
  S.bottomLeftCorner(r, r).noalias() = poolMat(h.qa, r, ka) * Ya;
  Eigen::PartialPivLU<Eigen::MatrixXd>& slu = sLU_[h.lu];
  slu.compute(S);
  return slu.rcond() > 10 * std::numeric_limits<double>::epsilon();
}

void CapacitanceTree::solveNode(int node, Eigen::Ref<Eigen::MatrixXd> X) {
  const HNode& h = hnodes_[node];
  if (h.left < 0) {
    const Eigen::PartialPivLU<Eigen::MatrixXd>& lu = leafLU_[h.lu];
    X = lu.permutationP() * X;
    lu.matrixLU().triangularView<Eigen::UnitLower>().solveInPlace(X);
    lu.matrixLU().triangularView<Eigen::Upper>().solveInPlace(X);
    return;
  }
  // z = diag(C_aa, C_bb)⁻¹ t; w = S⁻¹ [Q_b z_b; Q_a z_a]; x = z − [Y_a w_1; Y_b w_2].
  const int r = h.r, nc = static_cast<int>(X.cols());
  const int ka = hnodes_[h.right].c0 - h.c0, kb = h.c1 - hnodes_[h.right].c0;
  auto Xa = X.topRows(ka);
  auto Xb = X.bottomRows(kb);
  solveNode(h.left, Xa);
  solveNode(h.right, Xb);
  if (r == 0) return;
  auto W = poolMat(h.scratch, 2 * r, nc);
  W.topRows(r).noalias() = poolMat(h.qb, r, kb) * Xb;
  W.bottomRows(r).noalias() = poolMat(h.qa, r, ka) * Xa;
  const Eigen::PartialPivLU<Eigen::MatrixXd>& slu = sLU_[h.lu];
  W = slu.permutationP() * W;
  slu.matrixLU().triangularView<Eigen::UnitLower>().solveInPlace(W);
  slu.matrixLU().triangularView<Eigen::Upper>().solveInPlace(W);
  Xa.noalias() -= poolMat(h.ya, ka, r) * W.topRows(r);
  Xb.noalias() -= poolMat(h.yb, kb, r) * W.bottomRows(r);
}

void CapacitanceTree::solve(const Eigen::Ref<const Eigen::VectorXd>& yJ, Eigen::Ref<Eigen::VectorXd> w) {
  w.setZero();
  if (factors_.columns() == 0) return;
  auto t = t_.head(factors_.columns());
  factors_.applyVt(yJ, t);
  auto s = s_.head(factors_.columns());
  if (hnodes_[0].left == -1) {
    // One leaf: the LU's own vector solve (its triangular kernels for one right-hand side;
    // solveNode's matrix ones round differently, and the one-LU path stays bitwise as it was).
    s = leafLU_[hnodes_[0].lu].solve(t);
  } else {
    s = t;
    solveNode(0, Eigen::Map<Eigen::MatrixXd>(s_.data(), factors_.columns(), 1));
  }
  factors_.addU(s, w);
}

void CapacitanceTree::planProduct() {
  // G q by the tree (§5f) needs every position of J in exactly one leaf, each leaf's positions
  // one range (J follows the blocks): then G's block between two subtrees is X[J_a, I]
  // X[I, I]⁻¹ X[I, J_b] through their parent's separator, which was checked for exactly those
  // equations. A lifted-off element's positions are in no block: then G q stays dense.
  treeProduct_ = false;
  if (!leafRanges(m_)) return;
  // Internal nodes after their children (children come later in the preorder).
  for (int i = static_cast<int>(hnodes_.size()) - 1; i >= 0; --i) {
    HNode& h = hnodes_[i];
    if (h.left == -1) continue;
    h.p0 = std::min(hnodes_[h.left].p0, hnodes_[h.right].p0);
    h.p1 = std::max(hnodes_[h.left].p1, hnodes_[h.right].p1);
  }
  treeProduct_ = true;
}

void CapacitanceTree::leafBounds(std::vector<int>& bounds) const {
  bounds.clear();
  for (const HNode& h : hnodes_)
    if (h.left == -1) {
      bounds.push_back(h.p0);
      bounds.push_back(h.p1);
    }
}

bool CapacitanceTree::leafRanges(int m) {
  m_ = m;
  if (hnodes_.size() < 2) return false;
  std::fill(leafMark_.begin(), leafMark_.begin() + m_, -1);
  for (int i = 0; i < static_cast<int>(hnodes_.size()); ++i) {
    HNode& h = hnodes_[i];
    if (h.left != -1) continue;
    h.p0 = m_;
    h.p1 = 0;
    for (int b = h.b0; b < h.b1; ++b)
      for (int g = 0; g < factors_.block(b).nS; ++g) {
        const int a = factors_.positions(factors_.block(b))[g];
        if (leafMark_[a] >= 0 && leafMark_[a] != i) return false;  // shared with another leaf
        leafMark_[a] = i;
        h.p0 = std::min(h.p0, a);
        h.p1 = std::max(h.p1, a + 1);
      }
  }
  for (int a = 0; a < m_; ++a)
    if (leafMark_[a] < 0) return false;
  for (int i = 0; i < static_cast<int>(hnodes_.size()); ++i) {
    const HNode& h = hnodes_[i];
    if (h.left != -1) continue;
    for (int a = h.p0; a < h.p1; ++a)
      if (leafMark_[a] != i) return false;  // not one range
  }
  return true;
}

void CapacitanceTree::gProduct(const Eigen::Ref<const Eigen::VectorXd>& q, Eigen::Ref<Eigen::VectorXd> y,
                            bool subtract) {
  auto G = G_->topLeftCorner(m_, m_);
  if (!treeProduct_) {
    if (subtract) y.noalias() -= G * q;
    else y.noalias() = G * q;
    return;
  }
  // The leaves' diagonal blocks of G, and between the two halves of every internal node
  // X[J_a, I] (X[I, I]⁻¹ (X[I, J_b] q_b)) and the same the other way: O(m·|I|) per level
  // instead of O(m²).
  if (!subtract) y.setZero();
  const double sign = subtract ? -1.0 : 1.0;
  for (const HNode& h : hnodes_) {
    if (h.left == -1) {
      const int len = h.p1 - h.p0;
      y.segment(h.p0, len).noalias() += sign * (G.block(h.p0, h.p0, len, len) * q.segment(h.p0, len));
      continue;
    }
    const int r = h.r;
    if (r == 0) continue;
    const Eigen::PartialPivLU<Eigen::MatrixXd>& xlu = xLU_[h.lu];
    auto t = gt_.head(r);
    for (const auto& [from, to] : {std::pair{h.right, h.left}, std::pair{h.left, h.right}}) {
      const HNode& f = hnodes_[from];
      const HNode& d = hnodes_[to];
      t.noalias() = sepSJ_.block(h.sepOff, f.p0, r, f.p1 - f.p0) * q.segment(f.p0, f.p1 - f.p0);
      t = xlu.permutationP() * t;
      xlu.matrixLU().triangularView<Eigen::UnitLower>().solveInPlace(t);
      xlu.matrixLU().triangularView<Eigen::Upper>().solveInPlace(t);
      y.segment(d.p0, d.p1 - d.p0).noalias() += sign * (sepJS_.block(d.p0, h.sepOff, d.p1 - d.p0, r) * t);
    }
  }
}

}  // namespace wrisees
