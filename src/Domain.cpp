#include "wrisees/Domain.h"

#include <algorithm>

#include <string>

#include "wrisees/Error.h"

namespace wrisees {

Node& Domain::addNode(std::unique_ptr<Node> n) {
  int tag = n->tag();
  if (nodes_.count(tag)) throw InputError("node with tag " + std::to_string(tag) + " already exists");
  Node& ref = *n;
  nodes_[tag] = std::move(n);
  touch();
  return ref;
}

Element& Domain::addElement(std::unique_ptr<Element> e) {
  int tag = e->tag();
  if (elements_.count(tag))
    throw InputError("element with tag " + std::to_string(tag) + " already exists");
  e->setDomain(*this);
  Element& ref = *e;
  elements_[tag] = std::move(e);
  touch();
  return ref;
}

bool Domain::hasFixedSP(int node, int dof) const {
  for (auto& [t, sp] : sps_)
    if (sp.node == node && sp.dof == dof && sp.pattern < 0) return true;
  return false;
}

int Domain::addSP(SPConstraint sp) {
  if (sp.pattern < 0 && hasFixedSP(sp.node, sp.dof)) return -1;
  sp.tag = nextSP_++;
  sp.currentValue = sp.pattern < 0 ? sp.value : 0.0;
  sps_[sp.tag] = sp;
  if (sp.pattern >= 0) patterns_.at(sp.pattern)->spTags.push_back(sp.tag);
  touch();
  return sp.tag;
}

int Domain::addMP(MPConstraint mp) {
  mp.tag = nextMP_++;
  mps_[mp.tag] = std::move(mp);
  touch();
  return mp.tag;
}

LoadPattern& Domain::addPattern(std::unique_ptr<LoadPattern> p) {
  int tag = p->tag();
  if (patterns_.count(tag))
    throw InputError("load pattern with tag " + std::to_string(tag) + " already exists");
  LoadPattern& ref = *p;
  patterns_[tag] = std::move(p);
  return ref;
}

int Domain::addRecorder(std::unique_ptr<Recorder> r) {
  r->tag = nextRecorder_++;
  recorders_.push_back(std::move(r));
  return recorders_.back()->tag;
}

Node* Domain::node(int tag) {
  auto it = nodes_.find(tag);
  return it == nodes_.end() ? nullptr : it->second.get();
}
Element* Domain::element(int tag) {
  auto it = elements_.find(tag);
  return it == elements_.end() ? nullptr : it->second.get();
}
LoadPattern* Domain::pattern(int tag) {
  auto it = patterns_.find(tag);
  return it == patterns_.end() ? nullptr : it->second.get();
}

void Domain::removeElement(int tag) {
  if (!elements_.erase(tag)) throw InputError("element " + std::to_string(tag) + " does not exist");
  touch();
}

void Domain::removeNode(int tag) {
  for (auto& [t, e] : elements_)
    for (int n : e->nodeTags())
      if (n == tag)
        throw InputError("node " + std::to_string(tag) + " is used by element " +
                         std::to_string(t) + "; remove the element first");
  if (!nodes_.erase(tag)) throw InputError("node " + std::to_string(tag) + " does not exist");
  for (auto it = sps_.begin(); it != sps_.end();)
    it = it->second.node == tag ? sps_.erase(it) : std::next(it);
  for (auto it = mps_.begin(); it != mps_.end();)
    it = (it->second.constrained == tag || it->second.retained == tag) ? mps_.erase(it)
                                                                       : std::next(it);
  touch();
}

void Domain::removePattern(int tag) {
  auto it = patterns_.find(tag);
  if (it == patterns_.end()) throw InputError("load pattern " + std::to_string(tag) + " does not exist");
  for (int sp : it->second->spTags) sps_.erase(sp);
  if (!it->second->spTags.empty()) touch();
  patterns_.erase(it);
}

void Domain::removeSP(int tag) {
  if (!sps_.erase(tag)) throw InputError("sp constraint " + std::to_string(tag) + " does not exist");
  // A pattern's sp: drop its tag from the pattern too, or the next analysis looks it up.
  for (auto& [ptag, p] : patterns_) {
    auto& t = p->spTags;
    t.erase(std::remove(t.begin(), t.end(), tag), t.end());
  }
  touch();
}

void Domain::removeMP(int constrainedNode) {
  bool any = false;
  for (auto it = mps_.begin(); it != mps_.end();) {
    if (it->second.constrained == constrainedNode) {
      it = mps_.erase(it);
      any = true;
    } else {
      ++it;
    }
  }
  if (!any) throw InputError("no mp constraint on node " + std::to_string(constrainedNode));
  touch();
}

void Domain::removeRecorders() {
  flushRecorders();
  recorders_.clear();
}

void Domain::clear() {
  removeRecorders();
  elements_.clear();
  nodes_.clear();
  sps_.clear();
  mps_.clear();
  patterns_.clear();
  time = committedTime = 0.0;
  touch();
}

void Domain::refreshLists() {
  if (listVersion_ == version_) return;
  nodeList_.clear();
  elementList_.clear();
  for (auto& [t, n] : nodes_) nodeList_.push_back(n.get());
  historyList_.clear();
  for (auto& [t, e] : elements_) {
    elementList_.push_back(e.get());
    if (!e->isLinear()) historyList_.push_back(e.get());
  }
  listVersion_ = version_;
}

void Domain::applyLoads(double t) {
  refreshLists();
  for (Node* n : nodeList_) n->load.setZero();
  for (auto& [tag, p] : patterns_) {
    double lambda = p->factor(t);
    for (NodalLoad& l : p->loads) {
      if (l.cachedVersion != version_) {
        l.cached = node(l.node);
        l.cachedVersion = version_;
      }
      if (l.cached) l.cached->load += lambda * l.values;
    }
    for (MovingLoad& m : p->moving) {
      if (m.cachedVersion != version_) {
        m.cached.clear();
        for (int tag : m.nodes) m.cached.push_back(node(tag));
        m.cachedVersion = version_;
      }
      const double head = m.x0 + m.v * (t - m.t0);
      const std::size_t last = m.s.size() - 1;
      // node i takes the share w of axle load P
      auto put = [&](std::size_t i, double w, double P) {
        if (w > 0 && m.cached[i]) m.cached[i]->load += w * P * m.direction;
      };
      for (std::size_t a = 0; a < m.offset.size(); ++a) {
        const double sa = head - m.offset[a], P = lambda * m.load[a];
        // Entering and leaving over one element: the end node's hat reaches one segment beyond
        // it (what the per-node hat-shaped Path series do), so no axle load appears as a step.
        if (sa < m.s.front()) {
          put(0, 1.0 - (m.s.front() - sa) / (m.s[1] - m.s[0]), P);
        } else if (sa > m.s.back()) {
          put(last, 1.0 - (sa - m.s.back()) / (m.s[last] - m.s[last - 1]), P);
        } else {
          // the segment holding the axle (the last one for an axle on the last node)
          const std::size_t up = static_cast<std::size_t>(std::upper_bound(m.s.begin(), m.s.end(), sa) - m.s.begin());
          const std::size_t k = std::min(up - 1, last - 1);
          const double w = (sa - m.s[k]) / (m.s[k + 1] - m.s[k]);
          put(k, 1.0 - w, P);
          put(k + 1, w, P);
        }
      }
    }
    for (int spTag : p->spTags) {
      SPConstraint& sp = sps_.at(spTag);
      sp.currentValue = sp.isConst ? sp.value : lambda * sp.value;
    }
  }
}

void Domain::setLoadConst() {
  for (auto& [tag, p] : patterns_) {
    p->factor(committedTime);
    p->setConst();
  }
}

void Domain::commit(bool nodesCommitted) {
  refreshLists();
  if (!nodesCommitted)
    for (Node* n : nodeList_) n->commit();
  // Linear elements have no history (Element::isLinear): nothing of theirs to commit.
  for (Element* e : historyList_) e->commit();
  committedTime = time;
}

void Domain::revertToLastCommit() {
  // Time first: an element whose state depends on it (the WRI contact station) must be updated
  // at the committed time, not at the failed step's.
  time = committedTime;
  refreshLists();
  for (Node* n : nodeList_) n->revertToLastCommit();
  for (Element* e : elementList_) {
    e->revertToLastCommit();
    e->update();
  }
}

void Domain::revertToStart() {
  time = committedTime = 0.0;
  for (auto& [t, n] : nodes_) n->revertToStart();
  for (auto& [t, e] : elements_) {
    e->revertToStart();
    e->update();
  }
}

void Domain::record() {
  for (auto& r : recorders_) r->record(*this, committedTime);
}

void Domain::flushRecorders() {
  for (auto& r : recorders_) r->flush();
}

}  // namespace wrisees
