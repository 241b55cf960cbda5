#include "WRIOpenSees.h"

#include <Domain.h>
#include <ElementResponse.h>
#include <Information.h>
#include <Node.h>
#include <OPS_Globals.h>

#include <exception>

#include "wrisees/Error.h"

namespace wrisees {

namespace {

Eigen::Vector3d coords(const Node* n) {
  const Vector& c = n->getCrds();
  return {c(0), c(1), c(2)};
}

void printError(const std::exception& e) { opserr << "WARNING " << e.what() << endln; }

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
  contact.startAnalysis(true, domain->getCurrentTime() - ops_Dt);
  if (refresh() != 0) failed = true;
}

// ---- element ---------------------------------------------------------------------------

WRIOpenSees::WRIOpenSees() : Element(0, kClassTag), seg_(0) {}

WRIOpenSees::WRIOpenSees(int tag, std::shared_ptr<WRIOpenSeesShared> shared, int seg)
    : Element(tag, kClassTag), shared_(std::move(shared)), seg_(seg), primary_(seg <= 0) {
  std::vector<int> tags{shared_->wheelTag};
  if (seg < 0) tags.insert(tags.end(), shared_->railTags.begin(), shared_->railTags.end());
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

int WRIOpenSees::offset(int node) const {
  if (seg_ >= 0) return 6 * node;  // wheel, rail I, rail J
  return node == 0 ? 0 : 6 * (1 + shared_->contact.segment() + node - 1);
}

const Matrix& WRIOpenSees::place(bool damping) {
  Matrix& M = damping ? C_ : K_;
  const int seg = shared_->contact.segment();
  if (seg_ < 0 && placedSeg_ >= 0 && placedSeg_ != seg) {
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
  return rc;
}

int WRIOpenSees::revertToLastCommit() {
  if (!primary_) return 0;
  WRIContact& c = shared_->contact;
  c.revertToLastCommit();
  // A failed step is reverted before the script retries it: with -fallback the retry uses the
  // reference tangent, as wrisees redoes such a step itself (docs/opensees-plugin.md).
  if (!shared_->redoWithReference && c.useReferenceTangent(true)) shared_->redoWithReference = true;
  return 0;
}

Response* WRIOpenSees::setResponse(const char** argv, int argc, OPS_Stream& s) {
  std::vector<std::string> args(argv, argv + argc);
  std::vector<double> out;
  if (!shared_ || !shared_->contact.response(args, out)) return nullptr;
  s.tag("ElementOutput");
  s.attr("eleType", "WRI");
  s.attr("eleTag", getTag());
  s.endTag();
  responses_.push_back(args);
  return new ElementResponse(this, static_cast<int>(responses_.size()) - 1, Vector(static_cast<int>(out.size())));
}

int WRIOpenSees::getResponse(int id, Information& info) {
  if (id < 0 || id >= static_cast<int>(responses_.size())) return -1;
  std::vector<double> out;
  if (!shared_->contact.response(responses_[id], out)) return -1;
  Vector v(static_cast<int>(out.size()));
  for (std::size_t i = 0; i < out.size(); ++i) v(static_cast<int>(i)) = out[i];
  return info.setVector(v);
}

void WRIOpenSees::Print(OPS_Stream& s, int) {
  s << "WRI " << getTag() << " (wheel node " << (shared_ ? shared_->wheelTag : 0) << ", "
    << (seg_ < 0 ? "every rail node" : "rail segment " + std::to_string(seg_)).c_str() << ")" << endln;
}

}  // namespace wrisees
