// LowRankSystem, its set-up: the nonlinear elements' DOFs and the linear part's pattern, the
// linear factor A_lin and the cached columns Z = A_lin^-1 E (docs/fe-core.md §5b).
#include "wrisees/LowRankSystem.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <iterator>

#include "wrisees/DofMap.h"
#include "wrisees/Domain.h"
#include "wrisees/Element.h"
#include "wrisees/Node.h"

namespace wrisees {

void LowRankSystem::build(Domain& d, const DofMap& map, const Assembler& all, const std::string& solverName) {
  neq_ = map.numEquations();
  collectNonlinear(d, all);
  // More elements than one leaf holds at 9 columns each (the smallest block, the WRI CTS):
  // the capacitance matrix may be split (§5f).
  const bool manyElements = static_cast<int>(nonlinear_.size()) > kLeafOrder / 9;
  applicable_ = !nonlinear_.empty() && maxM_ > 0 && maxM_ <= (manyElements ? kMaxSplitEquations : kMaxEquations) &&
                2 * maxM_ <= neq_;
  factor_.clear();
  linValid_ = linFailed_ = false;
  stats_ = LowRankStats{};
  notApplicable_ = nonlinear_.empty() || maxM_ == 0 ? "no nonlinear element with active equations"
                   : 2 * maxM_ > neq_                  ? "more than half the equations nonlinear"
                   : manyElements                      ? "more active equations than the split takes (kMaxSplitEquations)"
                                                       : "more active equations than one dense block takes (kMaxEquations)";
  if (!applicable_) return;
  orderAlongGraph(d, map, manyElements);
  factor_.reset(solverName);
  sizeBuffers();
}

// The nonlinear elements, each with its segments' equation groups and the equations common to
// all its segments (always active); the linear ones listed for their updates.
void LowRankSystem::collectNonlinear(Domain& d, const Assembler& all) {
  inSupport_.assign(neq_, 0);
  pending_.discard();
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
}

// The linear part's pattern and, for the split (§5f), the graph the elements are ordered along.
void LowRankSystem::orderAlongGraph(Domain& d, const DofMap& map, bool manyElements) {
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
    // Positions along the bridge for the elements' order (docs/fe-core.md §5f, "Ordering and separators"): the
    // projection of each equation's node on the principal axis of the largest component's
    // nodes. Not the graph's levels: those fold back along every branch that leaves the bridge
    // on the far side of the level structure's root (the two rails of an approach are joined
    // only through the deck), which put a left wheel and the right wheel of its axle at the
    // two ends of the order there and doubled the separators.
    const int main = graph_.largestComponent();
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
    int count = 0;
    std::vector<Eigen::Vector3d> crd(neq_);
    for (int eq = 0; eq < neq_; ++eq) {
      crd[eq] = d.node(tags[eq])->crd();
      if (graph_.component(eq) != main) continue;
      mean += crd[eq];
      ++count;
    }
    if (count > 0) mean /= count;
    for (int eq = 0; eq < neq_; ++eq)
      if (graph_.component(eq) == main) scatter += (crd[eq] - mean) * (crd[eq] - mean).transpose();
    // The eigenvector of the largest eigenvalue (Eigen sorts them increasingly).
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(scatter);
    const Eigen::Vector3d axis = eig.eigenvectors().col(2);
    eqPosition_.resize(neq_);
    for (int eq = 0; eq < neq_; ++eq) eqPosition_[eq] = axis.dot(crd[eq] - mean);
  }
  order_.resize(nNonlinear);
  for (int i = 0; i < nNonlinear; ++i) order_[i] = i;
  orderKey_.assign(nNonlinear, 0.0);
}

// Every buffer of the formation and the capacitance solve, sized once for the largest active
// set, so that no step allocates.
void LowRankSystem::sizeBuffers() {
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
  auto sizeWork = [&](BlockWork& w, int n) {
    w.elem.resize(n * n, 1);
    w.basis.resize(n, n);
    w.left.resize(n, n);
    w.right.resize(n, n);
    w.ready = 0;
  };
  sizeWork(serialWork_, maxSize);
  blockWork_.resize(nonlinear_.size());
  for (std::size_t i = 0; i < nonlinear_.size(); ++i) sizeWork(blockWork_[i], nonlinear_[i].size);
  teamBlocks_.clear();
  teamBlocks_.reserve(nonlinear_.size());
  J_.assign(maxM_, -1);
  pos_.assign(neq_, -1);
  m_ = 0;
  B_.resize(maxM_, maxM_);
  G_.resize(maxM_, maxM_);
  yJ_.resize(maxM_);
  xJ_.resize(maxM_);
  w_.resize(maxM_);
  bx_.resize(maxM_);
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
  shiftSeen_.assign(maxM_, 0);
  factors_.reserve(2 * nonlinear_.size() + 1, posRoom, valRoom, std::max(maxGroups, maxK_), maxK_);
  oldJ_.assign(maxM_, -1);
  changed_.reserve(maxM_);
  gValid_ = false;
  lastXJ_.resize(maxM_);
  shiftPos_.reserve(alwaysActive_.size());
  work_.resize(neq_, maxM_);
  tree_.reserve(maxM_, maxK_, maxGroups, hierarchical_);
  gatheredSeps_.reserve(tree_.separatorCapacity());
  // (two bounds per leaf; a leaf holds at least one block, at most two per element)
  gBounds_.reserve(4 * (nonlinear_.size() + 1));
  newBounds_.reserve(4 * (nonlinear_.size() + 1));
  sizeColumnCache();
}

void LowRankSystem::invalidate() {
  linValid_ = linFailed_ = false;
  clearColumns();
}

void LowRankSystem::clearColumns() {
  // Pending increments are in terms of the columns: add them before the columns go.
  flushPending();
  lastM_ = 0;
  gValid_ = false;
  columns_.clear();
}

bool LowRankSystem::factorAny(const Eigen::SparseMatrix<double>& A) {
  const long before = factor_.conditionEstimates();
  const bool ok = factor_.factorize(A, linear_.isSymmetric());
  if (factor_.conditionEstimates() != before) stats_.linearCondition = factor_.condition();
  return ok;
}

bool LowRankSystem::factorLinear(double c1, double c2, double c3) {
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

void LowRankSystem::ensureColumns() {
  // J's columns and the separators' (§5f); a column a pending increment needs is added first.
  stats_.columnSolves += columns_.ensure(J_.data(), m_, tree_.separatorEquations(), factor_.solver(), work_, [this](int slot) {
    if (pending_.listed(slot)) pending_.flush();
  });
}

// The column cache Z = A_lin^-1 E and the pending corrections' slots.
void LowRankSystem::sizeColumnCache() {
  // Room for the active set and the previous one (the next rail nodes are a few columns each),
  // and for the separators.
  const int capacity = std::min(neq_, std::max(2 * maxM_ + tree_.separatorBudget(), 64));
  columns_.resize(neq_, capacity, maxM_ + static_cast<int>(tree_.separatorCapacity()));
  lastQ_.assign(maxM_, 0.0);
  lastSlot_.assign(maxM_, -1);
  lastM_ = 0;
  pending_.resize(neq_, capacity, maxM_, kColumnsPerSolve);
  combination_.resize(neq_);
}

}  // namespace wrisees
