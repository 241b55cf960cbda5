// Queries and output: nodeCoord, nodeDisp/Vel/Accel/Reaction, nodeEigenvector, nodeMass,
// reactions, eleResponse, getNodeTags, getEleTags, recorder Node|Element, print.
#include <fstream>
#include <iostream>

#include "CommandRegistry.h"
#include "Session.h"
#include "wrisees/Reactions.h"

namespace wrisees {

namespace {

Node& requireNode(Session& s, Args& a) {
  int tag = a.integer("node tag");
  Node* n = s.domain.node(tag);
  if (!n) a.fail("node " + std::to_string(tag) + " does not exist");
  return *n;
}

void vectorQuery(Args& a, const Eigen::VectorXd& v) {
  if (a.more()) {
    int dof = a.integer("dof");
    if (dof < 1 || dof > v.size()) a.fail("dof " + std::to_string(dof) + " is out of range 1.." + std::to_string(v.size()));
    if (a.more()) a.fail("unexpected argument '" + a.peek() + "'");
    setResult(a, v[dof - 1]);
    return;
  }
  setResult(a, std::vector<double>(v.data(), v.data() + v.size()));
}

void cmdNodeCoord(Session& s, Args& a) {
  Node& n = requireNode(s, a);
  vectorQuery(a, n.crd().head(n.ndm()));
}

void cmdEigenvector(Session& s, Args& a) {
  Node& n = requireNode(s, a);
  int mode = a.integer("mode");
  if (mode < 1 || mode > n.eigenvectors.cols())
    a.fail("mode " + std::to_string(mode) + " is not available (run eigen with at least that many modes)");
  vectorQuery(a, n.eigenvectors.col(mode - 1));
}

void cmdNodeMass(Session& s, Args& a) {
  Node& n = requireNode(s, a);
  vectorQuery(a, n.mass().diagonal());
}

void cmdReactions(Session& s, Args& a) {
  ReactionMode m = ReactionMode::Static;
  while (a.more()) {
    std::string f = a.str("option");
    if (f == "-dynamic" || f == "-incInertia") m = ReactionMode::IncInertia;
    else if (f == "-rayleigh") m = ReactionMode::RayleighOnly;
    else a.fail("unknown option '" + f + "'; expected -dynamic or -rayleigh");
  }
  computeReactions(s.domain, m);
}

void cmdEleResponse(Session& s, Args& a) {
  int tag = a.integer("element tag");
  Element* e = s.domain.element(tag);
  if (!e) a.fail("element " + std::to_string(tag) + " does not exist");
  std::vector<std::string> args;
  while (a.more()) args.push_back(a.str("response"));
  std::vector<double> out;
  s.domain.syncElementsFor(*e);
  if (!e->response(args, out)) {
    // OpenSees returns an empty result; say why on stderr as well.
    std::cerr << "WARNING eleResponse " << tag << ": unknown response '"
              << (args.empty() ? "" : args[0]) << "' for " << e->typeName() << "\n";
    return;
  }
  setResult(a, out);
}

void cmdTags(Session& s, Args& a, bool nodes) {
  std::vector<double> tags;
  if (nodes) for (auto& [t, n] : s.domain.nodes()) tags.push_back(t);
  else for (auto& [t, e] : s.domain.elements()) tags.push_back(t);
  Tcl_Obj* list = Tcl_NewListObj(0, nullptr);
  for (double t : tags) Tcl_ListObjAppendElement(a.interp(), list, Tcl_NewIntObj(static_cast<int>(t)));
  Tcl_SetObjResult(a.interp(), list);
}

void cmdRecorder(Session& s, Args& a) {
  std::string type = a.str("recorder type (Node or Element)");
  a.setContext("recorder " + type);
  if (type != "Node" && type != "Element" && type != "EnvelopeNode")
    a.fail("unsupported recorder '" + type + "'; expected Node or Element");
  if (type == "EnvelopeNode") a.fail("EnvelopeNode is not supported");
  RecorderOutput out;
  std::vector<int> tags, dofs;
  std::vector<std::string> rest;
  while (a.more()) {
    std::string f = a.str("option");
    if (f == "-file" || f == "-fileCSV") {
      out.file = a.str("file name");
      if (f == "-fileCSV") out.separator = ',';
    } else if (f == "-xml" || f == "-binary" || f == "-fileAdd" || f == "-tcp") {
      a.fail(f + " output is not supported; use -file or -fileCSV");
    } else if (f == "-time" || f == "-load") out.echoTime = true;
    else if (f == "-dT") out.deltaT = a.number("-dT");
    else if (f == "-precision") out.precision = a.integer("-precision");
    else if (f == "-closeOnWrite") out.closeOnWrite = true;
    else if (f == "-scientific") out.scientific = true;
    else if (f == "-node" || f == "-nodes" || f == "-ele" || f == "-element") {
      auto v = a.integerList(f.c_str());
      tags.insert(tags.end(), v.begin(), v.end());
    } else if (f == "-nodeRange" || f == "-eleRange") {
      int lo = a.integer("range start"), hi = a.integer("range end");
      if (type == "Node") {
        for (auto& [t, n] : s.domain.nodes()) if (t >= lo && t <= hi) tags.push_back(t);
      } else {
        for (auto& [t, e] : s.domain.elements()) if (t >= lo && t <= hi) tags.push_back(t);
      }
    } else if (f == "-region") {
      a.fail("-region is not supported; list the tags with -node/-ele");
    } else if (f == "-dof" && type == "Node") {
      auto v = a.integerList("-dof");
      for (int d : v) {
        if (d < 1) a.fail("dof " + std::to_string(d) + " must be >= 1");
        dofs.push_back(d - 1);
      }
    } else {
      rest.push_back(f);
      while (a.more()) rest.push_back(a.str("response"));
    }
  }
  if (tags.empty() && type == "Node") a.fail("no nodes given (-node, -nodes or -nodeRange)");
  if (tags.empty() && type == "Element") a.fail("no elements given (-ele or -eleRange)");
  if (rest.empty()) a.fail("missing the response type (e.g. disp, or force for elements)");
  std::unique_ptr<Recorder> r;
  if (type == "Node") {
    if (dofs.empty()) a.fail("missing -dof list");
    std::string q = rest[0];
    NodeRecorder::Quantity qq;
    int mode = 0;
    if (q == "disp") qq = NodeRecorder::Quantity::Disp;
    else if (q == "vel") qq = NodeRecorder::Quantity::Vel;
    else if (q == "accel") qq = NodeRecorder::Quantity::Accel;
    else if (q == "incrDisp") qq = NodeRecorder::Quantity::IncrDisp;
    else if (q == "reaction") qq = NodeRecorder::Quantity::Reaction;
    else if (q == "reactionIncInertia") qq = NodeRecorder::Quantity::ReactionIncInertia;
    else if (q.rfind("eigen", 0) == 0) {
      qq = NodeRecorder::Quantity::Eigen;
      std::string num = q.size() > 5 ? q.substr(5) : (rest.size() > 1 ? rest[1] : "");
      try { mode = std::stoi(num); } catch (...) { a.fail("eigen needs a mode number, e.g. \"eigen 1\""); }
      if (mode < 1) a.fail("eigen mode " + std::to_string(mode) + ": expected a mode number >= 1");
    } else a.fail("unsupported node response '" + q + "'; expected disp, vel, accel, incrDisp, reaction or \"eigen k\"");
    const std::size_t words = qq == NodeRecorder::Quantity::Eigen && q.size() == 5 ? 2 : 1;
    if (rest.size() > words)
      a.fail("unexpected '" + rest[words] + "' after the response '" + q +
             "'; a Node recorder records one response (use one recorder per response)");
    r = std::make_unique<NodeRecorder>(out, tags, dofs, qq, mode);
  } else {
    // Check the response once on the first existing element.
    s.domain.syncElements();
    for (int t : tags) {
      Element* e = s.domain.element(t);
      if (!e) continue;
      std::vector<double> probe;
      if (!e->response(rest, probe)) a.fail("element " + std::to_string(t) + " (" + e->typeName() +
                                            ") has no response '" + rest[0] + "'");
      break;
    }
    r = std::make_unique<ElementRecorder>(out, tags, rest);
  }
  setResult(a, s.domain.addRecorder(std::move(r)));
}

void cmdPrint(Session& s, Args& a) {
  s.domain.syncElements();
  std::ostream* os = &std::cerr;
  std::ofstream file;
  std::vector<int> nodes, eles;
  bool allNodes = false, allEles = false;
  while (a.more()) {
    std::string f = a.str("option");
    if (f == "-file") {
      const std::string name = a.str("file name");
      file.open(name, std::ios::app);
      if (!file) a.fail("-file '" + name + "': cannot open the file for writing");
      os = &file;
    } else if (f == "-node") {
      nodes = a.nextIsInteger() ? a.integerList("node tag") : std::vector<int>{};
      allNodes = nodes.empty();
    } else if (f == "-ele") {
      eles = a.nextIsInteger() ? a.integerList("element tag") : std::vector<int>{};
      allEles = eles.empty();
    } else if (f == "-JSON") {
      a.fail("-JSON output is not supported");
    } else {
      file.open(f, std::ios::app);
      if (!file) a.fail("'" + f + "': cannot open the file for writing");
      os = &file;
    }
  }
  if (allNodes) for (auto& [t, n] : s.domain.nodes()) nodes.push_back(t);
  if (allEles) for (auto& [t, e] : s.domain.elements()) eles.push_back(t);
  for (int t : nodes) {
    Node* n = s.domain.node(t);
    if (!n) continue;
    *os << "Node: " << t << "\n\tCoordinates  : " << n->crd().head(n->ndm()).transpose()
        << "\n\tDisps: " << n->commitDisp.transpose() << "\n\tVelocities   : " << n->commitVel.transpose()
        << "\n\tAccelerations: " << n->commitAccel.transpose()
        << "\n\tMass : \n" << n->mass() << "\n";
  }
  for (int t : eles) {
    Element* e = s.domain.element(t);
    if (!e) continue;
    *os << "Element: " << t << " type: " << e->typeName() << " nodes:";
    for (int n : e->nodeTags()) *os << " " << n;
    VecRef f = e->resistingForce();
    *os << "\n\tresisting force: " << f.transpose() << "\n";
  }
}

}  // namespace

void registerOutputCommands(CommandRegistry& r) {
  r.add("nodeCoord", cmdNodeCoord);
  r.add("nodeDisp", [](Session& s, Args& a) { Node& n = requireNode(s, a); vectorQuery(a, n.commitDisp); });
  r.add("nodeVel", [](Session& s, Args& a) { Node& n = requireNode(s, a); vectorQuery(a, n.commitVel); });
  r.add("nodeAccel", [](Session& s, Args& a) { Node& n = requireNode(s, a); vectorQuery(a, n.commitAccel); });
  r.add("nodeReaction", [](Session& s, Args& a) { Node& n = requireNode(s, a); vectorQuery(a, n.reaction); });
  r.add("nodeEigenvector", cmdEigenvector);
  r.add("nodeMass", cmdNodeMass);
  r.add("reactions", cmdReactions);
  r.add("eleResponse", cmdEleResponse);
  r.add("getNodeTags", [](Session& s, Args& a) { cmdTags(s, a, true); });
  r.add("getEleTags", [](Session& s, Args& a) { cmdTags(s, a, false); });
  r.add("recorder", cmdRecorder);
  r.add("print", cmdPrint);
}

}  // namespace wrisees
