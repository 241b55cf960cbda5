#include "WRIOptionParser.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <map>

#include "wri/bpts/BPTraining.h"
#include "wri/track/RailIrregularity.h"

namespace wrisees {

namespace {

/// A file read with the same options is one object shared by the elements that name it (a
/// vehicle's eight wheels: read, checked and reported once, not eight times). Keyed on the
/// file's size and time as well, so an edited file is read again; weak pointers, so the objects
/// go with their elements.
template <class T, class Load>
std::shared_ptr<T> sharedFromFile(const std::string& path, const std::string& options, Load load) {
  static std::map<std::string, std::weak_ptr<T>> cache;
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  const auto time = ec ? std::filesystem::file_time_type{} : std::filesystem::last_write_time(path, ec);
  if (ec) return load();  // the loader gives the error
  const std::string key = path + "|" + std::to_string(size) + "|" +
                          std::to_string(time.time_since_epoch().count()) + "|" + options;
  auto it = cache.find(key);
  if (it != cache.end())
    if (auto p = it->second.lock()) return p;
  std::shared_ptr<T> p = load();
  cache[key] = p;
  return p;
}

/// Profile from a file: 2 columns y z (default mm) or the 4-column OpenSees WRI example
/// layout (index y z flag, metres, z from the wheel centre or from the rail node).
std::shared_ptr<wri::Profile> readProfileFile(OptionWords& a, const std::string& path, bool wheel, double r0,
                                              double railTop, const std::string& units, bool flipY,
                                              const std::string& datum) {
  int columns = 0;
  std::vector<std::pair<double, double>> pts;
  try {
    pts = wri::readProfilePoints(path, columns);
  } catch (const std::invalid_argument& e) {
    a.fail(e.what());
  }
  bool fromNode = columns == 4;
  const char* opt = wheel ? "-wheelFileDatum" : "-railFileDatum";
  const char* nodeWord = wheel ? "centre" : "node";
  const char* topWord = wheel ? "tread" : "top";
  if (datum == nodeWord) fromNode = true;
  else if (datum == topWord) fromNode = false;
  else if (!datum.empty())
    a.fail(std::string(opt) + ": expected " + nodeWord + " or " + topWord + ", got '" + datum + "'");
  double scale = columns == 4 ? 1.0 : 1e-3;
  if (units == "m") scale = 1.0;
  else if (units == "mm") scale = 1e-3;
  else if (!units.empty()) a.fail("-fileUnits: expected mm or m, got '" + units + "'");
  for (auto& [y, z] : pts) {
    y *= flipY ? -scale : scale;
    z *= scale;
    // docs/wri-element.md, "Profile files": z from the node (wheel: its centre, negative
    // below; rail: the rail node) or from the top (wheel: radius increase over r0; rail:
    // height above the running surface, railTop above the node). Four-column files default
    // to the node, two-column files to the top.
    if (fromNode) z = wheel ? -z - r0 : z - railTop;
  }
  if (flipY) std::reverse(pts.begin(), pts.end());
  std::vector<double> x, f;
  for (auto& [y, z] : pts) {
    x.push_back(y);
    f.push_back(z);
  }
  std::shared_ptr<wri::SplineProfile> p;
  try {
    wri::PointFitReport rep;
    p = wri::fitPointProfile(x, f, &rep);
    p->name = path;
    // Not silent: say what was cut and where the corners are (docs/wri-element.md).
    if (rep.droppedLeft || rep.droppedRight || !rep.corners.empty())
      std::fprintf(stderr,
                   "element WRI: profile file '%s': %zu + %zu end points on faces steeper than 80 degrees cut, "
                   "%zu corner(s) kept as breaks; the profile spans y = %.2f .. %.2f mm\n",
                   path.c_str(), rep.droppedLeft, rep.droppedRight, rep.corners.size(), 1e3 * p->xmin, 1e3 * p->xmax);
  } catch (const std::invalid_argument& e) {
    a.fail("profile file '" + path + "': " + e.what());
  }
  // A profile in the wrong units still makes a smooth spline: check its width instead
  // (an S1002 wheel is 0.135 m wide, a UIC60 head 0.072 m).
  const double width = p->xmax - p->xmin;
  if (width < 0.01 || width > 0.5)
    a.fail("profile file '" + path + "': the profile is " + std::to_string(width) +
           " m wide; expected 0.01-0.5 m (check -fileUnits mm|m; two-column files are read in mm)");
  return p;
}

std::shared_ptr<wri::Profile> profileFromFile(OptionWords& a, const std::string& path, bool wheel,
                                              double r0, double railTop, const std::string& units,
                                              bool flipY, const std::string& datum) {
  char opts[96];
  std::snprintf(opts, sizeof opts, "%d|%.17g|%.17g|%d|", wheel ? 1 : 0, r0, railTop, flipY ? 1 : 0);
  return sharedFromFile<wri::Profile>(path, opts + units + "|" + datum, [&] {
    return readProfileFile(a, path, wheel, r0, railTop, units, flipY, datum);
  });
}

bool referenceMode(const std::string& v, wri::TangentMode& m) {
  if (v == "CTS" || v == "cts") m = wri::TangentMode::CTS;
  else if (v == "perturb") m = wri::TangentMode::PerturbCentral;
  else if (v == "perturbForward") m = wri::TangentMode::PerturbForward;
  else return false;
  return true;
}

// The network options' combinations: a BP tangent's network file (a stiffness-only one needs the
// exact damping), auto's training and output file, and none of them with the exact tangents.
void finishNetwork(OptionWords& a, WRIOptions& o, const std::string& bpPath, bool haveTrainAfter, bool haveFallback) {
  if (o.tangent == WRITangent::BP) {
    if (bpPath.empty()) a.fail("-tangent BP needs -bp networkFile");
    wri::NetworkLayout layout{};
    try {
      o.bp = std::make_shared<wri::BPNetwork>(wri::BPNetwork::load(bpPath));
      layout = wri::layoutOf(*o.bp);
    } catch (const std::exception& e) {
      a.fail(std::string("-bp: ") + e.what());
    }
    // A stiffness-only network (-outputs K) would leave the damping at zero: a tangent that
    // is wrong by the whole creep damping, so Newton would crawl or fail.
    if (o.bp->outputs() != wri::layoutOutputs(layout) && !o.exactDamping)
      a.fail("-bp: the network " + bpPath + " predicts the stiffness only (trained with -outputs K); add -damping exact");
  } else if (o.tangent == WRITangent::Auto) {
    if (!haveTrainAfter) a.fail("-tangent auto needs -trainAfter nSteps");
    if (o.exactDamping) o.train.stiffnessOnly = true;  // the network need not learn what is exact
    else if (o.train.stiffnessOnly) a.fail("-train: -outputs K needs -damping exact");
    o.bpOut = bpPath;  // where the trained network is written (optional)
    // Checked now: an unwritable path used to be found only after the whole run and training.
    // (Without creating the file: an empty network file left by a run that fails would be read later.)
    if (!bpPath.empty()) {
      namespace fs = std::filesystem;
      const fs::path p(bpPath);
      const fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
      std::error_code ec;
      const bool ok = fs::exists(p, ec) ? ::access(bpPath.c_str(), W_OK) == 0
                                        : fs::is_directory(dir, ec) && ::access(dir.c_str(), W_OK) == 0;
      if (!ok) a.fail("-bp: cannot write the trained network to '" + bpPath + "'");
    }
    if (!haveFallback) o.fallbackIter = 0;  // redo failed BP steps with the reference tangent
  } else {
    if (!bpPath.empty()) a.fail("-bp is used with -tangent BP or -tangent auto");
    if (haveTrainAfter) a.fail("-trainAfter is used with -tangent auto");
    if (haveFallback) a.fail("-fallback is used with -tangent BP or -tangent auto");
  }
}

// docs/wri-element.md, "Profile files": s grows towards the field side, so the flange lies
// at s < 0. A flange found at s > 0 is a file whose y axis runs the other way (the
// published example's left-wheel file is one): the wheel would stand on the rail's field
// shoulder, flange outwards — a silent wrong model, so it is an error.
void checkFlangeSide(OptionWords& a, const wri::Profile& w, const std::string& wheelFile) {
  double sTop = 0.0, fTop = -1e9;
  for (double x = w.xmin; x <= w.xmax; x += 1e-4) {
    const double f = w.eval(x).f;
    if (f > fTop) {
      fTop = f;
      sTop = x;
    }
  }
  const double f0 = w.xmin <= 0.0 && w.xmax >= 0.0 ? w.eval(0.0).f : fTop;
  if (sTop > 0.0 && fTop - f0 > 5e-3) {
    char msg[400];
    std::snprintf(msg, sizeof msg,
                  "-wheel file '%s': the flange (%.1f mm above the tread datum, at y = %+.1f mm) is on the field side; "
                  "this element takes y positive towards the field side, flange at y < 0. The file's y axis runs "
                  "the other way: give -fileFlipY (it mirrors the rail file too; a symmetric head is unchanged)",
                  wheelFile.c_str(), 1e3 * (fTop - f0), 1e3 * sTop);
    a.fail(msg);
  }
}

/// The parse in progress: the element's spec and the words that decide its profiles and
/// network, read in any order and checked together at the end.
struct WRIParse {
  explicit WRIParse(OptionWords& words) : a(words) { st.cant = std::atan(1.0 / 40); }
  OptionWords& a;
  WRISpec spec;
  WRIOptions& o = spec.options;
  wri::ContactSetup& st = spec.options.setup;
  std::string wheelKind = "S1002", railKind = "UIC60", wheelFile, railFile, units, wheelDatum, railDatum;
  double tanGamma = 0, railRadius = 0;
  bool flipY = false;
  std::string bpPath;
  // A repeated option used to take its last value silently (-mu twice, or a vehicle script's
  // -wri {-v 10} contradicting its own speed): an error.
  std::vector<std::string> given;
  bool has(const char* opt) const { return std::find(given.begin(), given.end(), opt) != given.end(); }

  // The options: a keyword's words and a number's range in two tables, the rest by hand; each
  // keeps its own error text.
  struct Keyword {
    const char* prompt;    // what a missing word is called
    const char* expected;  // "expected …" in the error for an unknown word
    std::vector<std::pair<const char*, std::function<void()>>> words;
  };
  struct Number {
    double* field;
    std::function<bool(double)> ok;  // empty: any finite number
    const char* range;               // the error when not ok
  };
  std::map<std::string, Keyword> keywordOptions();
  std::map<std::string, Number> numberOptions();
  std::map<std::string, std::function<void()>> otherOptions();
  void readOptions();
  void checkCombinations();
  void makeProfiles();
};

}  // namespace

std::map<std::string, WRIParse::Keyword> WRIParse::keywordOptions() {
  return {
      {"-side", {"-side (left or right)", "left or right",
                 {{"left", [&] { st.side = +1; }}, {"right", [&] { st.side = -1; }}}}},
      {"-datum", {"-datum (contact or nodes)",
                  "contact (the wheel node's reference position touches the rail) or nodes (node coordinates as given)",
                  {{"contact", [&] { o.seatOnRail = true; }}, {"nodes", [&] { o.seatOnRail = false; }}}}},
      {"-staticCreep", {"-staticCreep (none or rolling)",
                        "none (no creep forces in static analyses) or rolling (steady rolling at -v)",
                        {{"none", [&] { o.staticRolling = false; }}, {"rolling", [&] { o.staticRolling = true; }}}}},
      {"-normal", {"-normal (hertz or zhai)", "hertz or zhai",
                   {{"hertz", [&] { st.normal = wri::NormalLaw::Hertz; }}, {"zhai", [&] { st.normal = wri::NormalLaw::Zhai; }}}}},
      {"-creep", {"-creep (kalker, polach, polach2005, she or none)", "kalker, polach, polach2005, she or none",
                  {{"kalker", [&] { st.creep = wri::CreepLaw::Kalker; }},
                   {"she", [&] { st.creep = wri::CreepLaw::ShenHedrickElkins; }},
                   {"polach", [&] { st.creep = wri::CreepLaw::Polach; }},
                   {"polach2005", [&] { st.creep = wri::CreepLaw::Polach2005; }},
                   {"none", [&] { st.creep = wri::CreepLaw::None; }}}}},
      {"-tangent", {"-tangent (CTS, perturb, perturbForward, BP or auto)", "CTS, perturb, perturbForward, BP or auto",
                    {{"CTS", [&] { o.tangent = WRITangent::CTS; }}, {"cts", [&] { o.tangent = WRITangent::CTS; }},
                     {"perturb", [&] { o.tangent = WRITangent::Perturb; }},
                     {"perturbForward", [&] { o.tangent = WRITangent::PerturbForward; }},
                     {"BP", [&] { o.tangent = WRITangent::BP; }}, {"bp", [&] { o.tangent = WRITangent::BP; }},
                     {"auto", [&] { o.tangent = WRITangent::Auto; }}}}},
      {"-damping", {"-damping (network or exact)", "network or exact",
                    {{"exact", [&] { o.exactDamping = true; }}, {"network", [] {}}}}},
      {"-connect", {"-connect (window, segments or all)", "window, segments or all",
                    {{"window", [&] { o.connect = WRIConnect::Window; }},
                     {"segments", [&] { o.connect = WRIConnect::Segments; }},
                     {"all", [&] { o.connect = WRIConnect::All; }}}}},
      {"-wheelFileDatum", {"-wheelFileDatum (centre or tread)", "centre or tread",
                           {{"centre", [&] { wheelDatum = "centre"; }}, {"tread", [&] { wheelDatum = "tread"; }}}}},
      {"-railFileDatum", {"-railFileDatum (node or top)", "node or top",
                          {{"node", [&] { railDatum = "node"; }}, {"top", [&] { railDatum = "top"; }}}}},
      {"-fileUnits", {"-fileUnits (mm or m)", "mm or m",
                      {{"mm", [&] { units = "mm"; }}, {"m", [&] { units = "m"; }}}}},
  };
}

std::map<std::string, WRIParse::Number> WRIParse::numberOptions() {
  return {
      {"-v", {&st.V, [](double x) { return x >= 0; }, "-v must be >= 0 (the train speed in m/s)"}},
      {"-r0", {&st.r0, [](double x) { return x > 0; }, "-r0 must be > 0"}},
      {"-E", {&st.E, [](double x) { return x > 0; }, "-E must be > 0"}},
      {"-nu", {&st.nu, [](double x) { return x >= 0 && x < 0.5; }, "-nu must be in [0, 0.5)"}},
      // steel on steel is 0.1-0.6; above 1 is a typing error, not a rail
      {"-mu", {&st.mu, [](double x) { return x > 0 && x <= 1.0; }, "-mu must be in (0, 1] (wheel-rail friction is 0.1-0.6)"}},
      {"-perturbStep", {&o.perturbStep, [](double x) { return x > 0; }, "-perturbStep must be > 0"}},
      {"-railTop", {&st.railTop, {}, ""}},
      {"-railOffset", {&o.railOffset, {}, ""}},
  };
}

std::map<std::string, std::function<void()>> WRIParse::otherOptions() {
  return {
      {"-rail", [&] { spec.rails = a.integerList("-rail node tags"); }},
      {"-wheel", [&] {
         wheelKind = a.str("-wheel (S1002, conical or file)");
         if (wheelKind == "conical") tanGamma = a.number("-wheel conical tanGamma");
         else if (wheelKind == "file") wheelFile = a.str("-wheel file path");
         else if (wheelKind != "S1002") a.fail("-wheel: expected S1002, conical tanGamma or file path, got '" + wheelKind + "'");
       }},
      {"-railProfile", [&] {
         railKind = a.str("-railProfile (UIC60, circle or file)");
         if (railKind == "circle") railRadius = a.number("-railProfile circle radius");
         else if (railKind == "file") railFile = a.str("-railProfile file path");
         else if (railKind != "UIC60") a.fail("-railProfile: expected UIC60, circle radius or file path, got '" + railKind + "'");
       }},
      {"-cant", [&] {
         const double c = a.number("-cant (1:n inclination, 0 for none)");
         if (c < 0) a.fail("-cant must be >= 0 (e.g. 40 for 1:40, 0 for an upright rail)");
         // n of 1:n: below 5 the rail would lean more than 11 degrees (-cant 0.01 is 89 degrees).
         if (c > 0 && c < 5)
           a.fail("-cant " + a.word(static_cast<int>(a.pos()) - 1) + " is an inclination of 1:" +
                  a.word(static_cast<int>(a.pos()) - 1) +
                  "; expected n of 1:n between 5 and any larger value (20 or 40 for standard track), or 0");
         st.cant = c == 0 ? 0.0 : std::atan(1.0 / c);
       }},
      {"-reference", [&] {
         const std::string v = a.str("-reference (CTS, perturb or perturbForward)");
         if (!referenceMode(v, o.reference)) a.fail("-reference: expected CTS, perturb or perturbForward, got '" + v + "'");
       }},
      {"-trainAfter", [&] {
         o.trainAfter = a.integer("-trainAfter (transient steps before training)");
         if (o.trainAfter < 1) a.fail("-trainAfter must be >= 1 (transient steps recorded before training)");
       }},
      {"-train", [&] {
         const std::vector<std::string> w = a.list("-train {wriTrain options}", "-train: expected a list of wriTrain options");
         try {
           const wri::TrainRequest r = wri::parseTrainRequest(w, false);
           if (!r.sampleFiles.empty() || !r.out.empty())
             a.fail("-train: -samples and -out are not used here (samples come from the run, -bp names the output)");
           o.train = r.options;
           o.trainInputs = r.inputs;
         } catch (const std::invalid_argument& e) {
           a.fail(std::string("-train: ") + e.what());
         }
       }},
      {"-window", [&] {
         o.windowSegments = a.integer("-window (rail segments)");
         // the contact's segment, one behind it and at least one ahead
         if (o.windowSegments < 3) a.fail("-window must be >= 3 (rail segments: one behind the contact, its own, one ahead)");
       }},
      {"-fallback", [&] {
         if (a.more() && a.peek() == "off") {
           a.str("-fallback");
           o.fallbackIter = -1;
         } else {
           o.fallbackIter = a.integer("-fallback (off or an iteration count)");
           if (o.fallbackIter < 0)
             a.fail("-fallback: expected off or an iteration count >= 0 (0: redo only failed steps), got " +
                    std::to_string(o.fallbackIter));
         }
       }},
      {"-bp", [&] { bpPath = a.str("-bp network file"); }},
      {"-record", [&] { o.recordFile = a.str("-record file"); }},
      {"-irregularity", [&] {
         const std::string path = a.str("-irregularity file (rows x z y in m)");
         try {
           st.irregularity = sharedFromFile<const wri::RailIrregularity>(path, "", [&] {
             return std::shared_ptr<const wri::RailIrregularity>(wri::loadIrregularityFile(path));
           });
         } catch (const std::exception& e) {
           a.fail(std::string("-irregularity: ") + e.what());
         }
       }},
      {"-fileFlipY", [&] { flipY = true; }},
  };
}

void WRIParse::readOptions() {
  const auto keywords = keywordOptions();
  const auto numbers = numberOptions();
  const auto special = otherOptions();
  while (a.more()) {
    const std::string f = a.str("option");
    if (!f.empty() && f[0] == '-') {
      if (std::find(given.begin(), given.end(), f) != given.end())
        a.fail(f + " is given twice (a second value would silently replace the first)");
      given.push_back(f);
    }
    if (auto k = keywords.find(f); k != keywords.end()) {
      const std::string v = a.str(k->second.prompt);
      const auto& words = k->second.words;
      auto w = std::find_if(words.begin(), words.end(), [&](const auto& x) { return v == x.first; });
      if (w == words.end()) a.fail(f + ": expected " + k->second.expected + ", got '" + v + "'");
      w->second();
    } else if (auto n = numbers.find(f); n != numbers.end()) {
      const double x = a.number(f.c_str());
      if (n->second.ok && !n->second.ok(x)) a.fail(n->second.range);
      *n->second.field = x;
    } else if (auto h = special.find(f); h != special.end()) {
      h->second();
    } else {
      a.fail("unknown option '" + f + "'");
    }
  }
}

// The options that need or exclude others, in the order the errors were always reported.
void WRIParse::checkCombinations() {
  o.railOffsetGiven = has("-railOffset");
  if (spec.rails.size() < 2) a.fail("-rail needs at least two rail node tags, in increasing x");
  // -reference names the tangent a BP step falls back to; with CTS or perturb it would silently
  // replace the tangent asked for.
  if (has("-reference") && !o.usesNetwork())
    a.fail("-reference is used with -tangent BP or -tangent auto (the tangent their fallback uses)");
  if (has("-damping") && !o.usesNetwork())
    a.fail("-damping is used with -tangent BP or -tangent auto (the CTS and perturbation tangents are exact)");
  finishNetwork(a, o, bpPath, has("-trainAfter"), has("-fallback"));
  if (!has("-v")) a.fail("missing -v V (the train speed in m/s; 0 for static use)");
  if (o.staticRolling && !(st.V > 0))
    a.fail("-staticCreep rolling needs -v > 0 (the rolling speed the creepages are measured against)");
  if (o.staticRolling && st.creep == wri::CreepLaw::None)
    a.fail("-staticCreep rolling with -creep none: there are no creep forces to apply");
  if (!has("-side")) a.fail("missing -side left|right");
  if (has("-window") && o.connect != WRIConnect::Window)
    a.fail("-window is used with -connect window");
  // Options for profile files are errors without one (they used to be accepted and ignored).
  const bool anyFile = !wheelFile.empty() || !railFile.empty();
  for (const char* opt : {"-fileUnits", "-fileFlipY"})
    if (!anyFile && has(opt))
      a.fail(std::string(opt) + " applies to profile files (-wheel file, -railProfile file), which are not given");
  if (wheelFile.empty() && !wheelDatum.empty()) a.fail("-wheelFileDatum applies to -wheel file, which is not given");
  if (railFile.empty() && !railDatum.empty()) a.fail("-railFileDatum applies to -railProfile file, which is not given");
}

void WRIParse::makeProfiles() {
  if (wheelKind == "S1002") st.wheel = wri::makeS1002();
  else if (wheelKind == "conical") st.wheel = wri::makeConicalWheel(tanGamma);
  else st.wheel = profileFromFile(a, wheelFile, true, st.r0, st.railTop, units, flipY, wheelDatum);
  if (railKind == "UIC60") st.rail = wri::makeUIC60();
  else if (railKind == "circle") {
    if (!(railRadius > 0)) a.fail("-railProfile circle radius must be > 0");
    st.rail = wri::makeCircleRail(railRadius);
  } else st.rail = profileFromFile(a, railFile, false, st.r0, st.railTop, units, flipY, railDatum);
  if (wheelKind == "file") checkFlangeSide(a, *st.wheel, wheelFile);
  o.standardGauge = wheelKind == "S1002" && railKind == "UIC60";
}

WRISpec parseWRI(OptionWords& a) {
  WRIParse p(a);
  p.spec.wheel = a.integer("wheelNode");
  p.readOptions();
  p.checkCombinations();
  p.makeProfiles();
  for (int r : p.spec.rails)
    if (r == p.spec.wheel)
      a.fail("-rail: the wheel node " + std::to_string(p.spec.wheel) + " is also listed as a rail node");
  return std::move(p.spec);
}

}  // namespace wrisees
