// Sparse assembly with a pattern computed once per analysis: every element, nodal mass
// and penalty row gets a scatter list into the CSC value array, refilled each iteration.
#pragma once
#include <Eigen/Sparse>
#include <vector>

#include "wrisees/DofMap.h"
#include "wrisees/Element.h"

namespace wrisees {

class Domain;
class Element;
class Node;

enum class TangentKind { Current, Initial };

/// Which elements an assembler covers: all, or only those with constant K, C, M (the linear
/// part that the low-rank solve factorises once, docs/fe-core.md §5b).
enum class AssemblyPart { All, LinearOnly };

/// W = c1*K + c2*C + c3*M of one element (its active segment), as every assembly forms it.
void formElementMatrix(Element& e, double c1, double c2, double c3, TangentKind kind,
                       Eigen::Map<Eigen::MatrixXd>& W);

class Assembler {
 public:
  void build(Domain& d, const DofMap& map, AssemblyPart part = AssemblyPart::All);

  /// A = c1*K + c2*C + c3*M over the free equations.
  void assembleMatrix(double c1, double c2, double c3, TangentKind kind);
  /// K only (c1 = 1) or M only, used by eigen.
  void assembleMass();
  /// R = P - F_int (static) or P - F_int - C*V - M*A (dynamic).
  void assembleResidual(Eigen::VectorXd& R, bool dynamic, const Eigen::VectorXd& U);
  /// P: the nodal loads alone, scattered to the equations.
  void assembleLoads(Eigen::VectorXd& P);

  Eigen::SparseMatrix<double>& matrix() { return A_; }
  const Eigen::SparseMatrix<double>& matrix() const { return A_; }
  /// True if the matrix values are symmetric to round-off.
  bool isSymmetric() const;
  /// True if the matrix values are bitwise symmetric: A x may then be formed as Aᵀ x, whose
  /// row-wise (gather) product is faster than the column-wise scatter of the stored CSC.
  bool isExactlySymmetric() const;
  /// True if every element has constant K, C, M (no penalty state either); fixed at build.
  bool allLinear() const { return allLinear_; }
  int largestElementSize() const { return maxSize_; }

  /// One term of an element DOF in the equations: R[eq] gets c * f[local].
  struct VecScatter {
    int eq;
    int local;
    double c;
  };
  /// The terms of segment seg of the k-th element in domain order (the residual scatter; the
  /// low-rank solve assembles its blocks from the same lists), valid until the next build.
  const std::vector<VecScatter>& segmentTerms(std::size_t k, int seg) const {
    return items_[elementItems_[k].first + seg].vec;
  }
  int segmentSize(std::size_t k, int seg) const { return items_[elementItems_[k].first + seg].size; }

 private:
  struct MatScatter {
    int value;
    int local;
    double c;
  };
  struct Item {
    Element* element = nullptr;
    Node* node = nullptr;
    int size = 0;  ///< DOFs of the element segment
    std::vector<MatScatter> mat;
    std::vector<VecScatter> vec;
  };
  void buildItem(Item& it, const std::vector<int>& flatDofs, const DofMap& map,
                 std::vector<std::vector<int>>* columns);

  const DofMap* map_ = nullptr;
  std::vector<Item> items_;          ///< element segments first, then nodes
  struct ElementItems {
    Element* element;
    int first;  ///< index of segment 0's item
  };
  std::vector<ElementItems> elementItems_;
  std::size_t firstNodeItem_ = 0;
  Item& activeItem(const ElementItems& e) { return items_[e.first + e.element->activeSegment()]; }
  std::vector<MatScatter> penaltyMat_;
  Eigen::SparseMatrix<double> A_;
  std::vector<int> transposeIndex_;
  Eigen::MatrixXd work_;
  Eigen::VectorXd workV_;
  int maxSize_ = 0;
  bool allLinear_ = true;
  bool computeAllLinear() const;
};

}  // namespace wrisees
