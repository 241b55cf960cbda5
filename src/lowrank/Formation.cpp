// LowRankSystem, forming a step's update: the active set J, the element blocks' factors and
// the capacitance matrix (docs/fe-core.md §5b, §5c).
#include "wrisees/LowRankSystem.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <iterator>

#include "wrisees/DofMap.h"
#include "wrisees/Domain.h"
#include "wrisees/Element.h"
#include "wrisees/Node.h"
#include "wrisees/WorkerPool.h"
#include "../ScopeTimer.h"

namespace wrisees {

// A formation handed to the full path, and why (analysisStats, the model's one-time warning).
static bool declined(LowRankStats& st, const char* why) {
  ++st.declines;
  st.lastDecline = why;
  return false;
}

bool LowRankSystem::formAndFactor(double c1, double c2, double c3, TangentKind kind) {
  tree_.resetProduct();  // until this formation's tree is planned
  if (!applicable_) return declined(stats_, notApplicable_);
  // The wall time of each part (docs/fe-core.md §5b, "Where a formation's time goes"); a part
  // left by a decline or a throw counts up to there.
  using detail::ScopeTimer;
  {
    ScopeTimer timer(stats_.columnSeconds);
    if (!factorLinear(c1, c2, c3)) return declined(stats_, "the linear part is singular or ill-conditioned");
  }
  bool gWasValid = false;
  {
    ScopeTimer timer(stats_.blockSeconds);
    assembleActiveSet();
    // G follows J only in gatherActiveSet below, and the next formation regathers only the
    // positions that differ from this J: if anything between here and there gives up — an
    // element's tangent throwing (a BP tangent abandoned for the fallback, a diverging state)
    // or the symmetry check — G must be gathered whole next time, or positions whose equation
    // changed here and not again there would keep the old equation's values (a wrong Woodbury
    // solve: Newton directions off, seen as a CTS redo that no longer converged).
    gWasValid = gValid_;
    gValid_ = false;
    // A symmetric solver must not meet a nonsymmetric A: the block sum is assembled to check.
    const bool checkSymmetry = factor_.namedRequiresSymmetric();
    auto B = B_.topLeftCorner(m_, m_);
    if (checkSymmetry) B.setZero();

    // B = Σ blocks P_b U_b V_bᵀ P_bᵀ (P_b: the block's positions in J). An element whose tangent
    // has its rows (or columns) in a subspace of dimension kc gives kc columns: W = (W Q) Qᵀ (or
    // Q (Qᵀ W)); otherwise the block is taken whole, W = W Iᵀ.
    factors_.clear();
    shiftPos_.clear();
    // With a hierarchy the shift goes in by element, next to the element's block (it is
    // diagonal, so its pieces are blocks of their own and the split can cut between wheels, §5f);
    // without, one block after all (as it always was).
    const bool shiftByElement = shift_ != 0.0 && hierarchical_;
    prepareBlocks(c1, c2, c3, kind);
    for (const int ei : order_) {
      const NonlinearElement& ne = nonlinear_[ei];
      if (shiftByElement) appendShift(ne);
      appendElementBlock(ne, c1, c2, c3, kind, checkSymmetry);
    }
    if (checkSymmetry && (B - B.transpose()).cwiseAbs().maxCoeff() > 1e-10 * B.cwiseAbs().maxCoeff())
      return declined(stats_, "a symmetric system met a nonsymmetric tangent");  // (gValid_ stays false)
    appendShiftBlock(shiftByElement);
    stats_.capacitanceSize = factors_.columns();
  }
  {
    ScopeTimer timer(stats_.capacitanceSeconds);
    if (!planCapacitance())
      return declined(stats_, "a capacitance matrix too large for one dense LU, and no split at a cross-section");
  }
  {
    ScopeTimer timer(stats_.columnSeconds);
    ensureColumns();
  }
  gValid_ = gWasValid;
  {
    ScopeTimer timer(stats_.capacitanceSeconds);
    gatherActiveSet();
    if (!factorPlanned()) return declined(stats_, "the capacitance matrix is singular");
  }
  ++stats_.formations;
  return true;
}

void LowRankSystem::prepareBlocks(double c1, double c2, double c3, TangentKind kind) {
  for (int i : teamBlocks_) blockWork_[i].ready = 0;
  teamBlocks_.clear();
  WorkerPool& pool = WorkerPool::shared();
  if (kind != TangentKind::Current || pool.threads() < 2) return;
  for (int i = 0; i < static_cast<int>(nonlinear_.size()); ++i)
    if (nonlinear_[i].element->concurrentUpdate()) teamBlocks_.push_back(i);
  if (teamBlocks_.size() < 2) {
    teamBlocks_.clear();
    return;
  }
  // Each element's tangent and its block's factors into its own scratch. One that fails here
  // is left unready (a tangent not formed, too): the block loop forms it on this thread and
  // raises the error there, in the elements' order (§5g).
  auto task = [&](int i, int /*thread*/) {
    const NonlinearElement& ne = nonlinear_[teamBlocks_[i]];
    BlockWork& w = blockWork_[teamBlocks_[i]];
    try {
      ne.element->prepareTangent();
      formBlock(ne, c1, c2, c3, kind, w);
      w.ready = 1;
    } catch (...) {
    }
  };
  pool.forEach(static_cast<int>(teamBlocks_.size()), task);
}

void LowRankSystem::orderElements() {
  // Along the largest component (the bridge and its track): the mean position of an element's
  // active equations there on its principal axis; elements with none go last, in their order.
  const int nNonlinear = static_cast<int>(nonlinear_.size());
  const int main = graph_.largestComponent();
  for (int i = 0; i < nNonlinear; ++i) {
    double sum = 0.0;
    int count = 0;
    for (const Term& t : nonlinear_[i].active())
      if (graph_.component(t.eq) == main) {
        sum += eqPosition_[t.eq];
        ++count;
      }
    orderKey_[i] = count > 0 ? sum / count : std::numeric_limits<double>::infinity();
    order_[i] = i;
  }
  std::sort(order_.begin(), order_.end(), [&](int a, int b) {
    return orderKey_[a] < orderKey_[b] || (orderKey_[a] == orderKey_[b] && a < b);
  });
}

// J from the nonlinear elements' active terms, in the elements' order along the bridge (§5f),
// so that a leaf's blocks hold contiguous positions; without a hierarchy the elements' own
// order. Positions that now hold another equation are listed in changed_.
void LowRankSystem::assembleActiveSet() {
  const int oldM = m_;
  std::copy(J_.begin(), J_.begin() + m_, oldJ_.begin());
  for (int a = 0; a < m_; ++a) pos_[J_[a]] = -1;
  m_ = 0;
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
  pending_.activeSetChanged(changed_, J_);
}

// One element's block of B = Σ P_b U_b V_bᵀ P_bᵀ: formed on the team already (prepareBlocks) or
// now, then appended; with checkSymmetry its entries summed into B_ for the symmetry check.
void LowRankSystem::appendElementBlock(const NonlinearElement& ne, double c1, double c2, double c3,
                                      TangentKind kind, bool checkSymmetry) {
  const int ei = static_cast<int>(&ne - nonlinear_.data());
  BlockWork& w = blockWork_[ei].ready ? blockWork_[ei] : serialWork_;
  if (&w == &serialWork_) formBlock(ne, c1, c2, c3, kind, w);
  const int n = ne.size;
  const Eigen::Map<const Eigen::MatrixXd> W(w.elem.data(), n, n);
  if (checkSymmetry)
    for (const Term& a : ne.active())
      for (const Term& b : ne.active()) B_(pos_[a.eq], pos_[b.eq]) += a.c * b.c * W(a.local, b.local);
  switch (w.form) {
    case BlockWork::Form::Zero:
      return;  // lift-off: the element adds nothing to A
    case BlockWork::Form::Rows:
      appendFactors(ne, w.left.topLeftCorner(n, w.kc), w.basis.topLeftCorner(n, w.kc));
      ++stats_.subspaceBlocks;
      return;
    case BlockWork::Form::Columns:
      appendFactors(ne, w.basis.topLeftCorner(n, w.kc), w.left.topLeftCorner(n, w.kc));
      ++stats_.subspaceBlocks;
      return;
    case BlockWork::Form::Whole:
      appendWhole(ne, W);
      ++stats_.wholeBlocks;
      return;
  }
}

// The element's W = c1 K + c2 C + c3 M and its factors: on a tangent subspace of dimension kc
// when its rows (or columns) lie in one, W = (W Q) Qᵀ or Q (Qᵀ W), else whole, W = W Iᵀ. Only
// the element and w are touched (the team forms several at once).
void LowRankSystem::formBlock(const NonlinearElement& ne, double c1, double c2, double c3, TangentKind kind,
                              BlockWork& w) const {
  const int n = ne.size;
  Eigen::Map<Eigen::MatrixXd> W(w.elem.data(), n, n);
  formElementMatrix(*ne.element, c1, c2, c3, kind, W);
  const double wmax = W.cwiseAbs().maxCoeff();
  w.kc = 0;
  if (wmax == 0.0) {
    w.form = BlockWork::Form::Zero;
    return;
  }
  int kc = 0;
  // A subspace pays only with fewer columns than the block has equations (rigid rails: 6).
  const int neqs = static_cast<int>(ne.activeGroups().size());
  for (int cand = 0; useSubspaces_ && ne.element->tangentSubspace(w.basis.topLeftCorner(n, n), kc, cand); ++cand) {
    if (kc <= 0 || kc >= neqs) continue;
    const auto Q = w.basis.topLeftCorner(n, kc);
    auto L = w.left.topLeftCorner(n, kc);
    auto E = w.right.topLeftCorner(n, n);
    L.noalias() = W * Q;
    E = W;
    E.noalias() -= L * Q.transpose();
    if (E.cwiseAbs().maxCoeff() <= kSubspaceTolerance * wmax) {
      w.form = BlockWork::Form::Rows;  // (L, Q)
      w.kc = kc;
      return;
    }
    auto Rt = w.left.topLeftCorner(n, kc);  // (Qᵀ W)ᵀ = Wᵀ Q
    Rt.noalias() = W.transpose() * Q;
    E = W;
    E.noalias() -= Q * Rt.transpose();
    if (E.cwiseAbs().maxCoeff() <= kSubspaceTolerance * wmax) {
      // U carries the block's scale, as in the rows form (W Q, Q) and the shift block
      // (−δ I, I): the capacitance matrix's rows and columns then have like scales. With
      // (Q, Wᵀ Q) the coupling of a contact block with the static stage's shift differed by
      // |W|² between the two off-diagonal blocks, its LU's rcond fell to 1e-18 and every
      // formation took the full path (the wheelset's static stage, 30 full factorisations).
      auto Qs = w.basis.topLeftCorner(n, kc);
      Qs *= wmax;
      Rt /= wmax;
      w.form = BlockWork::Form::Columns;  // (|W| Q, Wᵀ Q / |W|)
      w.kc = kc;
      return;
    }
  }
  w.form = BlockWork::Form::Whole;
}

// The shift −δ Σ e eᵀ over the always-active equations: by element (already in, with the
// hierarchy) or as one block after all, U = −δ I, V = I.
void LowRankSystem::appendShiftBlock(bool shiftByElement) {
  if (shiftByElement) {
    for (int a : shiftPos_) shiftSeen_[a] = 0;
  } else if (shift_ != 0.0) {
    // −δ Σ e eᵀ over the shifted equations: one block, U = −δ I, V = I.
    for (int eq : alwaysActive_) shiftPos_.push_back(pos_[eq]);
    const int ns = static_cast<int>(shiftPos_.size());
    FactorBlock& blk = factors_.add(ns, ns, true);
    std::copy(shiftPos_.begin(), shiftPos_.end(), factors_.positions(blk));
    factors_.U(blk).setIdentity();
    factors_.U(blk) *= -shift_;
    factors_.V(blk).setIdentity();
  }
}

// The capacitance solve's hierarchy (§5f): its separators' columns are needed with J's. False
// when beyond kMaxEquations the matrix would not split and is too large for one dense LU.
bool LowRankSystem::planCapacitance() {
  const bool split = split_ && hierarchical_ && factors_.columns() > kLeafOrder && factor_.solver().requiresSymmetric();
  tree_.plan(J_, jGeneration_, split);
  return !(m_ > kMaxEquations && tree_.oneLeaf() && factors_.columns() > kMaxUnsplitOrder);
}

// The capacitance matrix factorised as planned; a split whose pieces did not factorise (an
// ill-conditioned separator block or half) falls back to the whole matrix by one LU, as
// without the split.
bool LowRankSystem::factorPlanned() {
  if (factors_.columns() > 0 && !tree_.factor(G_, m_)) {
    if (tree_.oneLeaf()) return false;
    tree_.plan(J_, jGeneration_, false);
    if (gBounds_.size() > 2) {  // one leaf reads all of G
      gBounds_.assign({0, m_});
      gatherBlocks();
    }
    if (!tree_.factor(G_, m_)) return false;
  }
  tree_.planProduct();
  const int leaves = tree_.leaves();
  stats_.capacitanceLeaves = leaves;
  stats_.separatorEquations = static_cast<int>(tree_.separatorEquations().size());
  if (leaves > 1) ++stats_.hierarchicalFormations;
  return true;
}

void LowRankSystem::gatherActiveSet() {
  // G(a, b) depends only on J's equations at a and b (their columns stay the same: same
  // factorisation, never evicted while in J), so only the changed positions' rows and columns
  // are gathered again; all of G after the columns were cleared or a formation gave up.
  // Under a split whose leaves hold one range of positions each, the leaves read G only in
  // their diagonal blocks (CapacitanceTree::leafRanges): 1/leaves of G, and of each changed
  // position's row and column (eight cars: 5 % of the run was this gather, whole). Otherwise
  // one range, all of G.
  if (tree_.leafRanges(m_)) tree_.leafBounds(newBounds_);
  else newBounds_.assign({0, m_});
  if (!(gValid_ && newBounds_ == gBounds_)) {
    gBounds_.swap(newBounds_);
    gatherBlocks();
  } else {
    auto G = G_.topLeftCorner(m_, m_);
    for (int a : changed_) {
      int r = 0;  // its range (there is one: every position is in one)
      while (a < gBounds_[r] || a >= gBounds_[r + 1]) r += 2;
      const int eq = J_[a], slot = columns_.slotOf(eq);
      for (int b = gBounds_[r]; b < gBounds_[r + 1]; ++b) {
        G(b, a) = columns_.at(J_[b], slot);
        G(a, b) = columns_.at(eq, columns_.slotOf(J_[b]));
      }
    }
  }
  // The separators' rows and columns of X = A_lin⁻¹ at J and at themselves (§5f), kept the same
  // way while the separators stay: each entry is a cache miss in Z, too many to read per formation.
  const std::vector<int>& sepEqs_ = tree_.separatorEquations();
  const int ns = static_cast<int>(sepEqs_.size());
  if (ns > 0) {
    auto JS = tree_.xJS().topLeftCorner(m_, ns);
    auto SJ = tree_.xSJ().topLeftCorner(ns, m_);
    if (!gValid_ || sepEqs_ != gatheredSeps_) {
      auto SS = tree_.xSS().topLeftCorner(ns, ns);
      for (int i = 0; i < ns; ++i) {
        const int slot = columns_.slotOf(sepEqs_[i]);
        for (int a = 0; a < m_; ++a) JS(a, i) = columns_.at(J_[a], slot);
        for (int j = 0; j < ns; ++j) SS(j, i) = columns_.at(sepEqs_[j], slot);
      }
      for (int a = 0; a < m_; ++a) {
        const int slot = columns_.slotOf(J_[a]);
        for (int i = 0; i < ns; ++i) SJ(i, a) = columns_.at(sepEqs_[i], slot);
      }
      gatheredSeps_ = sepEqs_;
    } else {
      for (int a : changed_) {
        const int eq = J_[a], slot = columns_.slotOf(eq);
        for (int i = 0; i < ns; ++i) {
          JS(a, i) = columns_.at(eq, columns_.slotOf(sepEqs_[i]));
          SJ(i, a) = columns_.at(sepEqs_[i], slot);
        }
      }
    }
  } else {
    gatheredSeps_.clear();  // not followed through this J: gathered whole when next needed
  }
  gValid_ = true;
}

void LowRankSystem::gatherBlocks() {
  auto G = G_.topLeftCorner(m_, m_);
  for (std::size_t r = 0; r < gBounds_.size(); r += 2)
    for (int b = gBounds_[r]; b < gBounds_[r + 1]; ++b) {
      const int slot = columns_.slotOf(J_[b]);
      for (int a = gBounds_[r]; a < gBounds_[r + 1]; ++a) G(a, b) = columns_.at(J_[a], slot);
    }
}

void LowRankSystem::appendFactors(const NonlinearElement& ne, const Eigen::Ref<const Eigen::MatrixXd>& L,
                                 const Eigen::Ref<const Eigen::MatrixXd>& R) {
  // Row g of U_b (V_b): Σ over the terms of the g-th equation of c · L (R) at the term's DOF.
  const std::vector<Term>& terms = ne.active();
  const auto& groups = ne.activeGroups();
  const int nS = static_cast<int>(groups.size());
  FactorBlock& blk = factors_.add(nS, static_cast<int>(L.cols()), false);
  auto U = factors_.U(blk);
  auto V = factors_.V(blk);
  U.setZero();
  V.setZero();
  for (int g = 0; g < nS; ++g) {
    factors_.positions(blk)[g] = pos_[terms[groups[g].front()].eq];
    for (int i : groups[g]) {
      U.row(g) += terms[i].c * L.row(terms[i].local);
      V.row(g) += terms[i].c * R.row(terms[i].local);
    }
  }
}

void LowRankSystem::appendShift(const NonlinearElement& ne) {
  // −δ on the element's always-active equations not shifted yet in this formation: U = −δ I,
  // V = I on those positions.
  int ns = 0;
  for (int eq : ne.common) {
    const int a = pos_[eq];
    if (a >= 0 && !shiftSeen_[a]) ++ns;
  }
  if (ns == 0) return;
  FactorBlock& blk = factors_.add(ns, ns, true);
  int g = 0;
  for (int eq : ne.common) {
    const int a = pos_[eq];
    if (a < 0 || shiftSeen_[a]) continue;
    shiftSeen_[a] = 1;
    shiftPos_.push_back(a);
    factors_.positions(blk)[g++] = a;
  }
  factors_.U(blk).setIdentity();
  factors_.U(blk) *= -shift_;
  factors_.V(blk).setIdentity();
}

void LowRankSystem::appendWhole(const NonlinearElement& ne, const Eigen::Ref<const Eigen::MatrixXd>& W) {
  // The block in J's coordinates, U_b(ga, gb) = Σ a.c b.c W(a.local, b.local) over the terms
  // of equations ga and gb; V_b = I.
  const std::vector<Term>& terms = ne.active();
  const auto& groups = ne.activeGroups();
  const int nS = static_cast<int>(groups.size());
  FactorBlock& blk = factors_.add(nS, nS, true);
  auto U = factors_.U(blk);
  U.setZero();
  factors_.V(blk).setIdentity();
  for (int ga = 0; ga < nS; ++ga) {
    factors_.positions(blk)[ga] = pos_[terms[groups[ga].front()].eq];
    for (int gb = 0; gb < nS; ++gb)
      for (int ia : groups[ga])
        for (int ib : groups[gb])
          U(ga, gb) += terms[ia].c * terms[ib].c * W(terms[ia].local, terms[ib].local);
  }
}

}  // namespace wrisees
