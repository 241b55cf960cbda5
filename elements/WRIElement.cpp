#include "WRIElement.h"

#include <string>

#include "wrisees/Domain.h"
#include "wrisees/Error.h"

namespace wrisees {

namespace {

std::vector<int> joinNodes(int wheel, const std::vector<int>& rails) {
  std::vector<int> v{wheel};
  v.insert(v.end(), rails.begin(), rails.end());
  return v;
}

}  // namespace

WRIElement::WRIElement(int tag, int wheelNode, std::vector<int> railNodes, WRIOptions opt)
    : Element(tag, joinNodes(wheelNode, railNodes)), contact_(tag, std::move(opt)) {}

void WRIElement::setUp(Domain& d) {
  domain_ = &d;
  for (Node* n : nodes_)
    if (n->ndf() != 6 || n->ndm() != 3)
      throw InputError("element WRI " + std::to_string(tag()) + ": node " + std::to_string(n->tag()) +
                       " needs ndm 3 and 6 DOFs");
  std::vector<Eigen::Vector3d> rails;
  std::vector<int> tags;
  for (std::size_t k = 1; k < nodes_.size(); ++k) {
    rails.push_back(nodes_[k]->crd());
    tags.push_back(nodes_[k]->tag());
  }
  contact_.setUp(nodes_[0]->crd(), rails, tags);
  update();
}

void WRIElement::update() {
  const int k = contact_.locate(domain_ ? domain_->time : 0.0, nodes_[0]->trialDisp[0]);
  active_ = {nodes_[0], nodes_[k + 1], nodes_[k + 2]};
  for (int a = 0; a < 3; ++a) {
    u_.segment<6>(6 * a) = active_[a]->trialDisp;
    v_.segment<6>(6 * a) = active_[a]->trialVel;
  }
  contact_.evaluate(u_, v_);
}

bool WRIElement::tangentSubspace(Eigen::Ref<Eigen::MatrixXd> Q, int& k, int candidate) const {
  Eigen::Matrix<double, 18, 12> basis;
  k = contact_.tangentSubspace(basis, candidate);
  if (k == 0) return false;
  Q.topLeftCorner(18, k) = basis.leftCols(k);
  return true;
}

void WRIElement::commit() {
  Element::commit();
  contact_.commit();
}

}  // namespace wrisees
