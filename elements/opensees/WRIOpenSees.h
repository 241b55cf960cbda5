// The WRI element inside OpenSees (WRI.so): OpenSees Element objects over one shared WRIContact,
// by default one over the wheel and a window of rail segments that follows the contact.
#pragma once
#include <Element.h>
#include <ID.h>
#include <Matrix.h>
#include <Vector.h>

#include <memory>
#include <string>
#include <vector>

#include "WRIContact.h"

class Node;
class Domain;

namespace wrisees {

/// What every element of one `element WRI` command shares: the contact state, the nodes and
/// the 18-DOF blocks of the active segment in OpenSees types.
struct WRIOpenSeesShared {
  WRIOpenSeesShared(int tag, WRIOptions opt, int wheelTag, std::vector<int> railTags)
      : contact(tag, std::move(opt)), wheelTag(wheelTag), railTags(std::move(railTags)) {}
  /// Resolves the nodes in `d`, checks them and seats the wheel; InputError on bad input.
  void setUp(Domain* d);
  /// Locates and evaluates the contact for the nodes' trial state: 0, or -1 with the reason
  /// printed (a failed step for OpenSees).
  int refresh();
  /// The contact's tangent (damping = false) or damping of the mode in use; null with the
  /// reason printed if it could not be formed (the next update then fails the step).
  const Eigen::MatrixXd* block(bool damping);
  /// Transient analyses call getResistingForceIncInertia: the first such call starts the
  /// moving contact at the step's start time (docs/opensees-plugin.md, "Moving contact").
  void ensureTransient();

  WRIContact contact;
  int wheelTag;
  std::vector<int> railTags;
  Domain* domain = nullptr;
  Node* wheel = nullptr;
  std::vector<Node*> rails;
  Vector R{18};
  bool failed = false;  ///< a tangent formation failed since the last update
  bool redoWithReference = false;  ///< the step in progress is a retry with the CTS
};

class WRIOpenSees : public Element {
 public:
  static constexpr int kClassTag = 29170;
  /// Window: the wheel and the rail nodes of a window of segments around the contact, moved
  /// between steps (docs/opensees-plugin.md §4); Segment: the element of rail segment seg
  /// (wheel + its two rail nodes); All: the wheel and every rail node.
  enum class Layout { Window, Segment, All };
  WRIOpenSees(int tag, std::shared_ptr<WRIOpenSeesShared> shared, Layout layout, int seg = 0);
  WRIOpenSees();  ///< blank object for OpenSees' object broker
  ~WRIOpenSees() override = default;

  const char* getClassType() const override { return "WRI"; }
  int getNumExternalNodes() const override { return connected_.Size(); }
  const ID& getExternalNodes() override { return connected_; }
  Node** getNodePtrs() override { return nodes_.data(); }
  int getNumDOF() override { return 6 * connected_.Size(); }
  void setDomain(Domain* d) override;

  int commitState() override;
  int revertToLastCommit() override;
  int revertToStart() override { return 0; }
  int update() override;

  const Matrix& getTangentStiff() override;
  const Matrix& getInitialStiff() override { return getTangentStiff(); }
  const Matrix& getDamp() override;
  const Matrix& getMass() override;
  void zeroLoad() override {}
  int addLoad(ElementalLoad*, double) override { return -1; }
  int addInertiaLoadToUnbalance(const Vector&) override { return 0; }
  const Vector& getResistingForce() override;
  const Vector& getResistingForceIncInertia() override;

  Response* setResponse(const char** argv, int argc, OPS_Stream& s) override;
  int getResponse(int responseID, Information& info) override;

  int sendSelf(int, Channel&) override { return -1; }
  int recvSelf(int, Channel&, FEM_ObjectBroker&) override { return -1; }
  void Print(OPS_Stream& s, int flag = 0) override;

 private:
  /// Whether this element carries the contact's active segment.
  bool active() const;
  /// First row/column of the active segment's nodes in this element's matrices.
  int offset(int node) const;
  const Matrix& place(bool damping);
  /// Window layout: the connectivity over rail segments lo..hi (nodes lo..hi + 1), the
  /// matrices resized and the domain told, so OpenSees renumbers and rebuilds its system
  /// before the next step (Domain::domainChange; DirectIntegrationAnalysis checks it per step).
  void connectWindow(int lo, int hi);
  /// Window layout: moves the window (to at least -window segments) if [from, to] is not in it.
  void coverSegments(int from, int to);
  /// Whether the analysis' system can be rebuilt with another structure (not OpenSees' UmfPack);
  /// says why not once.
  bool systemFollowsChanges();
  /// Window layout, after a converged step: the segments the next step can reach.
  void lookAhead();
  /// `eleResponse tag window`: first and last rail segment spanned, window moves so far.
  void windowState(std::vector<double>& out) const;

  std::shared_ptr<WRIOpenSeesShared> shared_;
  Layout layout_ = Layout::Segment;
  int seg_ = 0;
  bool primary_ = false;  ///< forwards commit and revert to the shared state (one per command)
  ID connected_;
  std::vector<Node*> nodes_;
  Matrix K_, C_, zero_;
  Vector R_;
  int firstRail_ = 0;   ///< the rail node at connected_(1) (window and all layouts)
  int lastSeg_ = 0;     ///< window layout: the window's last segment
  int placedSeg_ = -1;  ///< window and all layouts: where the last active block was written
  int escapedTo_ = -1;  ///< window layout: the segment an iterate reached outside the window
  int committedSeg_ = -1;  ///< window layout: the contact's segment at the last commit
  long windowMoves_ = 0;
  bool blocked_ = false;  ///< the window had to move and the system cannot follow
  std::vector<std::vector<std::string>> responses_;
  /// `window` is this element's response; every other name is the contact's.
  static bool isWindowResponse(const std::vector<std::string>& a) { return a.size() == 1 && a[0] == "window"; }
};

}  // namespace wrisees
