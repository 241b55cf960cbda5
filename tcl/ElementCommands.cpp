// `element TYPE tag ...`: looked up in the element registry; elasticBeamColumn,
// twoNodeLink and zeroLength register here (the WRI element registers in its own file).
#include "CommandRegistry.h"
#include "ElasticBeam2d.h"
#include "ElasticBeam3d.h"
#include "Session.h"
#include "TwoNodeLink.h"
#include "ZeroLength.h"
#include "wrisees/Error.h"

namespace wrisees {

namespace {

const CrdTransf& requireTransf(Session& s, Args& a, int tag) {
  auto it = s.transforms.find(tag);
  if (it == s.transforms.end()) a.fail("geomTransf " + std::to_string(tag) + " does not exist");
  return it->second;
}

std::unique_ptr<Element> makeElasticBeam(Session& s, Args& a, int tag) {
  int i = a.integer("iNode"), j = a.integer("jNode");
  // OpenSees counts the positional numbers after removing the option words.
  const std::size_t start = a.pos();
  double rho = 0.0;
  bool cMass = false;
  int relZ = 0, relY = 0;
  std::vector<std::size_t> positional;
  for (int k = static_cast<int>(start); k < a.size(); ++k) {
    std::string w = a.word(k);
    a.seek(k + 1);
    if (w == "-mass") { rho = a.number("-mass"); k = static_cast<int>(a.pos()) - 1; }
    else if (w == "-cMass" || w == "-lMass") cMass = w == "-cMass";
    else if (w == "-releasez" || w == "-releaseZ") { relZ = a.integer("-releasez"); k = static_cast<int>(a.pos()) - 1; }
    else if (w == "-releasey" || w == "-releaseY") { relY = a.integer("-releasey"); k = static_cast<int>(a.pos()) - 1; }
    else if (w == "-release") { relZ = a.integer("-release"); k = static_cast<int>(a.pos()) - 1; }
    else if (w == "-damp") a.fail("-damp (damping models) is not supported; use rayleigh");
    else if (!w.empty() && w[0] == '-' && !(w.size() > 1 && (std::isdigit(w[1]) || w[1] == '.')))
      a.fail("unknown option '" + w + "'");
    else positional.push_back(k);
  }
  for (int r : {relZ, relY})
    if (r < 0 || r > 3) a.fail("release code must be 0, 1, 2 or 3");
  auto num = [&](std::size_t idx, const char* what) {
    a.seek(positional[idx]);
    return a.number(what);
  };
  auto integ = [&](std::size_t idx, const char* what) {
    a.seek(positional[idx]);
    return a.integer(what);
  };
  if (rho < 0) a.fail("-mass (mass per unit length) must be >= 0");
  std::unique_ptr<Element> e;
  if (s.ndm == 3) {
    BeamSection3d sec;
    int transf;
    if (positional.size() == 7 || positional.size() == 9) {
      sec.A = num(0, "A"); sec.E = num(1, "E"); sec.G = num(2, "G"); sec.J = num(3, "J");
      sec.Iy = num(4, "Iy"); sec.Iz = num(5, "Iz");
      if (positional.size() == 9) { sec.Avy = num(6, "Avy"); sec.Avz = num(7, "Avz"); }
      transf = integ(positional.size() - 1, "transfTag");
    } else if (positional.size() == 2) {
      a.fail("the section form (secTag transfTag) is not supported; give A E G J Iy Iz transfTag");
    } else {
      a.fail("expected A E G J Iy Iz transfTag (7 numbers) or A E G J Iy Iz Avy Avz transfTag, got " +
             std::to_string(positional.size()) + " values");
    }
    for (auto [v, n] : {std::pair<double, const char*>{sec.A, "A"}, {sec.E, "E"}, {sec.G, "G"},
                        {sec.J, "J"}, {sec.Iy, "Iy"}, {sec.Iz, "Iz"}})
      if (!(v > 0)) a.fail(std::string(n) + " must be > 0");
    const CrdTransf& t = requireTransf(s, a, transf);
    e = std::make_unique<ElasticBeam3d>(tag, i, j, sec, t, rho, cMass, relZ, relY);
  } else if (s.ndm == 2) {
    if (positional.size() != 4) a.fail("expected A E Iz transfTag, got " + std::to_string(positional.size()) + " values");
    double A = num(0, "A"), E = num(1, "E"), I = num(2, "Iz");
    int transf = integ(3, "transfTag");
    for (auto [v, n] : {std::pair<double, const char*>{A, "A"}, {E, "E"}, {I, "Iz"}})
      if (!(v > 0)) a.fail(std::string(n) + " must be > 0");
    const CrdTransf& t = requireTransf(s, a, transf);
    e = std::make_unique<ElasticBeam2d>(tag, i, j, A, E, I, t, rho, cMass, relZ);
  } else {
    a.fail("needs a 2D or 3D model");
  }
  return e;
}

std::vector<std::unique_ptr<UniaxialMaterial>> readMaterials(Session& s, Args& a) {
  std::vector<std::unique_ptr<UniaxialMaterial>> mats;
  while (a.nextIsInteger()) {
    int t = a.integer("material tag");
    auto it = s.materials.find(t);
    if (it == s.materials.end()) a.fail("uniaxialMaterial " + std::to_string(t) + " does not exist");
    mats.push_back(it->second->copy());
  }
  if (mats.empty()) a.fail("-mat needs at least one material tag");
  return mats;
}

std::vector<int> readDirs(Args& a, std::size_t n) {
  std::vector<int> dirs;
  while (a.nextIsInteger()) {
    const int d = a.integer("direction");
    if (d < 1 || d > 6) a.fail("-dir " + std::to_string(d) + ": expected a direction 1..6");
    dirs.push_back(d - 1);
  }
  if (dirs.size() != n)
    a.fail("-dir needs one direction per material (" + std::to_string(n) + "), got " + std::to_string(dirs.size()));
  for (std::size_t i = 0; i < dirs.size(); ++i)
    for (std::size_t k = 0; k < i; ++k)
      if (dirs[i] == dirs[k]) a.fail("direction " + std::to_string(dirs[i] + 1) + " is given twice");
  return dirs;
}

Eigen::Vector3d read3(Args& a, const char* what) {
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) v[i] = a.number(what);
  return v;
}

std::unique_ptr<Element> makeTwoNodeLink(Session& s, Args& a, int tag) {
  int i = a.integer("iNode"), j = a.integer("jNode");
  std::vector<std::unique_ptr<UniaxialMaterial>> mats;
  std::vector<int> dirs;
  TwoNodeLinkOptions opt;
  bool haveDir = false;
  while (a.more()) {
    std::string f = a.str("option");
    if (f == "-mat") mats = readMaterials(s, a);
    else if (f == "-dir" || f == "-dof") { dirs = readDirs(a, mats.size()); haveDir = true; }
    else if (f == "-orient") {
      // Unlike OpenSees, 3 or 6 numbers are read by counting numbers, not remaining words.
      std::vector<double> v;
      while (a.nextIsNumber() && v.size() < 6) v.push_back(a.number("-orient value"));
      if (s.ndm == 3 && v.size() == 6) { opt.x = Eigen::Vector3d(v[0], v[1], v[2]); opt.yp = Eigen::Vector3d(v[3], v[4], v[5]); }
      else if (v.size() == 3 && s.ndm == 3) opt.yp = Eigen::Vector3d(v[0], v[1], v[2]);
      else if (v.size() == 3 && s.ndm == 2) opt.x = Eigen::Vector3d(v[0], v[1], v[2]);
      else a.fail("-orient needs 3 values (yp) or 6 values (x then yp), got " + std::to_string(v.size()));
    } else if (f == "-pDelta") {
      while (a.nextIsNumber()) opt.pDelta.push_back(a.number("-pDelta ratio"));
      std::size_t want = s.ndm == 3 ? 4 : 2;
      if (opt.pDelta.size() != want) a.fail("-pDelta needs " + std::to_string(want) + " moment ratios");
    } else if (f == "-shearDist") {
      opt.shearDistY = std::clamp(a.number("-shearDist"), 0.0, 1.0);
      if (s.ndm == 3) {
        if (!a.nextIsNumber()) a.fail("-shearDist needs two values in 3D (sDistY sDistZ)");
        opt.shearDistZ = std::clamp(a.number("-shearDist"), 0.0, 1.0);
      }
    } else if (f == "-doRayleigh") opt.doRayleigh = true;
    else if (f == "-mass") opt.mass = a.number("-mass");
    else a.fail("unknown option '" + f + "'");
  }
  if (mats.empty()) a.fail("missing -mat matTag ...");
  if (!haveDir) a.fail("missing -dir dir ...");
  return std::make_unique<TwoNodeLink>(tag, i, j, s.ndm, std::move(mats), dirs, std::move(opt));
}

std::unique_ptr<Element> makeZeroLength(Session& s, Args& a, int tag) {
  int i = a.integer("iNode"), j = a.integer("jNode");
  std::vector<std::unique_ptr<UniaxialMaterial>> mats;
  std::vector<int> dirs;
  Eigen::Vector3d x(1, 0, 0), yp(0, 1, 0);
  bool doRayleigh = false, haveDir = false;
  while (a.more()) {
    std::string f = a.str("option");
    if (f == "-mat") mats = readMaterials(s, a);
    else if (f == "-dir") { dirs = readDirs(a, mats.size()); haveDir = true; }
    else if (f == "-orient") {
      x = read3(a, "-orient x");
      if (s.ndm == 3 || a.nextIsNumber()) yp = read3(a, "-orient yp");
    } else if (f == "-doRayleigh") {
      doRayleigh = true;
      if (a.nextIsInteger()) doRayleigh = a.integer("-doRayleigh flag") != 0;
    } else if (f == "-dampMats" || f == "-damp") {
      a.fail(f + " is not supported; use materials with damping (Elastic eta, Viscous)");
    } else a.fail("unknown option '" + f + "'");
  }
  if (mats.empty()) a.fail("missing -mat matTag ...");
  if (!haveDir) a.fail("missing -dir dir ...");
  return std::make_unique<ZeroLength>(tag, i, j, s.ndm, std::move(mats), dirs, x, yp, doRayleigh);
}

void cmdElement(Session& s, Args& a) {
  s.requireModel("element");
  std::string type = a.str("element type");
  const ElementFactory* f = commandRegistry().element(type);
  if (!f)
    a.fail("unknown element type '" + type + "'; known types: " + commandRegistry().elementTypes());
  int tag = a.integer("element tag");
  a.setContext("element " + type + " " + std::to_string(tag));
  if (s.domain.element(tag)) a.fail("an element with tag " + std::to_string(tag) + " already exists");
  std::unique_ptr<Element> e = (*f)(s, a, tag);
  for (int n : e->nodeTags())
    if (!s.domain.node(n)) a.fail("node " + std::to_string(n) + " does not exist");
  try {
    s.domain.addElement(std::move(e));
  } catch (const InputError& err) {
    throw CommandError(err.what());
  }
}

}  // namespace

void registerElementCommands(CommandRegistry& r) {
  r.add("element", cmdElement);
  r.addElement("elasticBeamColumn", makeElasticBeam);
  r.addElement("elasticBeam", makeElasticBeam);
  r.addElement("twoNodeLink", makeTwoNodeLink);
  r.addElement("zeroLength", makeZeroLength);
}

}  // namespace wrisees
