#include "wrisees/LowRankSolve.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <iterator>

#include "wrisees/DofMap.h"
#include "wrisees/Domain.h"
#include "wrisees/Element.h"
#include "wrisees/Node.h"

namespace wrisees {

void LowRankSolve::build(Domain& d, const DofMap& map, const Assembler& all, const std::string& solverName) {
  neq_ = map.numEquations();
  inSupport_.assign(neq_, 0);
  pendSlots_.clear();
  lastM_ = 0;
  nonlinear_.clear();
  alwaysActive_.clear();
  maxM_ = 0;
  linearElements_.clear();
  std::size_t ordinal = 0;  // the element's place in the domain, as the assembler counts
  for (auto& [tag, e] : d.elements()) {
    const std::size_t k = ordinal++;
    if (e->isLinear()) {
      linearElements_.push_back(e.get());
      continue;
    }
    NonlinearElement ne{e.get(), {}, all.segmentSize(k, 0), {}, {}};
    int segMax = 0;
    std::vector<int> common;  // equations of every segment so far
    for (int seg = 0; seg < e->numSegments(); ++seg) {
      const std::vector<Term>& terms = all.segmentTerms(k, seg);
      ne.segments.push_back(&terms);
      std::vector<int> eqs;
      for (const Term& t : terms) eqs.push_back(t.eq);
      std::sort(eqs.begin(), eqs.end());
      eqs.erase(std::unique(eqs.begin(), eqs.end()), eqs.end());
      std::vector<std::vector<int>> groups(eqs.size());
      for (std::size_t i = 0; i < terms.size(); ++i)
        groups[std::lower_bound(eqs.begin(), eqs.end(), terms[i].eq) - eqs.begin()].push_back(static_cast<int>(i));
      ne.groups.push_back(std::move(groups));
      segMax = std::max(segMax, static_cast<int>(eqs.size()));
      if (seg == 0) common = eqs;
      else {
        std::vector<int> both;
        std::set_intersection(common.begin(), common.end(), eqs.begin(), eqs.end(),
                              std::back_inserter(both));
        common.swap(both);
      }
    }
    alwaysActive_.insert(alwaysActive_.end(), common.begin(), common.end());
    ne.common = common;
    maxM_ += segMax;
    nonlinear_.push_back(std::move(ne));
  }
  std::sort(alwaysActive_.begin(), alwaysActive_.end());
  alwaysActive_.erase(std::unique(alwaysActive_.begin(), alwaysActive_.end()), alwaysActive_.end());
  // More elements than one leaf holds at 9 columns each (the smallest block, the WRI CTS):
  // the capacitance matrix may be split (§5f).
  const bool manyElements = static_cast<int>(nonlinear_.size()) > kLeafOrder / 9;
  applicable_ = !nonlinear_.empty() && maxM_ > 0 && maxM_ <= (manyElements ? kMaxSplitEquations : kMaxEquations) &&
                2 * maxM_ <= neq_;
  general_.reset();
  spd_.reset();
  linSolver_ = nullptr;
  generalAnalyzed_ = spdAnalyzed_ = false;
  linValid_ = linFailed_ = false;
  stats_ = LowRankStats{};
  if (!applicable_) return;

  linear_.build(d, map, AssemblyPart::LinearOnly);
  // For the split the elements are ordered along the linear part's graph.
  const int nNonlinear = static_cast<int>(nonlinear_.size());
  hierarchical_ = manyElements;
  if (hierarchical_) {
    // One graph vertex per node: the node owning each equation.
    std::vector<int> tags(neq_), owner(neq_);
    for (int eq = 0; eq < neq_; ++eq) tags[eq] = map.equationOwner(eq).first;
    std::vector<int> sorted = tags;
    std::sort(sorted.begin(), sorted.end());
    sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
    for (int eq = 0; eq < neq_; ++eq)
      owner[eq] = static_cast<int>(std::lower_bound(sorted.begin(), sorted.end(), tags[eq]) - sorted.begin());
    graph_.build(linear_.matrix(), owner);
  }
  order_.resize(nNonlinear);
  for (int i = 0; i < nNonlinear; ++i) order_[i] = i;
  orderKey_.assign(nNonlinear, 0.0);
  general_ = makeLinearSolver(solverName);
  if (!general_->requiresSymmetric()) spd_ = makeConstantSPDSolver();
  int maxSize = 0, sumCols = 0;
  for (const NonlinearElement& ne : nonlinear_) {
    maxSize = std::max(maxSize, ne.size);
    int cols = ne.size;
    for (const auto& groups : ne.groups) cols = std::max(cols, static_cast<int>(groups.size()));
    sumCols += cols;
  }
  // k: at most every block whole (a column per equation, or its size on a subspace) plus one
  // column per shifted equation.
  maxK_ = sumCols + static_cast<int>(alwaysActive_.size());
  elem_.resize(maxSize * maxSize, 1);
  basis_.resize(maxSize, maxSize);
  left_.resize(maxSize, maxSize);
  right_.resize(maxSize, maxSize);
  J_.assign(maxM_, -1);
  pos_.assign(neq_, -1);
  m_ = 0;
  k_ = 0;
  B_.resize(maxM_, maxM_);
  G_.resize(maxM_, maxM_);
  T_.resize(maxM_, maxK_);
  cap_.resize(maxK_, maxK_);
  yJ_.resize(maxM_);
  xJ_.resize(maxM_);
  w_.resize(maxM_);
  bx_.resize(maxM_);
  t_.resize(maxK_);
  s_.resize(maxK_);
  // Each block: at most its element's distinct equations (the groups) as positions, and a
  // dense groups × columns factor pair (columns: its size on a subspace, the groups whole).
  std::size_t posRoom = alwaysActive_.size(), valRoom = alwaysActive_.size() * alwaysActive_.size();
  int maxGroups = std::max(1, static_cast<int>(alwaysActive_.size()));
  for (const NonlinearElement& ne : nonlinear_) {
    int g = 0;
    for (const auto& groups : ne.groups) g = std::max(g, static_cast<int>(groups.size()));
    posRoom += g;
    valRoom += static_cast<std::size_t>(g) * std::max(g, ne.size);
    maxGroups = std::max(maxGroups, g);
  }
  blocks_.reserve(2 * nonlinear_.size() + 1);
  shiftSeen_.assign(maxM_, 0);
  leafMark_.assign(maxM_, -1);
  gt_.resize(kMaxSeparator);
  treeProduct_ = false;
  blkPos_.assign(posRoom, 0);
  blkU_.assign(valRoom, 0.0);
  blkV_.assign(valRoom, 0.0);
  gathered_.resize(maxM_, maxGroups);
  rowsT_.resize(maxGroups, maxK_);
  smallIn_.resize(std::max(maxGroups, maxK_));
  oldJ_.assign(maxM_, -1);
  changed_.reserve(maxM_);
  gValid_ = false;
  pendJ_.setZero(maxM_);
  pendJValid_ = true;
  lastXJ_.resize(maxM_);
  shiftPos_.reserve(alwaysActive_.size());
  work_.resize(neq_, maxM_);
  // The hierarchy's buffers: at most maxInternal splits (each half keeps more than a quarter of
  // kLeafOrder), each with a separator of at most kMaxSeparator equations.
  const int maxInternal = hierarchical_ ? 4 * maxK_ / kLeafOrder + 1 : 0;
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
  sepBudget_ = hierarchical_ ? std::max(kMaxSeparator, maxM_ / 4) : 0;
  sepEqs_.reserve(sepBudget_);
  sideA_.reserve(maxM_);
  sideB_.reserve(maxM_);
  if (hierarchical_) {
    const std::size_t r = kMaxSeparator;
    pool_.assign(static_cast<std::size_t>(depth + 1) * 3 * r * maxK_ + maxInternal * 2 * r * r, 0.0);
    const std::size_t ns = sepEqs_.capacity();
    sepJS_.resize(maxM_, ns);
    sepSJ_.resize(ns, maxM_);
    sepSS_.resize(ns, ns);
    gatheredSeps_.reserve(ns);
    smat_.resize(2 * r, 2 * r);
    xji_.resize(maxGroups, r);
    xij_.resize(r, maxGroups);
  }
  // Room for the active set and the previous one (the next rail nodes are a few columns each),
  // and for the separators.
  const int capacity = std::min(neq_, std::max(2 * maxM_ + sepBudget_, 64));
  Z_.resize(neq_, capacity);
  slotEq_.assign(capacity, -1);
  lastUse_.assign(capacity, -1);
  eqSlot_.assign(neq_, -1);
  missing_.reserve(maxM_ + sepEqs_.capacity());
  lastQ_.assign(maxM_, 0.0);
  lastSlot_.assign(maxM_, -1);
  lastM_ = 0;
  pendCoef_.assign(capacity, 0.0);
  pendListed_.assign(capacity, 0);
  pendX_.resize(neq_);
  pendSolved_.resize(neq_);
  pendSlots_.clear();
  pendSlots_.reserve(capacity);
}

void LowRankSolve::invalidate() {
  linValid_ = linFailed_ = false;
  clearColumns();
}

void LowRankSolve::clearColumns() {
  // Pending increments are in terms of the columns: add them before the columns go.
  flushPending();
  lastM_ = 0;
  gValid_ = false;
  std::fill(slotEq_.begin(), slotEq_.end(), -1);
  std::fill(eqSlot_.begin(), eqSlot_.end(), -1);
}

bool LowRankSolve::factorWith(LinearSolver& solver, bool& analyzed, const Eigen::SparseMatrix<double>& A) {
  if (!analyzed) {
    solver.analyzePattern(A);
    analyzed = true;
  }
  // A numerically singular linear part (UMFPACK factorises an exactly singular one with round-off
  // pivots) would make Z huge and the update cancel: treat it as singular.
  if (!solver.factorize(A) || !(solver.rcondEstimate() > kMinLinearRcond)) return false;
  // An ill-conditioned linear part would make the update lose digits the full factorisation
  // keeps: leave such a model to the full path (which checks its own conditioning).
  lastCondition_ = stats_.linearCondition = solver.conditionEstimate(A);
  if (!(lastCondition_ < kMaxLinearCondition)) return false;
  linSolver_ = &solver;
  return true;
}

bool LowRankSolve::factorAny(const Eigen::SparseMatrix<double>& A) {
  if (general_->requiresSymmetric())
    return linear_.isSymmetric() && factorWith(*general_, generalAnalyzed_, A);
  if (linear_.isSymmetric() && factorWith(*spd_, spdAnalyzed_, A)) return true;
  return factorWith(*general_, generalAnalyzed_, A);
}

bool LowRankSolve::factorLinear(double c1, double c2, double c3) {
  if (linValid_ && c1 == lc1_ && c2 == lc2_ && c3 == lc3_) return true;
  if (linFailed_ && c1 == lc1_ && c2 == lc2_ && c3 == lc3_) return false;
  linValid_ = false;
  linFailed_ = true;
  shift_ = 0.0;
  lc1_ = c1;
  lc2_ = c2;
  lc3_ = c3;
  clearColumns();
  // Linear elements have equal current and initial tangents.
  linear_.assembleMatrix(c1, c2, c3, TangentKind::Current);
  const auto& A = linear_.matrix();
  if (!factorAny(A)) {
    if (alwaysActive_.empty()) return false;
    // Singular linear part: shift the always-active equations by δ, the median diagonal
    // magnitude of A_lin (a scale of the model's own stiffness, so I + B G stays well scaled).
    auto& Am = linear_.matrix();
    std::vector<double> diag;
    diag.reserve(neq_);
    for (int j = 0; j < neq_; ++j)
      if (const double d = std::abs(Am.coeff(j, j)); d > 0.0) diag.push_back(d);
    if (diag.empty()) return false;
    std::nth_element(diag.begin(), diag.begin() + diag.size() / 2, diag.end());
    shift_ = diag[diag.size() / 2];
    for (int eq : alwaysActive_) Am.coeffRef(eq, eq) += shift_;
    if (!factorAny(Am)) {
      shift_ = 0.0;
      return false;
    }
    ++stats_.shiftedFactorizations;
  }
  ++stats_.linearFactorizations;
  linValid_ = true;
  linFailed_ = false;
  return true;
}

void LowRankSolve::ensureColumns() {
  ++clock_;
  missing_.clear();
  for (int a = 0; a < m_; ++a) {
    const int eq = J_[a];
    if (eqSlot_[eq] >= 0) lastUse_[eqSlot_[eq]] = clock_;
    else missing_.push_back(eq);
  }
  // The separators' columns (§5f); a separator equation may also be in J or in another separator.
  for (int eq : sepEqs_) {
    if (eqSlot_[eq] >= 0) lastUse_[eqSlot_[eq]] = clock_;
    else if (std::find(missing_.begin(), missing_.end(), eq) == missing_.end()) missing_.push_back(eq);
  }
  const int total = static_cast<int>(missing_.size());
  for (int first = 0; first < total; first += static_cast<int>(work_.cols())) {
    const int k = std::min(total - first, static_cast<int>(work_.cols()));
    auto rhs = work_.leftCols(k);
    rhs.setZero();
    for (int c = 0; c < k; ++c) rhs(missing_[first + c], c) = 1.0;
    linSolver_->solveInPlace(rhs);
    stats_.columnSolves += k;
    for (int c = 0; c < k; ++c) {
      // A free slot, else the least recently used one outside the current J and separators
      // (there is one: the capacity is at least the largest m plus the separators' room).
      int slot = -1;
      for (int q = 0; q < static_cast<int>(slotEq_.size()); ++q) {
        if (slotEq_[q] < 0) {
          slot = q;
          break;
        }
        if (lastUse_[q] < clock_ && (slot < 0 || lastUse_[q] < lastUse_[slot])) slot = q;
      }
      if (pendListed_[slot]) flushPending();  // the column a pending increment needs
      if (slotEq_[slot] >= 0) eqSlot_[slotEq_[slot]] = -1;
      const int eq = missing_[first + c];
      slotEq_[slot] = eq;
      eqSlot_[eq] = slot;
      lastUse_[slot] = clock_;
      Z_.col(slot) = rhs.col(c);
    }
  }
}

bool LowRankSolve::formAndFactor(double c1, double c2, double c3, TangentKind kind) {
  treeProduct_ = false;  // until this formation's tree is planned
  if (!applicable_ || !factorLinear(c1, c2, c3)) return false;

  const int oldM = m_;
  std::copy(J_.begin(), J_.begin() + m_, oldJ_.begin());
  for (int a = 0; a < m_; ++a) pos_[J_[a]] = -1;
  m_ = 0;
  // J in the elements' order along the bridge (§5f), so that a leaf's blocks hold contiguous
  // positions; without a hierarchy the elements' own order.
  if (hierarchical_) orderElements();
  for (const int ei : order_) {
    for (const Term& t : nonlinear_[ei].active()) {
      const int eq = t.eq;
      if (pos_[eq] < 0) {
        pos_[eq] = m_;
        J_[m_++] = eq;
      }
    }
  }
  stats_.activeEquations = m_;
  // Positions that now hold another equation (a wheel crossing a rail node): the pending
  // values there are taken from the columns, G is gathered again there (§5e).
  changed_.clear();
  for (int a = 0; a < m_; ++a)
    if (a >= oldM || J_[a] != oldJ_[a]) changed_.push_back(a);
  if (!changed_.empty() || m_ != oldM) ++jGeneration_;
  if (pendJValid_ && !pendSlots_.empty())
    for (int a : changed_) pendJ_[a] = pendingFromColumns(J_[a]);
  // G follows J only in gatherActiveSet below, and the next formation regathers only the
  // positions that differ from this J: if anything between here and there gives up — an
  // element's tangent throwing (a BP tangent abandoned for the fallback, a diverging state)
  // or the symmetry check — G must be gathered whole next time, or positions whose equation
  // changed here and not again there would keep the old equation's values (a wrong Woodbury
  // solve: Newton directions off, seen as a CTS redo that no longer converged).
  const bool gWasValid = gValid_;
  gValid_ = false;
  // A symmetric solver must not meet a nonsymmetric A: the block sum is assembled to check.
  const bool checkSymmetry = general_->requiresSymmetric();
  auto B = B_.topLeftCorner(m_, m_);
  if (checkSymmetry) B.setZero();

  // B = Σ blocks P_b U_b V_bᵀ P_bᵀ (P_b: the block's positions in J). An element whose tangent
  // has its rows (or columns) in a subspace of dimension kc gives kc columns: W = (W Q) Qᵀ (or
  // Q (Qᵀ W)); otherwise the block is taken whole, W = W Iᵀ.
  k_ = 0;
  blocks_.clear();
  posUsed_ = 0;
  valUsed_ = 0;
  shiftPos_.clear();
  // With a hierarchy the shift goes in by element, next to the element's block (it is
  // diagonal, so its pieces are blocks of their own and the split can cut between wheels, §5f);
  // without, one block after all (as it always was).
  const bool shiftByElement = shift_ != 0.0 && hierarchical_;
  for (const int ei : order_) {
    const NonlinearElement& ne = nonlinear_[ei];
    if (shiftByElement) appendShift(ne);
    const int n = ne.size;
    Eigen::Map<Eigen::MatrixXd> W(elem_.data(), n, n);
    formElementMatrix(*ne.element, c1, c2, c3, kind, W);
    if (checkSymmetry)
      for (const Term& a : ne.active())
        for (const Term& b : ne.active()) B(pos_[a.eq], pos_[b.eq]) += a.c * b.c * W(a.local, b.local);
    const double wmax = W.cwiseAbs().maxCoeff();
    if (wmax == 0.0) continue;  // lift-off: the element adds nothing to A
    int kc = 0;
    bool taken = false;
    // A subspace pays only with fewer columns than the block has equations (rigid rails: 6).
    const int neqs = static_cast<int>(ne.activeGroups().size());
    for (int cand = 0; useSubspaces_ && !taken && ne.element->tangentSubspace(basis_.topLeftCorner(n, n), kc, cand);
         ++cand) {
      if (kc <= 0 || kc >= neqs) continue;
      const auto Q = basis_.topLeftCorner(n, kc);
      auto L = left_.topLeftCorner(n, kc);
      auto E = right_.topLeftCorner(n, n);
      L.noalias() = W * Q;
      E = W;
      E.noalias() -= L * Q.transpose();
      if (E.cwiseAbs().maxCoeff() <= kSubspaceTolerance * wmax) {
        appendFactors(ne, L, Q);
        taken = true;
      } else {
        auto Rt = left_.topLeftCorner(n, kc);  // (Qᵀ W)ᵀ = Wᵀ Q
        Rt.noalias() = W.transpose() * Q;
        E = W;
        E.noalias() -= Q * Rt.transpose();
        if (E.cwiseAbs().maxCoeff() <= kSubspaceTolerance * wmax) {
          // U carries the block's scale, as in the rows form (W Q, Q) and the shift block
          // (−δ I, I): the capacitance matrix's rows and columns then have like scales. With
          // (Q, Wᵀ Q) the coupling of a contact block with the static stage's shift differed by
          // |W|² between the two off-diagonal blocks, its LU's rcond fell to 1e-18 and every
          // formation took the full path (the wheelset's static stage, 30 full factorisations).
          auto Qs = basis_.topLeftCorner(n, kc);
          Qs *= wmax;
          Rt /= wmax;
          appendFactors(ne, Qs, Rt);
          taken = true;
        }
      }
    }
    if (taken) {
      ++stats_.subspaceBlocks;
    } else {
      appendWhole(ne, W);
      ++stats_.wholeBlocks;
    }
  }
  if (checkSymmetry && (B - B.transpose()).cwiseAbs().maxCoeff() > 1e-10 * B.cwiseAbs().maxCoeff())
    return false;  // J changed without G following (gValid_ stays false)
  if (shiftByElement) {
    for (int a : shiftPos_) shiftSeen_[a] = 0;
  } else if (shift_ != 0.0) {
    // −δ Σ e eᵀ over the shifted equations: one block, U = −δ I, V = I.
    for (int eq : alwaysActive_) shiftPos_.push_back(pos_[eq]);
    const int ns = static_cast<int>(shiftPos_.size());
    FactorBlock& blk = newBlock(ns, ns, true);
    std::copy(shiftPos_.begin(), shiftPos_.end(), blkPos_.begin() + blk.posOff);
    blockU(blk).setIdentity();
    blockU(blk) *= -shift_;
    blockV(blk).setIdentity();
  }
  stats_.capacitanceSize = k_;
  // The capacitance solve's hierarchy (§5f): its separators' columns are needed with J's.
  hnodes_.clear();
  sepEqs_.clear();
  poolUsed_ = 0;
  const int nBlocks = static_cast<int>(blocks_.size());
  const bool split = split_ && hierarchical_ && k_ > kLeafOrder && linSolver_->requiresSymmetric();
  buildTree(0, nBlocks, split ? 0 : -1);
  // Beyond kMaxEquations only a split capacitance matrix pays (docs/fe-core.md §5f).
  if (m_ > kMaxEquations && hnodes_.size() == 1) return false;
  ensureColumns();
  gValid_ = gWasValid;
  gatherActiveSet();
  if (k_ > 0 && !factorCapacitance()) {
    if (hnodes_.size() == 1) return false;
    // A split whose pieces did not factorise (an ill-conditioned separator block or half):
    // the whole matrix by one LU decides, as without the split.
    hnodes_.clear();
    sepEqs_.clear();
    poolUsed_ = 0;
    buildTree(0, nBlocks, -1);
    if (!factorCapacitance()) return false;
  }
  planTreeProduct();
  int leaves = 0;
  for (const HNode& h : hnodes_) leaves += h.left == -1;
  stats_.capacitanceLeaves = leaves;
  stats_.separatorEquations = static_cast<int>(sepEqs_.size());
  if (leaves > 1) ++stats_.hierarchicalFormations;
  ++stats_.formations;
  return true;
}

bool LowRankSolve::factorCapacitance() {
  if (k_ == 0) return true;
  return factorNode(0);
}

void LowRankSolve::orderElements() {
  // Along the level structure of the largest component (the bridge and its track): the mean
  // level of an element's active equations there; elements with none go last, in their order.
  const int nNonlinear = static_cast<int>(nonlinear_.size());
  const int main = graph_.largestComponent();
  for (int i = 0; i < nNonlinear; ++i) {
    double sum = 0.0;
    int count = 0;
    for (const Term& t : nonlinear_[i].active())
      if (graph_.component(t.eq) == main) {
        sum += graph_.level(t.eq);
        ++count;
      }
    orderKey_[i] = count > 0 ? sum / count : std::numeric_limits<double>::infinity();
    order_[i] = i;
  }
  std::sort(order_.begin(), order_.end(), [&](int a, int b) {
    return orderKey_[a] < orderKey_[b] || (orderKey_[a] == orderKey_[b] && a < b);
  });
}

int LowRankSolve::buildTree(int b0, int b1, int depth) {
  const int idx = static_cast<int>(hnodes_.size());
  HNode node;
  node.b0 = b0;
  node.b1 = b1;
  node.c0 = b1 > b0 ? blocks_[b0].col0 : 0;
  node.c1 = b1 > b0 ? blocks_[b1 - 1].col0 + blocks_[b1 - 1].kc : 0;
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
  if (failed.generation == jGeneration_ && failed.b0 == b0 && failed.b1 == b1) return makeLeaf();
  int mid = b0 + 1;
  while (mid < b1 - 1 && blocks_[mid].col0 - node.c0 < order / 2) ++mid;
  int split = -1;
  for (int d = 0; split < 0 && d < std::min(b1 - b0, kSplitTries); ++d) {
    for (int sign : {-1, 1}) {
      const int s = mid + sign * d;
      if (split >= 0 || s <= b0 || s >= b1 || (d == 0 && sign > 0)) continue;
      const int ka = blocks_[s].col0 - node.c0;
      if (4 * ka < order || 4 * (order - ka) < order) continue;
      sideA_.clear();
      sideB_.clear();
      for (int b = b0; b < b1; ++b) {
        std::vector<int>& side = b < s ? sideA_ : sideB_;
        for (int g = 0; g < blocks_[b].nS; ++g) side.push_back(J_[blkPos_[blocks_[b].posOff + g]]);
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
    failed = NoSplit{jGeneration_, b0, b1};
    return makeLeaf();
  }
  const int r = static_cast<int>(seps_[idx].eqs.size());
  const int ka = blocks_[split].col0 - node.c0, kb = order - ka;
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

bool LowRankSolve::factorLeaf(int node) {
  const HNode& h = hnodes_[node];
  const int kl = h.c1 - h.c0;
  auto G = G_.topLeftCorner(m_, m_);
  auto cap = cap_.block(h.c0, h.c0, kl, kl);
  // T = G[rows, :] Ũ_leaf block by block (G's columns at the block's positions times U_b),
  // then cap = I + Ṽᵀ T (V_bᵀ times T's rows at the block's positions): dense products of
  // rows × |b| × kc_b and kc_b × |b| × k, O(rows·k·|b|). The rows: all of J for a leaf of every
  // block, else the range of positions the leaf's blocks hold (contiguous but for lifted-off
  // elements', as J follows the blocks' order, §5f).
  int rmin = 0, rmax = m_ - 1;
  if (h.b0 != 0 || h.b1 != static_cast<int>(blocks_.size())) {
    rmin = m_;
    rmax = -1;
    for (int b = h.b0; b < h.b1; ++b)
      for (int g = 0; g < blocks_[b].nS; ++g) {
        rmin = std::min(rmin, blkPos_[blocks_[b].posOff + g]);
        rmax = std::max(rmax, blkPos_[blocks_[b].posOff + g]);
      }
  }
  const int nr = rmax - rmin + 1;
  auto T = T_.topLeftCorner(nr, kl);
  for (int b = h.b0; b < h.b1; ++b) {
    const FactorBlock& blk = blocks_[b];
    auto GS = gathered_.topLeftCorner(nr, blk.nS);
    const int* p = &blkPos_[blk.posOff];
    for (int c = 0; c < blk.nS; ++c) GS.col(c) = G.col(p[c]).segment(rmin, nr);
    T.middleCols(blk.col0 - h.c0, blk.kc).noalias() = GS * blockU(blk);
  }
  for (int b = h.b0; b < h.b1; ++b) {
    const FactorBlock& blk = blocks_[b];
    auto TS = rowsT_.topLeftCorner(blk.nS, kl);
    const int* p = &blkPos_[blk.posOff];
    for (int r = 0; r < blk.nS; ++r) TS.row(r) = T.row(p[r] - rmin);
    if (blk.vIdentity) cap.middleRows(blk.col0 - h.c0, blk.kc) = TS;
    else cap.middleRows(blk.col0 - h.c0, blk.kc).noalias() = blockV(blk).transpose() * TS;
  }
  cap.diagonal().array() += 1.0;
  Eigen::PartialPivLU<Eigen::MatrixXd>& lu = leafLU_[h.lu];
  lu.compute(cap);
  return lu.rcond() > 10 * std::numeric_limits<double>::epsilon();
}

bool LowRankSolve::factorNode(int node) {
  const HNode& h = hnodes_[node];
  if (h.left < 0) return factorLeaf(node);
  if (!factorNode(h.left) || !factorNode(h.right)) return false;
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
  // P = Ṽᵀ X[J, I] and Q = X[I, I]⁻¹ X[I, J] Ũ of each half, block by block.
  auto halfFactors = [&](int bFrom, int bTo, int c0, int k, std::size_t pOff, std::size_t qOff) {
    auto P = poolMat(pOff, k, r);
    auto Q = poolMat(qOff, r, k);
    for (int b = bFrom; b < bTo; ++b) {
      const FactorBlock& blk = blocks_[b];
      const int* p = &blkPos_[blk.posOff];
      auto XJI = xji_.topLeftCorner(blk.nS, r);
      auto XIJ = xij_.topLeftCorner(r, blk.nS);
      for (int g = 0; g < blk.nS; ++g) {
        XJI.row(g) = sepJS_.block(p[g], h.sepOff, 1, r);
        XIJ.col(g) = sepSJ_.block(h.sepOff, p[g], r, 1);
      }
      if (blk.vIdentity) P.middleRows(blk.col0 - c0, blk.kc) = XJI;
      else P.middleRows(blk.col0 - c0, blk.kc).noalias() = blockV(blk).transpose() * XJI;
      Q.middleCols(blk.col0 - c0, blk.kc).noalias() = XIJ * blockU(blk);
    }
    Q = xlu.permutationP() * Q;
    xlu.matrixLU().triangularView<Eigen::UnitLower>().solveInPlace(Q);
    xlu.matrixLU().triangularView<Eigen::Upper>().solveInPlace(Q);
  };
  halfFactors(h.b0, hnodes_[h.right].b0, h.c0, ka, h.pa, h.qa);
  halfFactors(hnodes_[h.right].b0, h.b1, cm, kb, h.pb, h.qb);
  auto Ya = poolMat(h.ya, ka, r);
  auto Yb = poolMat(h.yb, kb, r);
  Ya = poolMat(h.pa, ka, r);
  Yb = poolMat(h.pb, kb, r);
  solveNode(h.left, Ya);
  solveNode(h.right, Yb);
  auto S = smat_.topLeftCorner(2 * r, 2 * r);
  S.setIdentity();
  S.topRightCorner(r, r).noalias() = poolMat(h.qb, r, kb) * Yb;
  S.bottomLeftCorner(r, r).noalias() = poolMat(h.qa, r, ka) * Ya;
  Eigen::PartialPivLU<Eigen::MatrixXd>& slu = sLU_[h.lu];
  slu.compute(S);
  return slu.rcond() > 10 * std::numeric_limits<double>::epsilon();
}

void LowRankSolve::solveNode(int node, Eigen::Ref<Eigen::MatrixXd> X) {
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

void LowRankSolve::gatherActiveSet() {
  // G(a, b) depends only on J's equations at a and b (their columns stay the same: same
  // factorisation, never evicted while in J), so only the changed positions' rows and columns
  // are gathered again; all of G after the columns were cleared or a formation gave up.
  auto G = G_.topLeftCorner(m_, m_);
  if (!gValid_) {
    for (int b = 0; b < m_; ++b) {
      const int slot = eqSlot_[J_[b]];
      for (int a = 0; a < m_; ++a) G(a, b) = Z_(J_[a], slot);
    }
  } else {
    for (int a : changed_) {
      const int eq = J_[a], slot = eqSlot_[eq];
      for (int b = 0; b < m_; ++b) {
        G(b, a) = Z_(J_[b], slot);
        G(a, b) = Z_(eq, eqSlot_[J_[b]]);
      }
    }
  }
  // The separators' rows and columns of X = A_lin⁻¹ at J and at themselves (§5f), kept the same
  // way while the separators stay: each entry is a cache miss in Z, too many to read per formation.
  const int ns = static_cast<int>(sepEqs_.size());
  if (ns > 0) {
    auto JS = sepJS_.topLeftCorner(m_, ns);
    auto SJ = sepSJ_.topLeftCorner(ns, m_);
    if (!gValid_ || sepEqs_ != gatheredSeps_) {
      auto SS = sepSS_.topLeftCorner(ns, ns);
      for (int i = 0; i < ns; ++i) {
        const int slot = eqSlot_[sepEqs_[i]];
        for (int a = 0; a < m_; ++a) JS(a, i) = Z_(J_[a], slot);
        for (int j = 0; j < ns; ++j) SS(j, i) = Z_(sepEqs_[j], slot);
      }
      for (int a = 0; a < m_; ++a) {
        const int slot = eqSlot_[J_[a]];
        for (int i = 0; i < ns; ++i) SJ(i, a) = Z_(sepEqs_[i], slot);
      }
      gatheredSeps_ = sepEqs_;
    } else {
      for (int a : changed_) {
        const int eq = J_[a], slot = eqSlot_[eq];
        for (int i = 0; i < ns; ++i) {
          JS(a, i) = Z_(eq, eqSlot_[sepEqs_[i]]);
          SJ(i, a) = Z_(sepEqs_[i], slot);
        }
      }
    }
  } else {
    gatheredSeps_.clear();  // not followed through this J: gathered whole when next needed
  }
  gValid_ = true;
}

LowRankSolve::FactorBlock& LowRankSolve::newBlock(int nS, int kc, bool vIdentity) {
  FactorBlock blk{k_, kc, nS, posUsed_, valUsed_, vIdentity};
  posUsed_ += nS;
  valUsed_ += static_cast<std::size_t>(nS) * kc;
  k_ += kc;
  blocks_.push_back(blk);
  return blocks_.back();
}

void LowRankSolve::appendFactors(const NonlinearElement& ne, const Eigen::Ref<const Eigen::MatrixXd>& L,
                                 const Eigen::Ref<const Eigen::MatrixXd>& R) {
  // Row g of U_b (V_b): Σ over the terms of the g-th equation of c · L (R) at the term's DOF.
  const std::vector<Term>& terms = ne.active();
  const auto& groups = ne.activeGroups();
  const int nS = static_cast<int>(groups.size());
  FactorBlock& blk = newBlock(nS, static_cast<int>(L.cols()), false);
  auto U = blockU(blk);
  auto V = blockV(blk);
  U.setZero();
  V.setZero();
  for (int g = 0; g < nS; ++g) {
    blkPos_[blk.posOff + g] = pos_[terms[groups[g].front()].eq];
    for (int i : groups[g]) {
      U.row(g) += terms[i].c * L.row(terms[i].local);
      V.row(g) += terms[i].c * R.row(terms[i].local);
    }
  }
}

void LowRankSolve::appendShift(const NonlinearElement& ne) {
  // −δ on the element's always-active equations not shifted yet in this formation: U = −δ I,
  // V = I on those positions.
  int ns = 0;
  for (int eq : ne.common) {
    const int a = pos_[eq];
    if (a >= 0 && !shiftSeen_[a]) ++ns;
  }
  if (ns == 0) return;
  FactorBlock& blk = newBlock(ns, ns, true);
  int g = 0;
  for (int eq : ne.common) {
    const int a = pos_[eq];
    if (a < 0 || shiftSeen_[a]) continue;
    shiftSeen_[a] = 1;
    shiftPos_.push_back(a);
    blkPos_[blk.posOff + g++] = a;
  }
  blockU(blk).setIdentity();
  blockU(blk) *= -shift_;
  blockV(blk).setIdentity();
}

void LowRankSolve::appendWhole(const NonlinearElement& ne, const Eigen::Ref<const Eigen::MatrixXd>& W) {
  // The block in J's coordinates, U_b(ga, gb) = Σ a.c b.c W(a.local, b.local) over the terms
  // of equations ga and gb; V_b = I.
  const std::vector<Term>& terms = ne.active();
  const auto& groups = ne.activeGroups();
  const int nS = static_cast<int>(groups.size());
  FactorBlock& blk = newBlock(nS, nS, true);
  auto U = blockU(blk);
  U.setZero();
  blockV(blk).setIdentity();
  for (int ga = 0; ga < nS; ++ga) {
    blkPos_[blk.posOff + ga] = pos_[terms[groups[ga].front()].eq];
    for (int gb = 0; gb < nS; ++gb)
      for (int ia : groups[ga])
        for (int ib : groups[gb])
          U(ga, gb) += terms[ia].c * terms[ib].c * W(terms[ia].local, terms[ib].local);
  }
}

void LowRankSolve::capacitanceSolve(const Eigen::Ref<const Eigen::VectorXd>& yJ, Eigen::Ref<Eigen::VectorXd> w) {
  w.setZero();
  if (k_ == 0) return;
  auto t = t_.head(k_);
  for (const FactorBlock& blk : blocks_) {
    auto in = smallIn_.head(blk.nS);
    const int* p = &blkPos_[blk.posOff];
    for (int r = 0; r < blk.nS; ++r) in[r] = yJ[p[r]];
    t.segment(blk.col0, blk.kc).noalias() = blockV(blk).transpose() * in;
  }
  auto s = s_.head(k_);
  if (hnodes_[0].left == -1) {
    // One leaf: the LU's own vector solve (its triangular kernels for one right-hand side;
    // solveNode's matrix ones round differently, and the one-LU path stays bitwise as it was).
    s = leafLU_[hnodes_[0].lu].solve(t);
  } else {
    s = t;
    solveNode(0, Eigen::Map<Eigen::MatrixXd>(s_.data(), k_, 1));
  }
  for (const FactorBlock& blk : blocks_) {
    auto out = smallIn_.head(blk.nS);
    out.noalias() = blockU(blk) * s.segment(blk.col0, blk.kc);
    const int* p = &blkPos_[blk.posOff];
    for (int r = 0; r < blk.nS; ++r) w[p[r]] += out[r];
  }
}

void LowRankSolve::blockProduct(const Eigen::Ref<const Eigen::VectorXd>& xJ) {
  auto bx = bx_.head(m_);
  bx.setZero();
  for (const FactorBlock& blk : blocks_) {
    auto in = smallIn_.head(blk.nS);
    const int* p = &blkPos_[blk.posOff];
    for (int r = 0; r < blk.nS; ++r) in[r] = xJ[p[r]];
    auto tv = t_.head(blk.kc);
    tv.noalias() = blockV(blk).transpose() * in;
    in.noalias() = blockU(blk) * tv;
    for (int r = 0; r < blk.nS; ++r) bx[p[r]] += in[r];
  }
  // B_true = B + δ on the shifted equations.
  for (int a : shiftPos_) bx[a] += shift_ * xJ[a];
}

void LowRankSolve::planTreeProduct() {
  // G q by the tree (§5f) needs every position of J in exactly one leaf, each leaf's positions
  // one range (J follows the blocks): then G's block between two subtrees is X[J_a, I]
  // X[I, I]⁻¹ X[I, J_b] through their parent's separator, which was checked for exactly those
  // equations. A lifted-off element's positions are in no block: then G q stays dense.
  treeProduct_ = false;
  if (hnodes_.size() < 2) return;
  std::fill(leafMark_.begin(), leafMark_.begin() + m_, -1);
  for (int i = 0; i < static_cast<int>(hnodes_.size()); ++i) {
    HNode& h = hnodes_[i];
    if (h.left != -1) continue;
    h.p0 = m_;
    h.p1 = 0;
    for (int b = h.b0; b < h.b1; ++b)
      for (int g = 0; g < blocks_[b].nS; ++g) {
        const int a = blkPos_[blocks_[b].posOff + g];
        if (leafMark_[a] >= 0 && leafMark_[a] != i) return;  // shared with another leaf
        leafMark_[a] = i;
        h.p0 = std::min(h.p0, a);
        h.p1 = std::max(h.p1, a + 1);
      }
  }
  for (int a = 0; a < m_; ++a)
    if (leafMark_[a] < 0) return;
  for (int i = 0; i < static_cast<int>(hnodes_.size()); ++i) {
    const HNode& h = hnodes_[i];
    if (h.left != -1) continue;
    for (int a = h.p0; a < h.p1; ++a)
      if (leafMark_[a] != i) return;  // not one range
  }
  // Internal nodes after their children (children come later in the preorder).
  for (int i = static_cast<int>(hnodes_.size()) - 1; i >= 0; --i) {
    HNode& h = hnodes_[i];
    if (h.left == -1) continue;
    h.p0 = std::min(hnodes_[h.left].p0, hnodes_[h.right].p0);
    h.p1 = std::max(hnodes_[h.left].p1, hnodes_[h.right].p1);
  }
  treeProduct_ = true;
}

void LowRankSolve::gProduct(const Eigen::Ref<const Eigen::VectorXd>& q, Eigen::Ref<Eigen::VectorXd> y,
                            bool subtract) {
  auto G = G_.topLeftCorner(m_, m_);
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

void LowRankSolve::solve(const Eigen::VectorXd& r, Eigen::VectorXd& x) {
  linSolver_->solve(r, x);
  auto yJ = yJ_.head(m_);
  for (int a = 0; a < m_; ++a) yJ[a] = x[J_[a]];
  auto w = w_.head(m_);
  capacitanceSolve(yJ, w);
  if (m_ > kColumnsPerSolve) {
    // x = A_lin⁻¹ (r − E_J w): one more solve instead of reading m columns of n.
    pendX_ = r;
    for (int a = 0; a < m_; ++a) pendX_[J_[a]] -= w[a];
    linSolver_->solve(pendX_, x);
    ++stats_.combinationSolves;
  } else {
    for (int a = 0; a < m_; ++a)
      if (w[a] != 0.0) x.noalias() -= w[a] * Z_.col(eqSlot_[J_[a]]);
  }
  // x_J = y_J − G w, kept for addBlockProduct.
  auto xJ = xJ_.head(m_);
  xJ = yJ;
  gProduct(w, xJ, true);
  blockProduct(xJ);
}

void LowRankSolve::solveOnActiveSet(const Eigen::VectorXd& r, Eigen::VectorXd& x) {
  // y = Z r_J, y_J = G r_J; x = Z (r_J − w) with w = Ũ (I + Ṽᵀ G Ũ)⁻¹ Ṽᵀ y_J.
  auto rJ = yJ_.head(m_);
  for (int a = 0; a < m_; ++a) rJ[a] = r[J_[a]];
  auto xJ = xJ_.head(m_);
  gProduct(rJ, xJ, false);  // y_J
  auto w = w_.head(m_);
  capacitanceSolve(xJ, w);
  rJ -= w;
  x.setZero();
  for (int a = 0; a < m_; ++a) x.noalias() += rJ[a] * Z_.col(eqSlot_[J_[a]]);
  gProduct(rJ, xJ, false);  // x_J
  blockProduct(xJ);
}

bool LowRankSolve::solveOnActiveSetImplicit(const Eigen::VectorXd& r) {
  // As solveOnActiveSet, without forming x = Z (r_J − w).
  auto rJ = yJ_.head(m_);
  for (int a = 0; a < m_; ++a) rJ[a] = r[J_[a]];
  auto xJ = xJ_.head(m_);
  gProduct(rJ, xJ, false);
  auto w = w_.head(m_);
  capacitanceSolve(xJ, w);
  rJ -= w;
  lastM_ = m_;
  bool finite = true;
  for (int a = 0; a < m_; ++a) {
    lastQ_[a] = rJ[a];
    lastSlot_[a] = eqSlot_[J_[a]];
    finite = finite && std::isfinite(rJ[a]);
  }
  gProduct(rJ, xJ, false);
  lastXJ_.head(m_) = xJ;
  lastGeneration_ = jGeneration_;
  blockProduct(xJ);
  return finite && xJ.allFinite();
}

void LowRankSolve::expandLast(Eigen::VectorXd& x) const {
  x.setZero(neq_);
  for (int a = 0; a < lastM_; ++a)
    if (lastQ_[a] != 0.0) x.noalias() += lastQ_[a] * Z_.col(lastSlot_[a]);
}

void LowRankSolve::addLastToPending(double cv, double ca) {
  // One (cv, ca) for all pending columns: a change (a new step's Δt) adds the old ones first.
  if (!pendSlots_.empty() && (cv != pendCv_ || ca != pendCa_)) flushPending();
  pendCv_ = cv;
  pendCa_ = ca;
  for (int a = 0; a < lastM_; ++a) {
    const int slot = lastSlot_[a];
    if (lastQ_[a] == 0.0) continue;
    if (!pendListed_[slot]) {
      pendListed_[slot] = 1;
      pendSlots_.push_back(slot);
    }
    pendCoef_[slot] += lastQ_[a];
  }
  // Z q on J is the x_J the solve formed (docs/fe-core.md §5d), while J is the same.
  if (pendJValid_ && lastGeneration_ == jGeneration_ && lastM_ == m_) pendJ_.head(m_) += lastXJ_.head(m_);
  else pendJValid_ = false;
}

double LowRankSolve::pendingAt(int eq) const {
  if (pendJValid_)
    if (const int p = pos_[eq]; p >= 0) return pendJ_[p];
  return pendingFromColumns(eq);
}

double LowRankSolve::pendingFromColumns(int eq) const {
  double v = 0.0;
  for (int slot : pendSlots_) v += pendCoef_[slot] * Z_(eq, slot);
  return v;
}

void LowRankSolve::flushPending() {
  if (pendSlots_.empty()) return;
  // x = Σ c_s Z(:, s) first, then U, V, A: the columns are read once (at 28 spans they are
  // 8 MB, far from the caches), not once per vector.
  // Beyond kColumnsPerSolve columns, x = A_lin⁻¹ Σ c_s e_{eq(s)} by one solve costs less than
  // reading them.
  Eigen::VectorXd& x = pendX_;
  x.setZero();
  const bool bySolve = static_cast<int>(pendSlots_.size()) > kColumnsPerSolve;
  for (int slot : pendSlots_) {
    const double c = pendCoef_[slot];
    pendCoef_[slot] = 0.0;
    pendListed_[slot] = 0;
    if (c == 0.0) continue;
    if (bySolve) x[slotEq_[slot]] += c;
    else x.noalias() += c * Z_.col(slot);
  }
  if (bySolve) {
    linSolver_->solve(pendX_, pendSolved_);
    ++stats_.combinationSolves;
  }
  const Eigen::VectorXd& inc = bySolve ? pendSolved_ : x;
  *stU_ += inc;
  if (pendCv_ != 0.0 && stV_) stV_->noalias() += pendCv_ * inc;
  if (pendCa_ != 0.0 && stA_) stA_->noalias() += pendCa_ * inc;
  pendSlots_.clear();
  resetPendingOnJ();
}

void LowRankSolve::discardPending() {
  for (int slot : pendSlots_) {
    pendCoef_[slot] = 0.0;
    pendListed_[slot] = 0;
  }
  pendSlots_.clear();
  resetPendingOnJ();
}

void LowRankSolve::resetPendingOnJ() {
  pendJ_.setZero();
  pendJValid_ = true;
}

void LowRankSolve::addBlockProduct(Eigen::VectorXd& R, std::vector<int>& support) const {
  for (int a = 0; a < m_; ++a) R[J_[a]] += bx_[a];
  support.insert(support.end(), J_.begin(), J_.begin() + m_);
}

void LowRankSolve::addNonlinearResidual(bool dynamic, Eigen::VectorXd& rnl, std::vector<int>& support) const {
  const std::size_t first = support.size();
  for (const NonlinearElement& ne : nonlinear_) {
    VecRef f = dynamic ? ne.element->resistingForceIncInertia() : ne.element->resistingForce();
    for (const Term& term : ne.active()) {
      rnl[term.eq] -= term.c * f[term.local];
      // Each equation once: a DOF constrained with an arm (rigidLink beam) has terms on several
      // equations, and elements share nodes, so an equation recurs; the callers add rnl[eq] to
      // R once per entry of the support.
      if (!inSupport_[term.eq]) {
        inSupport_[term.eq] = 1;
        support.push_back(term.eq);
      }
    }
  }
  for (std::size_t i = first; i < support.size(); ++i) inSupport_[support[i]] = 0;
}

void LowRankSolve::updateNonlinearElements() const {
  for (const NonlinearElement& ne : nonlinear_) ne.element->update();
}

void LowRankSolve::updateLinearElements() const {
  for (Element* e : linearElements_) e->update();
}

}  // namespace wrisees
