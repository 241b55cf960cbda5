// model, node, mass, fix, fixX/Y/Z, equalDOF, rigidLink, geomTransf, uniaxialMaterial,
// timeSeries, pattern, load, sp, rayleigh: OpenSees syntax (docs/commands.md).
#include <cmath>
#include <iostream>
#include <fstream>
#include <sstream>

#include "wri/BoundedFile.h"
#include "CommandRegistry.h"
#include "Session.h"
#include "wrisees/Error.h"

namespace wrisees {

namespace {

Node& requireNode(Session& s, Args& a, int tag) {
  Node* n = s.domain.node(tag);
  if (!n) a.fail("node " + std::to_string(tag) + " does not exist");
  return *n;
}

void cmdModel(Session& s, Args& a) {
  std::string type = a.str("builder type (BasicBuilder)");
  if (type != "BasicBuilder" && type != "basic" && type != "Basic" && type != "basicBuilder")
    a.fail("unknown model builder '" + type + "'; expected BasicBuilder");
  int ndm = 0, ndf = 0;
  while (a.more()) {
    std::string f = a.str("flag");
    if (f == "-ndm" || f == "-NDM") ndm = a.integer("-ndm");
    else if (f == "-ndf" || f == "-NDF") ndf = a.integer("-ndf");
    else a.fail("unknown option '" + f + "'; expected -ndm or -ndf");
  }
  if (ndm < 1 || ndm > 3) a.fail("-ndm must be 1, 2 or 3");
  if (ndf == 0) ndf = ndm == 1 ? 1 : (ndm == 2 ? 3 : 6);
  if (ndf < 1 || ndf > 6) a.fail("-ndf must be between 1 and 6");
  s.ndm = ndm;
  s.ndf = ndf;
  // As OpenSees: a new builder drops the transformations and time series.
  s.transforms.clear();
  s.series.clear();
}

void cmdNode(Session& s, Args& a) {
  s.requireModel("node");
  int tag = a.integer("node tag");
  a.setContext("node " + std::to_string(tag));
  Eigen::Vector3d crd = Eigen::Vector3d::Zero();
  for (int i = 0; i < s.ndm; ++i) crd[i] = a.number(i == 0 ? "x coordinate" : (i == 1 ? "y coordinate" : "z coordinate"));
  int ndf = s.ndf;
  if (a.accept("-ndf")) ndf = a.integer("-ndf");
  if (ndf < 1 || ndf > 6) a.fail("-ndf must be between 1 and 6");
  Eigen::VectorXd mass, disp, vel;
  while (a.more()) {
    std::string f = a.str("option");
    Eigen::VectorXd* target = nullptr;
    if (f == "-mass") target = &mass;
    else if (f == "-disp") target = &disp;
    else if (f == "-vel") target = &vel;
    else a.fail("unknown option '" + f + "'; expected -mass, -disp, -vel or -ndf (right after the coordinates)");
    target->resize(ndf);
    for (int i = 0; i < ndf; ++i) (*target)[i] = a.number((f + " value").c_str());
    if (f == "-mass" && (target->array() < 0.0).any()) a.fail("-mass values must be >= 0");
  }
  if (s.domain.node(tag)) a.fail("a node with tag " + std::to_string(tag) + " already exists");
  Node& n = s.domain.addNode(std::make_unique<Node>(tag, s.ndm, ndf, crd));
  if (mass.size()) n.setMass(mass.asDiagonal());
  if (disp.size()) n.trialDisp = n.commitDisp = disp;
  if (vel.size()) n.trialVel = n.commitVel = vel;
}

void cmdMass(Session& s, Args& a) {
  s.requireModel("mass");
  int tag = a.integer("node tag");
  Node& n = requireNode(s, a, tag);
  if (a.remaining() != n.ndf())
    a.fail("node " + std::to_string(tag) + " has " + std::to_string(n.ndf()) + " DOFs; expected " +
           std::to_string(n.ndf()) + " mass values, got " + std::to_string(a.remaining()));
  Eigen::VectorXd m(n.ndf());
  for (int i = 0; i < n.ndf(); ++i) m[i] = a.number("mass value");
  if ((m.array() < 0.0).any()) a.fail("mass values must be >= 0");
  n.setMass(m.asDiagonal());
  s.domain.touch();
}

void cmdFix(Session& s, Args& a) {
  s.requireModel("fix");
  int tag = a.integer("node tag");
  Node& n = requireNode(s, a, tag);
  if (a.remaining() != n.ndf())
    a.fail("node " + std::to_string(tag) + " has " + std::to_string(n.ndf()) + " DOFs; expected " +
           std::to_string(n.ndf()) + " fixity flags, got " + std::to_string(a.remaining()));
  Tcl_Obj* tags = Tcl_NewListObj(0, nullptr);
  for (int d = 0; d < n.ndf(); ++d) {
    int flag = a.integer("fixity flag");
    if (flag == 0) continue;
    SPConstraint sp;
    sp.node = tag;
    sp.dof = d;
    int spTag = s.domain.addSP(sp);
    if (spTag < 0)
      std::fprintf(stderr, "WARNING fix: node %d dof %d is already fixed; skipped\n", tag, d + 1);
    else
      Tcl_ListObjAppendElement(a.interp(), tags, Tcl_NewIntObj(spTag));
  }
  Tcl_SetObjResult(a.interp(), tags);
}

void cmdFixCoord(Session& s, Args& a, int axis) {
  s.requireModel(a.command());
  double value = a.number("coordinate");
  std::vector<int> flags;
  while (a.more() && a.peek() != "-tol") flags.push_back(a.integer("fixity flag"));
  double tol = 1e-10;
  if (a.accept("-tol")) tol = a.number("-tol");
  if (a.more()) a.fail("unexpected argument '" + a.peek() + "'");
  if (static_cast<int>(flags.size()) != s.ndf)
    a.fail("expected " + std::to_string(s.ndf) + " fixity flags, got " + std::to_string(flags.size()));
  if (axis >= s.ndm) a.fail("the model has only " + std::to_string(s.ndm) + " dimensions");
  for (auto& [tag, n] : s.domain.nodes()) {
    if (std::fabs(n->crd()[axis] - value) > tol) continue;
    for (int d = 0; d < std::min(n->ndf(), static_cast<int>(flags.size())); ++d) {
      if (flags[d] != 1) continue;  // OpenSees: only the value 1 fixes here
      SPConstraint sp;
      sp.node = tag;
      sp.dof = d;
      s.domain.addSP(sp);  // already-fixed DOFs are skipped silently, as OpenSees
    }
  }
}

void cmdEqualDOF(Session& s, Args& a) {
  s.requireModel("equalDOF");
  int r = a.integer("retained node tag");
  int c = a.integer("constrained node tag");
  Node& rn = requireNode(s, a, r);
  Node& cn = requireNode(s, a, c);
  if (r == c) a.fail("the retained and constrained nodes are the same");
  MPConstraint mp;
  mp.retained = r;
  mp.constrained = c;
  if (!a.more()) a.fail("missing DOF list");
  while (a.more()) {
    int d = a.integer("dof");
    if (d < 1 || d > std::min(rn.ndf(), cn.ndf()))
      a.fail("dof " + std::to_string(d) + " is out of range 1.." + std::to_string(std::min(rn.ndf(), cn.ndf())));
    mp.cDofs.push_back(d - 1);
    mp.rDofs.push_back(d - 1);
  }
  mp.C = Eigen::MatrixXd::Identity(mp.cDofs.size(), mp.cDofs.size());
  setResult(a, s.domain.addMP(std::move(mp)));
}

/// rigidDiaphragm perpDirn rNode cNode… (OpenSees' RigidDiaphragm, docs/commands.md): one MP per
/// constrained node, the in-plane rigid motion of the retained node (small rotations).
void cmdRigidDiaphragm(Session& s, Args& a) {
  s.requireModel("rigidDiaphragm");
  const int perp = a.integer("perpDirn (1, 2 or 3: the axis normal to the diaphragm)");
  // OpenSees warns and adds nothing for another direction: an error here.
  if (perp < 1 || perp > 3) a.fail("perpDirn: expected 1, 2 or 3 (the axis normal to the diaphragm), got " + std::to_string(perp));
  const int r = a.integer("retained node tag");
  Node& rn = requireNode(s, a, r);
  const bool is3d = s.ndm == 3 && rn.ndf() == 6, is2d = s.ndm == 2 && rn.ndf() == 3;
  if (!is3d && !is2d) a.fail("retained node " + std::to_string(r) + ": needs ndm 3 / ndf 6 or ndm 2 / ndf 3");
  if (!a.more()) a.fail("missing constrained node tags");
  std::vector<int> cs;
  while (a.more()) cs.push_back(a.integer("constrained node tag"));
  for (int c : cs) {
    if (c == r) a.fail("the retained node " + std::to_string(r) + " is in the constrained node list");
    Node& cn = requireNode(s, a, c);
    if (cn.ndf() != rn.ndf()) a.fail("node " + std::to_string(c) + " has " + std::to_string(cn.ndf()) + " DOFs, the retained node " + std::to_string(rn.ndf()));
    const Eigen::Vector3d d = cn.crd() - rn.crd();
    MPConstraint mp;
    mp.kind = MPConstraint::Kind::RigidDiaphragm;
    mp.retained = r;
    mp.constrained = c;
    // The axis normal to the plane (0-based) and the offset along it OpenSees warns about.
    const int n = perp - 1;
    if (is3d) {
      // In-plane translations a, b and the rotation about the normal: u_a = u_a,r − d_b θ,
      // u_b = u_b,r + d_a θ with (a, b) cyclic after the normal.
      static const int dofs[3][3] = {{1, 2, 3}, {0, 2, 4}, {0, 1, 5}};
      mp.cDofs = std::vector<int>{dofs[n][0], dofs[n][1], dofs[n][2]};
      mp.C = Eigen::MatrixXd::Identity(3, 3);
      if (n == 2) { mp.C(0, 2) = -d[1]; mp.C(1, 2) = d[0]; }
      if (n == 1) { mp.C(0, 2) = d[2]; mp.C(1, 2) = -d[0]; }
      if (n == 0) { mp.C(0, 2) = -d[2]; mp.C(1, 2) = d[1]; }
      if (d[n] != 0.0)
        std::cerr << "WARNING rigidDiaphragm: constrained node " << c << " is not in the diaphragm's plane through node "
                  << r << " (offset " << d[n] << " along axis " << perp << "); proceeding, as OpenSees" << std::endl;
    } else if (n == 2) {
      mp.cDofs = std::vector<int>{0, 1, 2};
      mp.C = Eigen::MatrixXd::Identity(3, 3);
      mp.C(0, 2) = -d[1];
      mp.C(1, 2) = d[0];
    } else {
      // 2D with perpDirn 1 or 2: one translation tied, as OpenSees (perpDirn 1: ux, 2: uy).
      mp.cDofs = std::vector<int>{n};
      mp.C = Eigen::MatrixXd::Identity(1, 1);
      if (d[1 - n] != 0.0)
        std::cerr << "WARNING rigidDiaphragm: constrained node " << c << " is off the line through node " << r
                  << " normal to axis " << perp << "; proceeding, as OpenSees" << std::endl;
    }
    mp.rDofs = mp.cDofs;
    s.domain.addMP(std::move(mp));
  }
}

void cmdRigidLink(Session& s, Args& a) {
  s.requireModel("rigidLink");
  std::string type = a.str("type (beam or bar)");
  int r = a.integer("retained node tag");
  int c = a.integer("constrained node tag");
  Node& rn = requireNode(s, a, r);
  Node& cn = requireNode(s, a, c);
  if (r == c) a.fail("the retained and constrained nodes are the same");
  if (rn.ndf() != cn.ndf()) a.fail("the two nodes have different numbers of DOFs");
  MPConstraint mp;
  mp.retained = r;
  mp.constrained = c;
  const int ndf = rn.ndf(), ndm = s.ndm;
  Eigen::Vector3d d = cn.crd() - rn.crd();
  if (type == "bar" || type == "-bar") {
    mp.kind = MPConstraint::Kind::RigidBar;
    for (int i = 0; i < ndm; ++i) mp.cDofs.push_back(i);
    mp.C = Eigen::MatrixXd::Identity(ndm, ndm);
  } else if (type == "beam" || type == "-beam") {
    mp.kind = MPConstraint::Kind::RigidBeam;
    for (int i = 0; i < ndf; ++i) mp.cDofs.push_back(i);
    mp.C = Eigen::MatrixXd::Identity(ndf, ndf);
    if (ndm == 3 && ndf == 6) {
      // u_c = u_r + theta_r x d (small rotations, from the initial coordinates).
      mp.C(0, 4) = d[2]; mp.C(0, 5) = -d[1];
      mp.C(1, 3) = -d[2]; mp.C(1, 5) = d[0];
      mp.C(2, 3) = d[1]; mp.C(2, 4) = -d[0];
    } else if (ndm == 2 && ndf == 3) {
      mp.C(0, 2) = -d[1];
      mp.C(1, 2) = d[0];
    } else {
      a.fail("rigidLink beam needs ndm 3 / ndf 6 or ndm 2 / ndf 3 nodes");
    }
  } else {
    a.fail("unknown type '" + type + "'; expected beam or bar");
  }
  mp.rDofs = mp.cDofs;
  s.domain.addMP(std::move(mp));
}

void cmdGeomTransf(Session& s, Args& a) {
  s.requireModel("geomTransf");
  std::string type = a.str("type (Linear or PDelta)");
  CrdTransf t;
  if (type == "Linear") t.kind = CrdTransf::Kind::Linear;
  else if (type == "PDelta") t.kind = CrdTransf::Kind::PDelta;
  else a.fail("unsupported transformation '" + type + "'; expected Linear or PDelta");
  t.tag = a.integer("transformation tag");
  a.setContext("geomTransf " + type + " " + std::to_string(t.tag));
  t.ndm = s.ndm;
  if (s.ndm == 3) {
    for (int i = 0; i < 3; ++i) t.vecxz[i] = a.number("vecxz component");
    if (t.vecxz.norm() == 0) a.fail("vecxz must not be the zero vector");
  }
  if (a.more()) {
    std::string f = a.str("option");
    if (f == "-jntOffset") a.fail("-jntOffset is not supported (rigid joint offsets); model them with rigidLink");
    a.fail("unknown option '" + f + "'");
  }
  if (s.transforms.count(t.tag)) a.fail("a transformation with tag " + std::to_string(t.tag) + " already exists");
  s.transforms[t.tag] = t;
}

void cmdUniaxialMaterial(Session& s, Args& a) {
  std::string type = a.str("material type");
  int tag = a.integer("material tag");
  a.setContext("uniaxialMaterial " + type + " " + std::to_string(tag));
  if (s.materials.count(tag)) a.fail("a material with tag " + std::to_string(tag) + " already exists");
  std::unique_ptr<UniaxialMaterial> m;
  if (type == "Elastic") {
    double E = a.number("E");
    double eta = a.more() ? a.number("eta") : 0.0;
    double Eneg = a.more() ? a.number("Eneg") : E;
    m = std::make_unique<ElasticMaterial>(tag, E, eta, Eneg);
  } else if (type == "Viscous") {
    double C = a.number("C");
    double alpha = a.number("alpha");
    double minVel = a.more() ? a.number("minVel") : 1e-11;
    if (alpha <= 0) a.fail("alpha must be > 0");
    m = std::make_unique<ViscousMaterial>(tag, C, alpha, minVel);
  } else if (type == "Parallel") {
    std::vector<std::unique_ptr<UniaxialMaterial>> mats;
    while (a.more() && a.peek() != "-factors") {
      int t = a.integer("material tag");
      auto it = s.materials.find(t);
      if (it == s.materials.end()) a.fail("material " + std::to_string(t) + " does not exist");
      mats.push_back(it->second->copy());
    }
    std::vector<double> f;
    if (a.accept("-factors")) f = a.numberList("-factors");
    if (mats.empty()) a.fail("expected at least one material tag");
    if (!f.empty() && f.size() != mats.size())
      a.fail("-factors needs one factor per material (" + std::to_string(mats.size()) + ")");
    m = std::make_unique<ParallelMaterial>(tag, std::move(mats), f);
  } else {
    a.fail("unsupported material type '" + type + "'; expected Elastic, Viscous or Parallel");
  }
  if (a.more()) a.fail("unexpected argument '" + a.peek() + "'");
  s.materials[tag] = std::move(m);
}

std::vector<double> readNumbersFile(Args& a, const std::string& path) {
  try {
    wri::checkInputFile(path, "file", wri::kMaxTextInputBytes);
  } catch (const std::runtime_error& e) {
    a.fail(e.what());
  }
  std::ifstream in(path);
  if (!in) a.fail("cannot open file '" + path + "'");
  std::vector<double> v;
  std::string tok;
  while (in >> tok) {
    try {
      std::size_t used = 0;
      double x = std::stod(tok, &used);
      if (used != tok.size() || !std::isfinite(x)) throw std::invalid_argument(tok);
      v.push_back(x);
    } catch (...) {
      a.fail("file '" + path + "': expected finite numbers, got '" + tok + "'");
    }
  }
  return v;
}

/// Parse a time series spec starting at the type word; used by timeSeries and pattern.
/// An inline series of OpenSees 3.8 carries a tag of its own, which OpenSees never registers:
/// required by Path (`{Path 7 -time ...}`), optional in Linear/Constant/Trig, told apart by
/// the word count as OpenSees does (docs/commands.md, `pattern`). The tag-less forms of older
/// OpenSees versions stay accepted.
void skipInlineTag(Args& a, const std::string& type) {
  const int n = a.remaining();
  if (n == 0) return;
  int tag;
  if (Tcl_GetIntFromObj(nullptr, a.obj(static_cast<int>(a.pos())), &tag) != TCL_OK) return;
  const bool trig = type == "Trig" || type == "Sine" || type == "TrigSeries" || type == "SineSeries";
  const bool plain = type == "Constant" || type == "Linear";
  if ((trig && n % 2 == 0) || (plain && n % 2 == 1) || (!trig && !plain)) a.seek(a.pos() + 1);
}

std::unique_ptr<TimeSeries> parseSeries(Args& a, bool withTag) {
  std::string type = a.str("time series type");
  int tag = withTag ? a.integer("time series tag") : 0;
  if (!withTag) skipInlineTag(a, type);
  a.setContext(withTag ? "timeSeries " + type + " " + std::to_string(tag) : a.context());
  double factor = 1.0;
  if (type == "Constant" || type == "Linear") {
    while (a.more()) {
      std::string f = a.str("option");
      if (f == "-factor") factor = a.number("-factor");
      else a.fail("unknown option '" + f + "'; expected -factor");
    }
    if (type == "Constant") return std::make_unique<ConstantSeries>(tag, factor);
    return std::make_unique<LinearSeries>(tag, factor);
  }
  if (type == "Trig" || type == "Sine" || type == "TrigSeries" || type == "SineSeries") {
    // OpenSees: Trig tStart tEnd period <-phaseShift s> <-factor c> <-zeroShift z>
    const double t0 = a.number("tStart"), t1 = a.number("tEnd"), period = a.number("period");
    if (!(period > 0.0)) a.fail("period: expected a positive number, got " + std::to_string(period));
    if (!(t1 >= t0)) a.fail("tEnd: expected at least tStart (" + std::to_string(t0) + "), got " + std::to_string(t1));
    double shift = 0.0, zero = 0.0;
    while (a.more()) {
      std::string f = a.str("option");
      if (f == "-factor") factor = a.number("-factor");
      else if (f == "-phaseShift" || f == "-shift") shift = a.number("-phaseShift");
      else if (f == "-zeroShift") zero = a.number("-zeroShift");
      else a.fail("unknown option '" + f + "'; expected -factor, -phaseShift or -zeroShift");
    }
    // OpenSees' phase term asin(z/c) is NaN for |z| > |c| (and c = 0 with z != 0): an error here.
    if (zero != 0.0 && !(std::fabs(zero) <= std::fabs(factor)))
      a.fail("-zeroShift: |z| must not exceed |factor| (OpenSees' phase asin(z/c) would be NaN)");
    return std::make_unique<TrigSeries>(tag, t0, t1, period, shift, factor, zero);
  }
  // "Series" is OpenSees' alias of Path.
  if (type != "Path" && type != "Series")
    a.fail("unsupported time series '" + type + "'; expected Constant, Linear, Trig, Path or Series");
  double dt = 0, t0 = 0;
  bool haveDt = false, useLast = false, prependZero = false, haveStart = false;
  std::vector<double> values, times, pairs;
  bool haveValues = false, haveTimes = false, havePairs = false;
  while (a.more()) {
    std::string f = a.str("option");
    if (f == "-dt") { dt = a.number("-dt"); haveDt = true; }
    else if (f == "-values") { values = a.numberList("-values"); haveValues = true; }
    else if (f == "-filePath") { values = readNumbersFile(a, a.str("-filePath file")); haveValues = true; }
    else if (f == "-time") { times = a.numberList("-time"); haveTimes = true; }
    else if (f == "-fileTime") { times = readNumbersFile(a, a.str("-fileTime file")); haveTimes = true; }
    else if (f == "-file") { pairs = readNumbersFile(a, a.str("-file file")); havePairs = true; }
    else if (f == "-factor") factor = a.number("-factor");
    else if (f == "-useLast") useLast = true;
    else if (f == "-prependZero") prependZero = true;
    else if (f == "-startTime" || f == "-tStart") { t0 = a.number("-startTime"); haveStart = true; }
    else a.fail("unknown option '" + f + "'");
  }
  if (havePairs) {
    if (pairs.size() % 2) a.fail("-file needs (time value) pairs");
    for (std::size_t i = 0; i < pairs.size(); i += 2) {
      times.push_back(pairs[i]);
      values.push_back(pairs[i + 1]);
    }
    haveTimes = haveValues = true;
  }
  if (!haveValues) a.fail("needs -values {...} or -filePath file");
  if (values.empty()) a.fail("the list of values is empty");
  if (haveTimes) {
    if (haveDt) a.fail("give either -dt or -time, not both");
    if (haveStart || prependZero)
      a.fail("-startTime and -prependZero apply to the -dt form only (OpenSees ignores them with -time)");
    if (times.size() != values.size())
      a.fail("-time has " + std::to_string(times.size()) + " entries but -values has " + std::to_string(values.size()));
    for (std::size_t i = 1; i < times.size(); ++i)
      if (times[i] < times[i - 1]) a.fail("the times must be non-decreasing");
    return std::make_unique<PathSeriesTimed>(tag, times, values, factor, useLast);
  }
  if (!haveDt) a.fail("needs -dt dt (uniform samples) or -time {...}");
  if (dt <= 0) a.fail("-dt must be > 0");
  if (prependZero) values.insert(values.begin(), 0.0);
  return std::make_unique<PathSeriesUniform>(tag, dt, values, factor, useLast, t0);
}

void cmdTimeSeries(Session& s, Args& a) {
  auto ts = parseSeries(a, true);
  if (s.series.count(ts->tag())) a.fail("a time series with tag " + std::to_string(ts->tag()) + " already exists");
  s.series[ts->tag()] = std::move(ts);
}

void cmdPattern(Session& s, Args& a) {
  s.requireModel("pattern");
  std::string type = a.str("pattern type (Plain)");
  if (type != "Plain") a.fail("unsupported pattern type '" + type + "'; expected Plain");
  int tag = a.integer("pattern tag");
  a.setContext("pattern Plain " + std::to_string(tag));
  Tcl_Obj* seriesObj = a.obj(static_cast<int>(a.pos()));
  if (!a.more()) a.fail("missing time series (a tag or an inline spec such as Linear)");
  a.seek(a.pos() + 1);
  double fact = 1.0;
  if (a.size() == 7) {
    std::string f = a.str("option");
    if (f != "-fact" && f != "-factor") a.fail("unknown option '" + f + "'; expected -fact");
    fact = a.number("-fact");
  }
  if (!a.more()) a.fail("missing the pattern body { load ... }");
  Tcl_Obj* body = a.obj(static_cast<int>(a.pos()));
  a.seek(a.pos() + 1);
  if (a.more()) a.fail("unexpected argument '" + a.peek() + "' after the body");
  std::unique_ptr<TimeSeries> ts;
  int seriesTag;
  if (Tcl_GetIntFromObj(nullptr, seriesObj, &seriesTag) == TCL_OK) {
    auto it = s.series.find(seriesTag);
    if (it == s.series.end()) a.fail("time series " + std::to_string(seriesTag) + " does not exist");
    ts = it->second->copy();
  } else {
    int n;
    Tcl_Obj** elems;
    if (Tcl_ListObjGetElements(a.interp(), seriesObj, &n, &elems) != TCL_OK || n == 0)
      a.fail("bad time series spec");
    std::vector<Tcl_Obj*> words(n + 1);
    words[0] = seriesObj;
    for (int i = 0; i < n; ++i) words[i + 1] = elems[i];
    Args sub(a.interp(), n + 1, words.data(), a.command());
    sub.setContext(a.context() + " series");
    ts = parseSeries(sub, false);
  }
  if (s.domain.pattern(tag)) a.fail("a load pattern with tag " + std::to_string(tag) + " already exists");
  s.domain.addPattern(std::make_unique<LoadPattern>(tag, std::move(ts), fact));
  s.currentPattern = tag;
  if (Tcl_EvalObjEx(a.interp(), body, 0) != TCL_OK) {
    std::string msg = Tcl_GetStringResult(a.interp());
    throw CommandError(msg);
  }
  Tcl_ResetResult(a.interp());
}

LoadPattern& patternFor(Session& s, Args& a, int explicitTag) {
  int tag = explicitTag >= 0 ? explicitTag : s.currentPattern;
  LoadPattern* p = tag >= 0 ? s.domain.pattern(tag) : nullptr;
  if (!p) {
    if (explicitTag >= 0) a.fail("load pattern " + std::to_string(explicitTag) + " does not exist");
    a.fail("no current load pattern; use it inside pattern Plain tag series { ... }");
  }
  return *p;
}

void cmdLoad(Session& s, Args& a) {
  s.requireModel("load");
  int tag = a.integer("node tag");
  a.setContext("load " + std::to_string(tag));
  Node& n = requireNode(s, a, tag);
  std::vector<double> v;
  int patternTag = -1;
  while (a.more()) {
    if (a.peek() == "-pattern") { a.str("-pattern"); patternTag = a.integer("-pattern tag"); continue; }
    if (a.peek() == "-const") a.fail("-const is not supported for load; use a Constant time series pattern");
    v.push_back(a.number("load value"));
  }
  if (static_cast<int>(v.size()) != n.ndf())
    a.fail("node " + std::to_string(tag) + " has " + std::to_string(n.ndf()) + " DOFs; expected " +
           std::to_string(n.ndf()) + " load values, got " + std::to_string(v.size()));
  LoadPattern& p = patternFor(s, a, patternTag);
  p.loads.push_back({tag, Eigen::Map<Eigen::VectorXd>(v.data(), v.size())});
}

void cmdSp(Session& s, Args& a) {
  s.requireModel("sp");
  int tag = a.integer("node tag");
  a.setContext("sp " + std::to_string(tag));
  Node& n = requireNode(s, a, tag);
  int dof = a.integer("dof");
  if (dof < 1 || dof > n.ndf()) a.fail("dof " + std::to_string(dof) + " is out of range 1.." + std::to_string(n.ndf()));
  double value = a.number("value");
  bool isConst = false;
  int patternTag = -1;
  while (a.more()) {
    std::string f = a.str("option");
    if (f == "-const") isConst = true;
    else if (f == "-pattern") patternTag = a.integer("-pattern tag");
    else if (f == "-subtractInit") a.fail("-subtractInit is not supported");
    else a.fail("unknown option '" + f + "'");
  }
  LoadPattern& p = patternFor(s, a, patternTag);
  SPConstraint sp;
  sp.node = tag;
  sp.dof = dof - 1;
  sp.value = value;
  sp.isConst = isConst;
  sp.pattern = p.tag();
  setResult(a, s.domain.addSP(sp));
}

void cmdRayleigh(Session& s, Args& a) {
  double aM = a.number("alphaM"), bK = a.number("betaK"), bK0 = a.number("betaKinit"),
         bKc = a.number("betaKcomm");
  if (a.more()) a.fail("unexpected argument '" + a.peek() + "'");
  for (auto& [t, e] : s.domain.elements()) e->setRayleigh(aM, bK, bK0, bKc);
  for (auto& [t, n] : s.domain.nodes()) n->alphaM = aM;
  s.domain.touch();
}

}  // namespace

void registerModelCommands(CommandRegistry& r) {
  r.add("model", cmdModel);
  r.add("node", cmdNode);
  r.add("mass", cmdMass);
  r.add("fix", cmdFix);
  r.add("fixX", [](Session& s, Args& a) { cmdFixCoord(s, a, 0); });
  r.add("fixY", [](Session& s, Args& a) { cmdFixCoord(s, a, 1); });
  r.add("fixZ", [](Session& s, Args& a) { cmdFixCoord(s, a, 2); });
  r.add("equalDOF", cmdEqualDOF);
  r.add("rigidLink", cmdRigidLink);
  r.add("rigidDiaphragm", cmdRigidDiaphragm);
  r.add("geomTransf", cmdGeomTransf);
  r.add("uniaxialMaterial", cmdUniaxialMaterial);
  r.add("timeSeries", cmdTimeSeries);
  r.add("pattern", cmdPattern);
  r.add("load", cmdLoad);
  r.add("sp", cmdSp);
  r.add("rayleigh", cmdRayleigh);
}

}  // namespace wrisees
