#include "wrisees/Assembler.h"

#include <algorithm>

#include "wrisees/Domain.h"
#include "wrisees/Error.h"

namespace wrisees {

namespace {

int findValueIndex(const Eigen::SparseMatrix<double>& A, int row, int col) {
  const int* inner = A.innerIndexPtr();
  const int* begin = inner + A.outerIndexPtr()[col];
  const int* end = inner + A.outerIndexPtr()[col + 1];
  const int* it = std::lower_bound(begin, end, row);
  if (it == end || *it != row) throw NumericalError("assembler: entry outside the sparse pattern");
  return static_cast<int>(it - inner);
}

}  // namespace

void Assembler::buildItem(Item& it, const std::vector<int>& flat, const DofMap& map,
                          std::vector<std::vector<int>>* columns) {
  const int n = static_cast<int>(flat.size());
  if (columns == nullptr) {
    // One term per DOF is the usual case (more only under an MP constraint): sized once, not
    // grown entry by entry (eight cars' set-up and one step: 3.1 -> 2.9 s).
    it.vec.reserve(n);
    it.mat.reserve(static_cast<std::size_t>(n) * n);
  }
  for (int i = 0; i < n; ++i)
    for (const DofTerm* ti = map.termsBegin(flat[i]); ti != map.termsEnd(flat[i]); ++ti) {
      if (ti->eq < 0) continue;
      if (columns == nullptr) it.vec.push_back({ti->eq, i, ti->c});
      bool wantMat = it.element != nullptr || (it.node && it.node->hasMass());
      if (!wantMat) continue;
      for (int j = 0; j < n; ++j)
        for (const DofTerm* tj = map.termsBegin(flat[j]); tj != map.termsEnd(flat[j]); ++tj) {
          if (tj->eq < 0) continue;
          if (columns) (*columns)[tj->eq].push_back(ti->eq);
          else it.mat.push_back({findValueIndex(A_, ti->eq, tj->eq), j * n + i, ti->c * tj->c});
        }
    }
}

void formElementMatrix(Element& e, double c1, double c2, double c3, TangentKind kind,
                       Eigen::Map<Eigen::MatrixXd>& W) {
  W = c1 * (kind == TangentKind::Initial ? e.initialTangent() : e.tangent());
  if (c2 != 0.0 && e.dampingIsNonzero()) W += c2 * e.damping();
  if (c3 != 0.0 && e.hasMass()) W += c3 * e.mass();
}

void Assembler::build(Domain& d, const DofMap& map, AssemblyPart part) {
  map_ = &map;
  items_.clear();
  penaltyMat_.clear();
  const int neq = map.numEquations();
  maxSize_ = 0;
  std::vector<std::vector<int>> flats;
  elementItems_.clear();
  for (auto& [tag, e] : d.elements()) {
    if (part == AssemblyPart::LinearOnly && !e->isLinear()) continue;
    elementItems_.push_back({e.get(), static_cast<int>(items_.size())});
    for (int seg = 0; seg < e->numSegments(); ++seg) {
      Item it;
      it.element = e.get();
      std::vector<int> flat;
      for (int idx : e->segmentNodes(seg)) {
        Node* n = e->nodes()[idx];
        for (int k = 0; k < n->ndf(); ++k) flat.push_back(map.nodeBase(n->tag()) + k);
      }
      maxSize_ = std::max(maxSize_, static_cast<int>(flat.size()));
      it.size = static_cast<int>(flat.size());
      items_.push_back(std::move(it));
      flats.push_back(std::move(flat));
    }
  }
  firstNodeItem_ = items_.size();
  for (Node* n : map.nodes()) {
    Item it;
    it.node = n;
    std::vector<int> flat;
    for (int k = 0; k < n->ndf(); ++k) flat.push_back(map.nodeBase(n->tag()) + k);
    maxSize_ = std::max(maxSize_, static_cast<int>(flat.size()));
    items_.push_back(std::move(it));
    flats.push_back(std::move(flat));
  }

  // Pass 1: the pattern (always with the full diagonal).
  std::vector<std::vector<int>> columns(neq);
  for (int eq = 0; eq < neq; ++eq) columns[eq].push_back(eq);
  for (std::size_t k = 0; k < items_.size(); ++k) buildItem(items_[k], flats[k], map, &columns);
  for (const PenaltyRow& row : map.penaltyRows())
    for (const DofTerm& a : row.r)
      for (const DofTerm& b : row.r) columns[b.eq].push_back(a.eq);
  std::vector<int> outer(neq + 1, 0);
  std::vector<int> inner;
  for (int c = 0; c < neq; ++c) {
    auto& col = columns[c];
    std::sort(col.begin(), col.end());
    col.erase(std::unique(col.begin(), col.end()), col.end());
    outer[c + 1] = outer[c] + static_cast<int>(col.size());
    inner.insert(inner.end(), col.begin(), col.end());
    std::vector<int>().swap(col);
  }
  A_.resize(neq, neq);
  A_.resizeNonZeros(static_cast<Eigen::Index>(inner.size()));
  std::copy(outer.begin(), outer.end(), A_.outerIndexPtr());
  std::copy(inner.begin(), inner.end(), A_.innerIndexPtr());
  std::fill(A_.valuePtr(), A_.valuePtr() + inner.size(), 0.0);
  A_.makeCompressed();

  // Pass 2: scatter lists into the value array.
  for (std::size_t k = 0; k < items_.size(); ++k) buildItem(items_[k], flats[k], map, nullptr);
  for (const PenaltyRow& row : map.penaltyRows())
    for (const DofTerm& a : row.r)
      for (const DofTerm& b : row.r)
        penaltyMat_.push_back({findValueIndex(A_, a.eq, b.eq), 0, row.alpha * a.c * b.c});

  transposeIndex_.resize(inner.size());
  for (int c = 0; c < neq; ++c)
    for (int k = outer[c]; k < outer[c + 1]; ++k) transposeIndex_[k] = findValueIndex(A_, c, inner[k]);
  work_.resize(maxSize_ * maxSize_, 1);
  workV_.resize(maxSize_);
  allLinear_ = computeAllLinear();
}

void Assembler::assembleMatrix(double c1, double c2, double c3, TangentKind kind) {
  double* val = A_.valuePtr();
  std::fill(val, val + A_.nonZeros(), 0.0);
  for (const ElementItems& ei : elementItems_) {
    Item& it = activeItem(ei);
    const int n = it.size;
    Eigen::Map<Eigen::MatrixXd> W(work_.data(), n, n);
    formElementMatrix(*ei.element, c1, c2, c3, kind, W);
    const double* w = W.data();
    for (const MatScatter& s : it.mat) val[s.value] += s.c * w[s.local];
  }
  for (std::size_t k = firstNodeItem_; k < items_.size(); ++k) {
    Item& it = items_[k];
    if (it.mat.empty()) continue;
    const int n = it.node->ndf();
    Eigen::Map<Eigen::MatrixXd> W(work_.data(), n, n);
    W = (c3 + c2 * it.node->alphaM) * it.node->mass();
    const double* w = W.data();
    for (const MatScatter& s : it.mat) val[s.value] += s.c * w[s.local];
  }
  for (const MatScatter& s : penaltyMat_) val[s.value] += c1 * s.c;
}

void Assembler::assembleMass() {
  double* val = A_.valuePtr();
  std::fill(val, val + A_.nonZeros(), 0.0);
  for (const ElementItems& ei : elementItems_) {
    if (!ei.element->hasMass()) continue;
    const double* w = ei.element->mass().data();
    for (const MatScatter& s : activeItem(ei).mat) val[s.value] += s.c * w[s.local];
  }
  for (std::size_t k = firstNodeItem_; k < items_.size(); ++k) {
    Item& it = items_[k];
    if (it.mat.empty()) continue;
    const double* w = it.node->mass().data();
    for (const MatScatter& s : it.mat) val[s.value] += s.c * w[s.local];
  }
}

void Assembler::assembleResidual(Eigen::VectorXd& R, bool dynamic, const Eigen::VectorXd& U) {
  R.setZero(map_->numEquations());
  for (const ElementItems& ei : elementItems_) {
    VecRef f = dynamic ? ei.element->resistingForceIncInertia() : ei.element->resistingForce();
    for (const VecScatter& s : activeItem(ei).vec) R[s.eq] -= s.c * f[s.local];
  }
  for (std::size_t k = firstNodeItem_; k < items_.size(); ++k) {
    Item& it = items_[k];
    {
      Node* n = it.node;
      auto p = workV_.head(n->ndf());
      p = n->load;
      if (dynamic && n->hasMass()) {
        p.noalias() -= n->mass() * n->trialAccel;
        if (n->alphaM != 0.0) p.noalias() -= n->alphaM * (n->mass() * n->trialVel);
      }
      for (const VecScatter& s : it.vec) R[s.eq] += s.c * p[s.local];
    }
  }
  for (const PenaltyRow& row : map_->penaltyRows()) {
    double gap = row.spSlot >= 0 ? -map_->prescribed(row.spSlot) : 0.0;
    for (const DofTerm& t : row.r) gap += t.c * U[t.eq];
    for (const DofTerm& t : row.r) R[t.eq] -= row.alpha * t.c * gap;
  }
}

void Assembler::assembleLoads(Eigen::VectorXd& P) {
  P.setZero(map_->numEquations());
  for (std::size_t k = firstNodeItem_; k < items_.size(); ++k) {
    const Item& it = items_[k];
    const Node* n = it.node;
    if (n->load.isZero(0.0)) continue;
    for (const VecScatter& s : it.vec) P[s.eq] += s.c * n->load[s.local];
  }
}

bool Assembler::isSymmetric() const {
  const double* v = A_.valuePtr();
  double maxAbs = 0.0, maxDiff = 0.0;
  for (Eigen::Index k = 0; k < A_.nonZeros(); ++k) {
    maxAbs = std::max(maxAbs, std::abs(v[k]));
    maxDiff = std::max(maxDiff, std::abs(v[k] - v[transposeIndex_[k]]));
  }
  return maxDiff <= 1e-10 * maxAbs;
}

bool Assembler::isExactlySymmetric() const {
  const double* v = A_.valuePtr();
  for (Eigen::Index k = 0; k < A_.nonZeros(); ++k)
    if (v[k] != v[transposeIndex_[k]]) return false;
  return true;
}

bool Assembler::computeAllLinear() const {
  for (const ElementItems& ei : elementItems_)
    if (!ei.element->isLinear()) return false;
  return true;
}

}  // namespace wrisees
