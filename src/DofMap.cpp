#include "wrisees/DofMap.h"

#include <algorithm>
#include <deque>
#include <set>
#include <string>

#include "wrisees/Domain.h"
#include "wrisees/Error.h"
#include "wrisees/WorkerPool.h"

namespace wrisees {

namespace {

std::string dofName(int node, int dof) {
  return "node " + std::to_string(node) + " dof " + std::to_string(dof + 1);
}

const char* mpName(const MPConstraint& mp) {
  switch (mp.kind) {
    case MPConstraint::Kind::RigidBeam: return "rigidLink beam";
    case MPConstraint::Kind::RigidBar: return "rigidLink bar";
    case MPConstraint::Kind::RigidDiaphragm: return "rigidDiaphragm";
    default: return "equalDOF";
  }
}

/// Reverse Cuthill-McKee order of the node graph (indices into the node list).
std::vector<int> rcmOrder(const std::vector<std::vector<int>>& adj) {
  const int n = static_cast<int>(adj.size());
  std::vector<int> order;
  order.reserve(n);
  std::vector<char> seen(n, 0);
  std::vector<int> byDegree(n);
  for (int i = 0; i < n; ++i) byDegree[i] = i;
  std::stable_sort(byDegree.begin(), byDegree.end(),
                   [&](int a, int b) { return adj[a].size() < adj[b].size(); });
  for (int start : byDegree) {
    if (seen[start]) continue;
    std::deque<int> q{start};
    seen[start] = 1;
    while (!q.empty()) {
      int v = q.front();
      q.pop_front();
      order.push_back(v);
      std::vector<int> nb;
      for (int w : adj[v])
        if (!seen[w]) nb.push_back(w);
      std::sort(nb.begin(), nb.end(),
                [&](int a, int b) { return adj[a].size() < adj[b].size(); });
      for (int w : nb) {
        seen[w] = 1;
        q.push_back(w);
      }
    }
  }
  std::reverse(order.begin(), order.end());
  return order;
}

}  // namespace

int DofMap::nodeBase(int nodeTag) const {
  auto it = nodeBase_.find(nodeTag);
  return it == nodeBase_.end() ? -1 : it->second;
}

void DofMap::build(Domain& d, const HandlerOptions& h, NumbererType numberer) {
  nodeList_.clear();
  nodeBase_.clear();
  nodeFlat_.clear();
  int nflat = 0;
  for (auto& [tag, n] : d.nodes()) {
    nodeBase_[tag] = nflat;
    nodeFlat_.push_back(nflat);
    nodeList_.push_back(n.get());
    nflat += n->ndf();
  }
  std::vector<int> flatNode(nflat), flatDof(nflat);
  for (Node* n : nodeList_)
    for (int k = 0; k < n->ndf(); ++k) {
      flatNode[nodeBase_[n->tag()] + k] = n->tag();
      flatDof[nodeBase_[n->tag()] + k] = k;
    }

  // Classify every node DOF: free, prescribed (SP) or constrained (MP row).
  std::vector<int> spOf(nflat, -1);   // SP tag
  std::vector<int> mpOf(nflat, -1), mpRow(nflat, -1);
  for (auto& [tag, sp] : d.sps()) {
    int base = nodeBase(sp.node);
    if (base < 0) throw InputError("sp/fix: node " + std::to_string(sp.node) + " does not exist");
    const Node& n = *d.node(sp.node);
    if (sp.dof < 0 || sp.dof >= n.ndf())
      throw InputError("sp/fix: " + dofName(sp.node, sp.dof) + " is beyond the node's " +
                       std::to_string(n.ndf()) + " DOFs");
    int f = base + sp.dof;
    if (spOf[f] >= 0)
      throw InputError(dofName(sp.node, sp.dof) +
                       " has more than one sp/fix constraint; keep only one");
    spOf[f] = tag;
  }
  for (auto& [tag, mp] : d.mps()) {
    int cb = nodeBase(mp.constrained), rb = nodeBase(mp.retained);
    if (cb < 0 || rb < 0)
      throw InputError(std::string(mpName(mp)) + ": node " +
                       std::to_string(cb < 0 ? mp.constrained : mp.retained) + " does not exist");
    for (std::size_t i = 0; i < mp.cDofs.size(); ++i) {
      int f = cb + mp.cDofs[i];
      if (mpOf[f] >= 0)
        throw InputError(dofName(mp.constrained, mp.cDofs[i]) +
                         " is constrained by more than one equalDOF/rigidLink");
      mpOf[f] = tag;
      mpRow[f] = static_cast<int>(i);
    }
  }

  const bool penalty = h.type == HandlerType::Penalty;
  std::vector<char> isFree(nflat, 1);
  if (!penalty) {
    for (int f = 0; f < nflat; ++f) {
      if (spOf[f] >= 0 && mpOf[f] >= 0)
        throw InputError(dofName(flatNode[f], flatDof[f]) + " is both fixed (fix/sp) and "
                         "constrained by " + mpName(d.mps().at(mpOf[f])) +
                         "; constrain the retained node instead");
      if (spOf[f] >= 0 || mpOf[f] >= 0) isFree[f] = 0;
    }
    if (h.type == HandlerType::Plain) {
      for (auto& [tag, sp] : d.sps())
        if (sp.value != 0.0)
          throw InputError("constraints Plain: sp on " + dofName(sp.node, sp.dof) +
                           " has a non-zero value, which Plain cannot impose (OpenSees would "
                           "silently use zero); use constraints Transformation or Penalty");
      for (auto& [tag, mp] : d.mps())
        if (!mp.isIdentity())
          throw InputError(std::string("constraints Plain cannot enforce ") + mpName(mp) +
                           " on node " + std::to_string(mp.constrained) +
                           " (not an identity constraint; OpenSees would ignore it); use "
                           "constraints Transformation or Penalty");
    }
  }

  // Number the free DOFs node by node.
  std::vector<int> nodeOrder(nodeList_.size());
  for (std::size_t i = 0; i < nodeOrder.size(); ++i) nodeOrder[i] = static_cast<int>(i);
  if (numberer == NumbererType::RCM) {
    std::unordered_map<int, int> index;
    for (std::size_t i = 0; i < nodeList_.size(); ++i) index[nodeList_[i]->tag()] = static_cast<int>(i);
    std::vector<std::set<int>> adjSet(nodeList_.size());
    for (auto& [tag, e] : d.elements()) {
      const auto& nt = e->nodeTags();
      for (int seg = 0; seg < e->numSegments(); ++seg) {
        const std::vector<int> sn = e->segmentNodes(seg);
        for (int a : sn)
          for (int b : sn)
            if (a != b) adjSet[index[nt[a]]].insert(index[nt[b]]);
      }
    }
    for (auto& [tag, mp] : d.mps()) {
      adjSet[index[mp.constrained]].insert(index[mp.retained]);
      adjSet[index[mp.retained]].insert(index[mp.constrained]);
    }
    std::vector<std::vector<int>> adj(adjSet.size());
    for (std::size_t i = 0; i < adj.size(); ++i) adj[i].assign(adjSet[i].begin(), adjSet[i].end());
    nodeOrder = rcmOrder(adj);
  }
  std::vector<int> eqOfFlat(nflat, -1);
  eqOwner_.clear();
  eqOwnerNode_.clear();
  neq_ = 0;
  for (int ni : nodeOrder) {
    Node* n = nodeList_[ni];
    int base = nodeBase_[n->tag()];
    for (int k = 0; k < n->ndf(); ++k)
      if (isFree[base + k]) {
        eqOfFlat[base + k] = neq_++;
        eqOwner_.emplace_back(n->tag(), k);
        eqOwnerNode_.push_back(n);
      }
  }

  // Prescribed-value slots (Transformation) and penalty rows (Penalty).
  slotSP_.clear();
  slotPtrVersion_ = -1;  // the slots change with the handler too, not only with the domain
  penalty_.clear();
  std::vector<int> slotOfFlat(nflat, -1);
  for (int f = 0; f < nflat; ++f)
    if (spOf[f] >= 0 && (penalty || h.type == HandlerType::Transformation)) {
      slotOfFlat[f] = static_cast<int>(slotSP_.size());
      slotSP_.push_back(spOf[f]);
    }
  g_.assign(slotSP_.size(), 0.0);

  // Resolve the terms of every DOF (recursively through chains of MPs).
  std::vector<std::vector<DofTerm>> terms(nflat);
  std::vector<char> state(nflat, 0);
  auto resolve = [&](auto&& self, int f) -> void {
    if (state[f] == 2) return;
    if (state[f] == 1)
      throw InputError("equalDOF/rigidLink constraints form a cycle at " +
                       dofName(flatNode[f], flatDof[f]));
    state[f] = 1;
    std::vector<DofTerm>& t = terms[f];
    if (eqOfFlat[f] >= 0) {
      t.push_back({eqOfFlat[f], 1.0});
    } else if (spOf[f] >= 0) {
      if (slotOfFlat[f] >= 0) t.push_back({-1 - slotOfFlat[f], 1.0});
    } else if (mpOf[f] >= 0) {
      const MPConstraint& mp = d.mps().at(mpOf[f]);
      int rb = nodeBase(mp.retained);
      for (std::size_t j = 0; j < mp.rDofs.size(); ++j) {
        double c = mp.C(mpRow[f], j);
        if (c == 0.0) continue;
        int rf = rb + mp.rDofs[j];
        self(self, rf);
        for (const DofTerm& rt : terms[rf]) {
          auto it = std::find_if(t.begin(), t.end(), [&](const DofTerm& x) { return x.eq == rt.eq; });
          if (it == t.end()) t.push_back({rt.eq, c * rt.c});
          else it->c += c * rt.c;
        }
      }
    }
    state[f] = 2;
  };
  for (int f = 0; f < nflat; ++f) resolve(resolve, f);

  termStart_.assign(nflat + 1, 0);
  terms_.clear();
  for (int f = 0; f < nflat; ++f) {
    termStart_[f] = static_cast<int>(terms_.size());
    terms_.insert(terms_.end(), terms[f].begin(), terms[f].end());
  }
  termStart_[nflat] = static_cast<int>(terms_.size());

  if (penalty) {
    for (int f = 0; f < nflat; ++f)
      if (spOf[f] >= 0) penalty_.push_back({{{eqOfFlat[f], 1.0}}, h.alphaSP, slotOfFlat[f]});
    for (auto& [tag, mp] : d.mps()) {
      int cb = nodeBase(mp.constrained), rb = nodeBase(mp.retained);
      for (std::size_t i = 0; i < mp.cDofs.size(); ++i) {
        PenaltyRow row{{{eqOfFlat[cb + mp.cDofs[i]], 1.0}}, h.alphaMP, -1};
        for (std::size_t j = 0; j < mp.rDofs.size(); ++j)
          if (mp.C(i, j) != 0.0) row.r.push_back({eqOfFlat[rb + mp.rDofs[j]], -mp.C(i, j)});
        penalty_.push_back(std::move(row));
      }
    }
  }
  refreshPrescribed(d);
}

bool DofMap::refreshPrescribed(const Domain& d) {
  if (slotPtrVersion_ != d.version() || slotPtr_.size() != slotSP_.size()) {
    slotPtr_.clear();
    for (int tag : slotSP_) slotPtr_.push_back(&d.sps().at(tag));
    slotPtrVersion_ = d.version();
  }
  bool changed = false;
  for (std::size_t s = 0; s < slotSP_.size(); ++s) {
    const double v = slotPtr_[s]->currentValue;
    changed = changed || v != g_[s];
    g_[s] = v;
  }
  return changed;
}

template <class PerNode>
void DofMap::forNodeRanges(PerNode& perNode) const {
  // A model's ~2 000 nodes (each behind six pointers) on the worker team (docs/fe-core.md §5g):
  // every node is written by one call, so the values are the one-thread pass's.
  const int nn = static_cast<int>(nodeList_.size());
  WorkerPool& pool = WorkerPool::shared();
  const int parts = nn >= kSharedNodes ? pool.threads() : 1;
  auto part = [&](int p, int) {
    const int first = static_cast<int>(static_cast<long>(nn) * p / parts);
    const int last = static_cast<int>(static_cast<long>(nn) * (p + 1) / parts);
    int f = first < nn ? nodeFlat_[first] : 0;
    for (int i = first; i < last; ++i) perNode(*nodeList_[i], f);
  };
  pool.forEach(parts, part);
}

void DofMap::setNodeTrial(const Eigen::VectorXd& U, const Eigen::VectorXd* V,
                          const Eigen::VectorXd* A) const {
  auto perNode = [&](Node& n, int& f) {
    for (int k = 0; k < n.ndf(); ++k, ++f) {
      double u, v, a;
      dofValues(f, U, V, A, NoExtra{}, 0.0, 0.0, u, v, a);
      n.trialDisp[k] = u;
      if (V) n.trialVel[k] = v;
      if (A) n.trialAccel[k] = a;
    }
  };
  forNodeRanges(perNode);
}

void DofMap::setNodeTrialAndCommit(const Eigen::VectorXd& U, const Eigen::VectorXd* V,
                                   const Eigen::VectorXd* A) const {
  auto perNode = [&](Node& n, int& f) {
    for (int k = 0; k < n.ndf(); ++k, ++f) {
      double u, v, a;
      dofValues(f, U, V, A, NoExtra{}, 0.0, 0.0, u, v, a);
      n.trialDisp[k] = n.commitDisp[k] = u;
      n.commitVel[k] = V ? (n.trialVel[k] = v) : n.trialVel[k];
      n.commitAccel[k] = A ? (n.trialAccel[k] = a) : n.trialAccel[k];
    }
  };
  forNodeRanges(perNode);
}

void DofMap::gatherCommitted(Eigen::VectorXd& U, Eigen::VectorXd& V, Eigen::VectorXd& A) const {
  U.setZero(neq_);
  V.setZero(neq_);
  A.setZero(neq_);
  for (int eq = 0; eq < neq_; ++eq) {
    const Node* n = eqOwnerNode_[eq];
    int dof = eqOwner_[eq].second;
    U[eq] = n->commitDisp[dof];
    V[eq] = n->commitVel[dof];
    A[eq] = n->commitAccel[dof];
  }
}

void DofMap::expandToNode(const Eigen::VectorXd& x, const Node& n, Eigen::VectorXd& out) const {
  out.setZero(n.ndf());
  int base = nodeBase(n.tag());
  for (int k = 0; k < n.ndf(); ++k)
    for (const DofTerm* t = termsBegin(base + k); t != termsEnd(base + k); ++t)
      if (t->eq >= 0) out[k] += t->c * x[t->eq];
}

}  // namespace wrisees
