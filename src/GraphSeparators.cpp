#include "wrisees/GraphSeparators.h"

#include <algorithm>
#include <climits>
#include <cstdlib>

namespace wrisees {

namespace {

// Breadth-first distances from root within its component (dist must be -1 there); the
// vertices reached, in order, are left in order.
void bfs(int root, const std::vector<int>& start, const std::vector<int>& nbr, std::vector<int>& dist,
         std::vector<int>& order) {
  order.clear();
  order.push_back(root);
  dist[root] = 0;
  for (std::size_t h = 0; h < order.size(); ++h) {
    const int v = order[h];
    for (int p = start[v]; p < start[v + 1]; ++p)
      if (dist[nbr[p]] < 0) {
        dist[nbr[p]] = dist[v] + 1;
        order.push_back(nbr[p]);
      }
  }
}

}  // namespace

void GraphSeparators::build(const Eigen::SparseMatrix<double>& A, const std::vector<int>& owner) {
  owner_ = owner;
  const int n = static_cast<int>(owner.size());
  int nv = 0;
  for (int v : owner) nv = std::max(nv, v + 1);
  // Equations by vertex.
  vStart_.assign(nv + 1, 0);
  for (int v : owner) ++vStart_[v + 1];
  for (int v = 0; v < nv; ++v) vStart_[v + 1] += vStart_[v];
  vEqs_.assign(n, 0);
  {
    std::vector<int> fill(vStart_.begin(), vStart_.end() - 1);
    for (int eq = 0; eq < n; ++eq) vEqs_[fill[owner[eq]]++] = eq;
  }
  // Vertex adjacency from A's pattern (both triangles), without self-loops and duplicates.
  std::vector<std::vector<int>> adj(nv);
  for (int j = 0; j < A.outerSize(); ++j)
    for (Eigen::SparseMatrix<double>::InnerIterator it(A, j); it; ++it) {
      const int u = owner[it.row()], w = owner[j];
      if (u != w) {
        adj[u].push_back(w);
        adj[w].push_back(u);
      }
    }
  start_.assign(nv + 1, 0);
  nbr_.clear();
  for (int v = 0; v < nv; ++v) {
    std::sort(adj[v].begin(), adj[v].end());
    adj[v].erase(std::unique(adj[v].begin(), adj[v].end()), adj[v].end());
    nbr_.insert(nbr_.end(), adj[v].begin(), adj[v].end());
    start_[v + 1] = static_cast<int>(nbr_.size());
  }
  // Components and pseudo-peripheral levels: restart from a least-connected vertex of the last
  // level while the depth grows, so that on a bridge the levels run along it.
  comp_.assign(nv, -1);
  level_.assign(nv, -1);
  std::vector<int> order, compSize;
  for (int seed = 0; seed < nv; ++seed) {
    if (comp_[seed] >= 0) continue;
    int root = seed;
    bfs(root, start_, nbr_, level_, order);
    int depth = level_[order.back()];
    for (int round = 0; round < 6; ++round) {
      const int last = level_[order.back()];
      int best = -1;
      for (int v : order)
        if (level_[v] == last && (best < 0 || start_[v + 1] - start_[v] < start_[best + 1] - start_[best])) best = v;
      for (int v : order) level_[v] = -1;
      bfs(best, start_, nbr_, level_, order);
      const int d = level_[order.back()];
      if (d <= depth) {
        for (int v : order) level_[v] = -1;
        bfs(root, start_, nbr_, level_, order);
        break;
      }
      root = best;
      depth = d;
    }
    const int c = static_cast<int>(compSize.size());
    for (int v : order) comp_[v] = c;
    compSize.push_back(static_cast<int>(order.size()));
  }
  largest_ = compSize.empty() ? -1 : static_cast<int>(std::max_element(compSize.begin(), compSize.end()) - compSize.begin());
  distA_.assign(nv, -1);
  mark_.assign(nv, 0);
  queue_.reserve(nv);
  front_.reserve(nv);
  reachB_.reserve(nv);
}

bool GraphSeparators::separate(const std::vector<int>& a, const std::vector<int>& b, int maxEqs, Separator& sep) {
  sep.valid = false;
  const int n = numEquations();
  // Distances from a's vertices, as far as the first level that reaches one of b's.
  std::vector<int>& reached = queue_;
  reached.clear();
  for (int eq : a) {
    const int v = owner_[eq];
    if (distA_[v] < 0) {
      distA_[v] = 0;
      reached.push_back(v);
    }
  }
  for (int eq : b) mark_[owner_[eq]] = 2;  // b's vertices
  bool shared = false;
  for (int v : reached) shared = shared || mark_[v] == 2;
  int dB = -1;
  for (std::size_t h = 0; h < reached.size() && !shared; ++h) {
    const int v = reached[h];
    if (dB >= 0 && distA_[v] >= dB) break;
    for (int p = start_[v]; p < start_[v + 1]; ++p) {
      const int w = nbr_[p];
      if (distA_[w] >= 0) continue;
      distA_[w] = distA_[v] + 1;
      reached.push_back(w);
      if (mark_[w] == 2 && dB < 0) dB = distA_[w];
    }
  }
  auto beyond = [&](int v, int t) { return distA_[v] < 0 || distA_[v] > t; };
  // R_t: what b's vertices reach through vertices beyond distance t (marked 3); the front:
  // the vertices at distance t next to R_t. Returns the front's equations.
  std::vector<int>& rt = reachB_;
  auto frontAt = [&](int t, std::vector<int>& front) {
    rt.clear();
    for (int eq : b) {
      const int v = owner_[eq];
      if (mark_[v] != 3) {
        mark_[v] = 3;
        rt.push_back(v);
      }
    }
    front.clear();
    int eqs = 0;
    for (std::size_t h = 0; h < rt.size(); ++h) {
      const int v = rt[h];
      for (int p = start_[v]; p < start_[v + 1]; ++p) {
        const int w = nbr_[p];
        if (mark_[w] == 3 || mark_[w] == 4) continue;
        if (beyond(w, t)) {
          mark_[w] = 3;
          rt.push_back(w);
        } else if (distA_[w] == t) {
          mark_[w] = 4;
          front.push_back(w);
          eqs += vStart_[w + 1] - vStart_[w];
        }
      }
    }
    return eqs;
  };
  auto clearMarks = [&]() {
    for (int v : rt) mark_[v] = 0;
    for (int v : front_) mark_[v] = 0;
    for (int eq : b) mark_[owner_[eq]] = 2;
  };
  bool ok = !shared && dB != 1 && dB != 0;
  int bestT = -1, bestEqs = INT_MAX;
  if (ok && dB > 1) {
    const int mid = dB / 2;
    for (int t = 1; t < dB; ++t) {
      const int eqs = frontAt(t, front_);
      clearMarks();
      if (eqs < bestEqs || (eqs == bestEqs && std::abs(t - mid) < std::abs(bestT - mid))) {
        bestEqs = eqs;
        bestT = t;
      }
    }
    ok = bestEqs <= maxEqs;
  }
  if (ok) {
    // a and b not connected (dB < 0): the front at an infinite distance is empty and b's side
    // is all b reaches (nothing there was reached from a).
    frontAt(dB > 1 ? bestT : INT_MAX, front_);
    sep.side.assign(n, 0);
    sep.eqs.clear();
    for (int v : rt)
      for (int q = vStart_[v]; q < vStart_[v + 1]; ++q) sep.side[vEqs_[q]] = 2;
    for (int v : front_)
      for (int q = vStart_[v]; q < vStart_[v + 1]; ++q) {
        sep.side[vEqs_[q]] = 1;
        sep.eqs.push_back(vEqs_[q]);
      }
    std::sort(sep.eqs.begin(), sep.eqs.end());
    sep.valid = true;
    clearMarks();
  }
  for (int v : reached) distA_[v] = -1;
  for (int eq : b) mark_[owner_[eq]] = 0;
  return ok;
}

bool GraphSeparators::stillSeparates(const Separator& sep, const std::vector<int>& a, const std::vector<int>& b) {
  if (!sep.valid) return false;
  for (int eq : a)
    if (sep.side[eq] != 0) return false;
  for (int eq : b)
    if (sep.side[eq] != 2) return false;
  return true;
}

}  // namespace wrisees
