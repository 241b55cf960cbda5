// Separators in the graph of the linear part of a model: sets of nodes whose removal cuts one
// group of active equations off from another, what the capacitance split needs (docs/fe-core.md §5f).
#pragma once
#include <Eigen/Sparse>
#include <vector>

namespace wrisees {

/// The graph of A + Aᵀ with the equations of one node as one vertex (a node's DOFs are cut or
/// kept together). With I a vertex separator between equation sets a and b — no entry of A
/// couples a's side to b's — X = A⁻¹ satisfies X[a, b] = X[a, I] X[I, I]⁻¹ X[I, b] exactly
/// (A symmetric positive definite), so X[a, b] has rank at most |I|.
class GraphSeparators {
 public:
  /// owner[eq]: a vertex number per equation (its node), any numbering 0 … V−1.
  void build(const Eigen::SparseMatrix<double>& A, const std::vector<int>& owner);
  int numEquations() const { return static_cast<int>(owner_.size()); }
  /// A position along the graph: the distance of eq's vertex from a pseudo-peripheral vertex of
  /// its component (George and Liu), and that component. On a bridge, distance along it — but it
  /// folds back along a branch beside the root (an approach's second rail), so the capacitance
  /// split orders its elements by position on the model's principal axis instead (§5f).
  int level(int eq) const { return level_[owner_[eq]]; }
  int component(int eq) const { return comp_[owner_[eq]]; }
  int largestComponent() const { return largest_; }

  struct Separator {
    std::vector<int> eqs;    ///< its equations
    std::vector<char> side;  ///< per equation: 0 a's side, 1 separator, 2 b's side
    bool valid = false;
  };
  /// A separator between the equation sets a and b, written into sep: a breadth-first front
  /// from a (the vertices at distance t from a's, kept only where they touch what b reaches
  /// without crossing the front), at the distance t with the fewest equations, the middle one
  /// among equally small fronts (so that it stays valid longest as the sets move). Empty when a
  /// and b are not connected. False when the sets share or touch a vertex (no front between
  /// them) or the smallest front has more than maxEqs equations. Work O(V + E) per distance.
  bool separate(const std::vector<int>& a, const std::vector<int>& b, int maxEqs, Separator& sep);
  /// True when sep still separates a from b (a on its first side, b on its other): O(|a| + |b|).
  static bool stillSeparates(const Separator& sep, const std::vector<int>& a, const std::vector<int>& b);

 private:
  std::vector<int> owner_, start_, nbr_, vStart_, vEqs_;  // graph on vertices; equations by vertex
  std::vector<int> comp_, level_;
  int largest_ = -1;
  // Scratch of separate().
  std::vector<int> distA_, mark_, queue_, front_, reachB_;
};

}  // namespace wrisees
