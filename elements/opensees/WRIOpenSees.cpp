#include "WRIOpenSees.h"

#include <ConstraintHandler.h>
#include <Domain.h>
#include <MP_Constraint.h>
#include <MP_ConstraintIter.h>
#include <SP_Constraint.h>
#include <SP_ConstraintIter.h>
#include <ElementResponse.h>
#include <Information.h>
#include <Node.h>
#include <LinearSOE.h>
#include <OPS_Globals.h>
#include <classTags.h>
#include <elementAPI.h>

#include <exception>
#include <map>
#include <set>

#include "wrisees/Error.h"

namespace wrisees {

namespace {

Eigen::Vector3d coords(const Node* n) {
  const Vector& c = n->getCrds();
  return {c(0), c(1), c(2)};
}

void printError(const std::exception& e) { opserr << "WARNING " << e.what() << endln; }

/// OpenSees 3.8's Transformation handler loses the free DOFs of a retained node that is fixed in
/// some DOFs (open OpenSees pull request #1785): its constrained nodes stop following it after
/// the first step, silently. The ML95 vehicle's wheelset centres are such nodes. Said once per
/// run, naming the nodes (docs/commands.md, constraints; docs/opensees-plugin.md §7).
void warnPartiallyFixedRetainedNodes(Domain* d) {
  static bool said = false;
  if (said || !d) return;
  ConstraintHandler** h = OPS_GetHandler();
  if (!h || !*h || (*h)->getClassTag() != HANDLER_TAG_TransformationConstraintHandler) return;
  std::map<int, std::set<int>> fixed;
  SP_ConstraintIter& sps = d->getSPs();
  for (SP_Constraint* sp = sps(); sp; sp = sps()) fixed[sp->getNodeTag()].insert(sp->getDOF_Number());
  std::set<int> partial;
  MP_ConstraintIter& mps = d->getMPs();
  for (MP_Constraint* mp = mps(); mp; mp = mps()) {
    const int r = mp->getNodeRetained();
    const auto it = fixed.find(r);
    const Node* n = d->getNode(r);
    if (it != fixed.end() && n && static_cast<int>(it->second.size()) < n->getNumberDOF()) partial.insert(r);
  }
  if (partial.empty()) return;
  said = true;
  std::string nodes;
  int shown = 0;
  for (int r : partial) {
    if (shown++ == 8) {
      nodes += " ...";
      break;
    }
    nodes += " " + std::to_string(r);
  }
  opserr << "WARNING element WRI: " << static_cast<int>(partial.size()) << " retained node(s) of rigidLink/equalDOF "
         << "constraints are fixed in some DOFs only (" << nodes.c_str() << " ); OpenSees 3.8's Transformation "
         << "handler then loses their free DOFs in the constrained nodes after the first step (OpenSees pull request "
         << "#1785), so this run's results may be wrong; wrisees handles these nodes correctly" << endln;
}

}  // namespace

// ---- shared state ----------------------------------------------------------------------

void WRIOpenSeesShared::setUp(Domain* d) {
  domain = d;
  const std::string who = "element WRI " + std::to_string(contact.tag());
  auto find = [&](int tag) {
    Node* n = d->getNode(tag);
    if (!n) throw InputError(who + ": node " + std::to_string(tag) + " does not exist");
    if (n->getNumberDOF() != 6 || n->getCrds().Size() != 3)
      throw InputError(who + ": node " + std::to_string(tag) + " needs ndm 3 and 6 DOFs");
    return n;
  };
  wheel = find(wheelTag);
  rails.clear();
  std::vector<Eigen::Vector3d> crd;
  for (int t : railTags) {
    rails.push_back(find(t));
    crd.push_back(coords(rails.back()));
  }
  contact.setUp(coords(wheel), crd, railTags);
  if (refresh() != 0) throw InputError(who + ": the reference state cannot be evaluated");
}

int WRIOpenSeesShared::refresh() {
  failed = false;
  try {
    const int k = contact.locate(domain->getCurrentTime(), wheel->getTrialDisp()(0));
    Node* act[3] = {wheel, rails[k], rails[k + 1]};
    wri::Vec18 u, v;
    for (int a = 0; a < 3; ++a) {
      const Vector& d = act[a]->getTrialDisp();
      const Vector& w = act[a]->getTrialVel();
      for (int i = 0; i < 6; ++i) {
        u[6 * a + i] = d(i);
        v[6 * a + i] = w(i);
      }
    }
    contact.evaluate(u, v);
    const Eigen::MatrixXd& r = contact.force();
    for (int i = 0; i < 18; ++i) R(i) = r(i, 0);
    return 0;
  } catch (const std::exception& e) {
    // StepFailure (a diverging iterate) and InputError (the wheel ran past its rail) both end
    // the step; OpenSees reverts it and the script decides what to do.
    printError(e);
    return -1;
  }
}

const Eigen::MatrixXd* WRIOpenSeesShared::block(bool damping) {
  try {
    return damping ? &contact.damping() : &contact.tangent();
  } catch (const std::exception& e) {
    // e.g. -tangent auto training failed: the assembled block is zero and the next update
    // fails the step, so no iterate is accepted on it.
    printError(e);
    failed = true;
    return nullptr;
  }
}

void WRIOpenSeesShared::ensureTransient() {
  if (contact.moving()) return;
  // The step in progress started at the committed time: current time minus the step's dt,
  // which Domain::update published in ops_Dt (loadConst -time resets both times).
  warnPartiallyFixedRetainedNodes(domain);
  contact.startAnalysis(true, domain->getCurrentTime() - ops_Dt);
  if (refresh() != 0) failed = true;
}

// ---- element ---------------------------------------------------------------------------

WRIOpenSees::WRIOpenSees() : Element(0, kClassTag), seg_(0) {}

WRIOpenSees::WRIOpenSees(int tag, std::shared_ptr<WRIOpenSeesShared> shared, Layout layout, int seg)
    : Element(tag, kClassTag), shared_(std::move(shared)), layout_(layout), seg_(seg),
      primary_(layout != Layout::Segment || seg == 0) {
  if (layout_ == Layout::Window) {
    const int k = shared_->contact.segment();
    coverSegments(k - 1, k + 1);
    return;
  }
  std::vector<int> tags{shared_->wheelTag};
  if (layout_ == Layout::All) tags.insert(tags.end(), shared_->railTags.begin(), shared_->railTags.end());
  else tags.insert(tags.end(), {shared_->railTags[seg], shared_->railTags[seg + 1]});
  connected_ = ID(static_cast<int>(tags.size()));
  for (std::size_t i = 0; i < tags.size(); ++i) connected_(static_cast<int>(i)) = tags[i];
  nodes_.assign(tags.size(), nullptr);
  const int n = 6 * static_cast<int>(tags.size());
  K_ = Matrix(n, n);
  C_ = Matrix(n, n);
  zero_ = Matrix(n, n);
  R_ = Vector(n);
}

void WRIOpenSees::setDomain(Domain* d) {
  if (!d || !shared_) {
    DomainComponent::setDomain(d);
    return;
  }
  for (int i = 0; i < connected_.Size(); ++i) nodes_[i] = d->getNode(connected_(i));
  DomainComponent::setDomain(d);
}

void WRIOpenSees::connectWindow(int lo, int hi) {
  const int nNodes = hi - lo + 3;  // the wheel and rail nodes lo..hi + 1
  connected_ = ID(nNodes);
  connected_(0) = shared_->wheelTag;
  for (int i = 1; i < nNodes; ++i) connected_(i) = shared_->railTags[lo + i - 1];
  Domain* d = getDomain();
  nodes_.assign(nNodes, nullptr);
  if (d)
    for (int i = 0; i < nNodes; ++i) nodes_[i] = d->getNode(connected_(i));
  const int n = 6 * nNodes;
  K_.resize(n, n);
  C_.resize(n, n);
  zero_.resize(n, n);
  K_.Zero();
  C_.Zero();
  zero_.Zero();
  R_.resize(n);
  firstRail_ = lo;
  lastSeg_ = hi;
  placedSeg_ = -1;
  if (d) {  // a move (the first placement is made before the element joins the domain)
    ++windowMoves_;
    d->domainChange();
  }
}

void WRIOpenSees::coverSegments(int from, int to) {
  const int nseg = shared_->contact.numSegments();
  from = std::max(from, 0);
  to = std::min(to, nseg - 1);
  if (connected_.Size() > 0 && from >= firstRail_ && to <= lastSeg_) return;
  // The contact only moves forwards (-v >= 0): the window starts one segment behind it and
  // looks ahead, so it moves every (window - look-ahead) segments.
  if (connected_.Size() > 0 && !systemFollowsChanges()) return;  // update() fails the step
  const int width = shared_->contact.options().windowSegments;
  int lo = from, hi = std::min(std::max(to, from + width - 1), nseg - 1);
  lo = std::max(0, std::min(lo, hi - width + 1));
  connectWindow(lo, hi);
}

void WRIOpenSees::lookAhead() {
  const WRIContact& c = shared_->contact;
  // The committed contact point and where the next step can take it: two steps of the train's
  // travel and a millimetre of the wheel's own motion, one segment's margin either side.
  const double x = c.station() + shared_->wheel->getTrialDisp()(0);
  // (ops_Dt is the load increment in a static analysis, where the contact does not move)
  const double travel = c.moving() ? 2.0 * c.options().setup.V * std::max(ops_Dt, 0.0) : 0.0;
  const double ahead = x + travel + 1e-3;
  committedSeg_ = c.segmentOf(x);
  coverSegments(committedSeg_ - 1, c.segmentOf(ahead) + 1);
}

bool WRIOpenSees::systemFollowsChanges() {
  // OpenSees' UmfPack keeps the structure of its first setSize (UmfpackGenLinSOE::setSize
  // appends to it): after a move its assembly would drop the new entries, so the step would be
  // solved with a wrong matrix. Stop instead, with the way out (docs/opensees-plugin.md §4).
  LinearSOE** soe = OPS_GetSOE();
  if (!soe || !*soe || (*soe)->getClassTag() != LinSOE_TAGS_UmfpackGenLinSOE) return true;
  if (!blocked_)
    opserr << "WARNING element WRI " << getTag() << ": the contact reaches the end of its window of rail segments "
           << firstRail_ << ".." << lastSeg_ << ", and OpenSees' system UmfPack cannot follow a window that moves "
           << "(it keeps its first sparsity structure); use system WRIUmfPack (WRIUmfPack.so, built with WRI.so), "
           << "or -connect segments with UmfPack" << endln;
  blocked_ = true;
  return false;
}

bool WRIOpenSees::active() const {
  const int k = shared_->contact.segment();
  switch (layout_) {
    case Layout::Segment: return k == seg_;
    case Layout::All: return true;
    case Layout::Window: return k >= firstRail_ && k <= lastSeg_;
  }
  return false;
}

int WRIOpenSees::offset(int node) const {
  if (layout_ == Layout::Segment) return 6 * node;  // wheel, rail I, rail J
  return node == 0 ? 0 : 6 * (1 + shared_->contact.segment() - firstRail_ + node - 1);
}

const Matrix& WRIOpenSees::place(bool damping) {
  Matrix& M = damping ? C_ : K_;
  const int seg = shared_->contact.segment();
  if (layout_ != Layout::Segment && placedSeg_ >= 0 && placedSeg_ != seg) {
    K_.Zero();  // the active block moved: clear the old rows and columns
    C_.Zero();
  }
  placedSeg_ = seg;
  const Eigen::MatrixXd* b = shared_->block(damping);
  for (int a = 0; a < 3; ++a)
    for (int c = 0; c < 3; ++c)
      for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j) M(offset(a) + i, offset(c) + j) = b ? (*b)(6 * a + i, 6 * c + j) : 0.0;
  return M;
}

const Matrix& WRIOpenSees::getTangentStiff() { return active() ? place(false) : zero_; }

const Matrix& WRIOpenSees::getDamp() {
  if (!active() || !shared_->contact.hasDamping()) return zero_;
  return place(true);
}

const Matrix& WRIOpenSees::getMass() { return zero_; }

const Vector& WRIOpenSees::getResistingForce() {
  R_.Zero();
  if (!active()) return R_;
  for (int a = 0; a < 3; ++a)
    for (int i = 0; i < 6; ++i) R_(offset(a) + i) = shared_->R(6 * a + i);
  return R_;
}

const Vector& WRIOpenSees::getResistingForceIncInertia() {
  shared_->ensureTransient();
  return getResistingForce();  // no mass; the creep damping is inside R (dR/dv is getDamp)
}

int WRIOpenSees::update() {
  if (!primary_) return 0;
  const bool hadFailed = shared_->failed;
  const int rc = shared_->refresh();
  if (blocked_) return -1;  // the window cannot move with this system: said once, above
  if (rc == 0 && layout_ == Layout::Window && !active()) {
    // The system has no rows for the segment reached: fail the step, and the retry (the
    // script's, after OpenSees reverts) runs on a window that covers it.
    escapedTo_ = shared_->contact.segment();
    opserr << "WARNING element WRI " << getTag() << ": an iterate took the contact to rail segment " << escapedTo_
           << ", outside this step's window of segments " << firstRail_ << ".." << lastSeg_
           << "; the step fails and the window is moved for its retry (a larger -window avoids this)" << endln;
    return -1;
  }
  return hadFailed ? -1 : rc;
}

int WRIOpenSees::commitState() {
  const int rc = Element::commitState();
  if (!primary_) return rc;
  shared_->contact.commit();
  if (shared_->redoWithReference) {
    shared_->contact.useReferenceTangent(false);
    shared_->redoWithReference = false;
  }
  if (layout_ == Layout::Window) lookAhead();
  return rc;
}

int WRIOpenSees::revertToLastCommit() {
  if (!primary_) return 0;
  WRIContact& c = shared_->contact;
  c.revertToLastCommit();
  // A failed step is reverted before the script retries it: with -fallback the retry uses the
  // reference tangent, as wrisees redoes such a step itself (docs/opensees-plugin.md).
  if (!shared_->redoWithReference && c.useReferenceTangent(true)) shared_->redoWithReference = true;
  if (layout_ == Layout::Window && escapedTo_ >= 0) {
    const int k = committedSeg_ >= 0 ? committedSeg_ : c.segmentOf(c.station() + shared_->wheel->getTrialDisp()(0));
    coverSegments(std::min(k, escapedTo_) - 1, std::max(k, escapedTo_) + 1);
    escapedTo_ = -1;
  }
  return 0;
}

Response* WRIOpenSees::setResponse(const char** argv, int argc, OPS_Stream& s) {
  std::vector<std::string> args(argv, argv + argc);
  std::vector<double> out;
  if (!shared_) return nullptr;
  if (isWindowResponse(args)) windowState(out);
  else if (!shared_->contact.response(args, out)) return nullptr;
  s.tag("ElementOutput");
  s.attr("eleType", "WRI");
  s.attr("eleTag", getTag());
  s.endTag();
  responses_.push_back(args);
  return new ElementResponse(this, static_cast<int>(responses_.size()) - 1, Vector(static_cast<int>(out.size())));
}

void WRIOpenSees::windowState(std::vector<double>& out) const {
  // the rail segments this element spans and how often OpenSees rebuilt its system for it
  if (layout_ == Layout::Window) out = {double(firstRail_), double(lastSeg_), double(windowMoves_)};
  else if (layout_ == Layout::All) out = {0.0, double(shared_->contact.numSegments() - 1), 0.0};
  else out = {double(seg_), double(seg_), 0.0};
}

int WRIOpenSees::getResponse(int id, Information& info) {
  if (id < 0 || id >= static_cast<int>(responses_.size())) return -1;
  std::vector<double> out;
  if (isWindowResponse(responses_[id])) windowState(out);
  else if (!shared_->contact.response(responses_[id], out)) return -1;
  Vector v(static_cast<int>(out.size()));
  for (std::size_t i = 0; i < out.size(); ++i) v(static_cast<int>(i)) = out[i];
  return info.setVector(v);
}

void WRIOpenSees::Print(OPS_Stream& s, int) {
  std::string what = "rail segment " + std::to_string(seg_);
  if (layout_ == Layout::All) what = "every rail node";
  else if (layout_ == Layout::Window)
    what = "rail segments " + std::to_string(firstRail_) + ".." + std::to_string(lastSeg_) + ", moved with the contact";
  s << "WRI " << getTag() << " (wheel node " << (shared_ ? shared_->wheelTag : 0) << ", " << what.c_str() << ")" << endln;
}

}  // namespace wrisees
