// constraints, numberer, system, test, algorithm, integrator, analysis, analyze, eigen,
// loadConst, setTime, getTime, wipe, wipeAnalysis, remove (OpenSees object lifetimes).
#include <cctype>
#include <cstdio>
#include <cstring>
#include <iostream>

#include "CommandRegistry.h"
#include "Session.h"
#include "wrisees/Error.h"
#include "wrisees/WorkerPool.h"

namespace wrisees {

namespace {

void noMore(Args& a) {
  if (a.more()) a.fail("unexpected argument '" + a.peek() + "'");
}

void cmdConstraints(Session& s, Args& a) {
  std::string type = a.str("handler type");
  HandlerOptions h;
  if (type == "Plain") h.type = HandlerType::Plain;
  else if (type == "Transformation") h.type = HandlerType::Transformation;
  else if (type == "Penalty") {
    h.type = HandlerType::Penalty;
    h.alphaSP = a.number("alphaSP");
    h.alphaMP = a.number("alphaMP");
    if (h.alphaSP <= 0 || h.alphaMP <= 0) a.fail("the penalty factors must be > 0");
  } else if (type == "Lagrange") {
    // docs/commands.md: the constraints are met exactly by elimination (the Transformation
    // method), which is the solution Lagrange multipliers give; OpenSees' multiplier scales
    // only condition its saddle-point system, so they are checked and kept out of the answer.
    h.type = HandlerType::Transformation;
    if (a.more()) {
      const double alphaS = a.number("alphaS"), alphaM = a.more() ? a.number("alphaM") : 1.0;
      if (!(alphaS > 0) || !(alphaM > 0)) a.fail("the multiplier scale factors alphaS, alphaM must be > 0");
    }
  } else {
    a.fail("unknown handler '" + type + "'; expected Plain, Transformation, Penalty or Lagrange");
  }
  noMore(a);
  if (s.analysis)
    std::cerr << "WARNING constraints: the analysis already exists; the new handler takes effect "
                 "after wipeAnalysis (as in OpenSees)\n";
  s.handler = h;
  s.handlerGiven = true;
}

void cmdNumberer(Session& s, Args& a) {
  std::string type = a.str("numberer type");
  if (type == "Plain") s.numberer = NumbererType::Plain;
  else if (type == "RCM" || type == "AMD") s.numberer = NumbererType::RCM;
  else a.fail("unknown numberer '" + type + "'; expected Plain, RCM or AMD");
  if (s.analysis)
    std::cerr << "WARNING numberer: the analysis already exists; the new numberer takes effect "
                 "after wipeAnalysis (as in OpenSees)\n";
}

void cmdSystem(Session& s, Args& a) {
  std::string name = a.str("system type");
  auto solver = makeLinearSolver(name);  // validates the name
  // wrisees' switches (each turns one mechanism of the solve off) and OpenSees' ignored words
  static const struct { const char* word; bool SolverOptions::*field; } kSwitches[] = {
      {"-fullFactor", &SolverOptions::lowRank},
      {"-wholeBlocks", &SolverOptions::subspaces},
      {"-fullIterations", &SolverOptions::condensed},
      {"-denseCapacitance", &SolverOptions::splitCapacitance}};
  SolverOptions options;
  while (a.more()) {
    std::string opt = a.str("option");
    bool known = false;
    for (const auto& sw : kSwitches)
      if (opt == sw.word) {
        options.*sw.field = false;
        known = true;
      }
    if (known) continue;
    if (opt != "p" && opt != "piv" && opt != "-piv" && opt != "-lvalueFact" && opt != "-factLVALUE")
      a.fail("unknown option '" + opt + "'; expected -fullFactor, -wholeBlocks, -fullIterations, -denseCapacitance, -lvalueFact f or -piv");
    if (opt == "-lvalueFact" || opt == "-factLVALUE") a.number("fill factor");
  }
  s.systemName = name;
  s.solverOptions = options;
  if (s.analysis) {
    s.analysis->setSolver(std::move(solver));
    s.analysis->model().setSolverOptions(options);
  }
}

void cmdTest(Session& s, Args& a) {
  std::string type = a.str("test type");
  ConvergenceTest::Kind k;
  if (type == "NormUnbalance") k = ConvergenceTest::Kind::NormUnbalance;
  else if (type == "NormDispIncr") k = ConvergenceTest::Kind::NormDispIncr;
  else if (type == "EnergyIncr") k = ConvergenceTest::Kind::EnergyIncr;
  else a.fail("unsupported test '" + type + "'; expected NormUnbalance, NormDispIncr or EnergyIncr");
  a.setContext("test " + type);
  double tol = a.number("tol");
  int maxIter = a.integer("maxIter");
  int print = a.more() ? a.integer("printFlag") : 0;
  double normType = a.more() ? a.number("normType") : 2.0;
  double maxTol = a.more() ? a.number("maxTol") : 1.7e307;
  noMore(a);
  if (tol < 0) a.fail("tol must be >= 0");
  if (maxIter < 1) a.fail("maxIter must be >= 1");
  auto t = std::make_unique<ConvergenceTest>(k, tol, maxIter, print, normType, maxTol);
  if (s.analysis) s.analysis->setTest(std::move(t));
  else s.test = std::move(t);
}

std::unique_ptr<Algorithm> parseAlgorithm(Args& a) {
  std::string type = a.str("algorithm type");
  a.setContext("algorithm " + type);
  if (type == "Linear") {
    bool initial = false, once = false;
    while (a.more()) {
      std::string f = a.str("option");
      if (f == "-initial") initial = true;
      else if (f == "-factorOnce") once = true;
      else if (f == "-secant") a.fail("-secant is not supported");
      else a.fail("unknown option '" + f + "'");
    }
    return std::make_unique<LinearAlgorithm>(initial, once);
  }
  if (type == "Newton" || type == "ModifiedNewton") {
    auto t = NewtonAlgorithm::Tangent::Current;
    bool once = false;
    double reform = 0.0;
    while (a.more()) {
      std::string f = a.str("option");
      if (f == "-initial") t = NewtonAlgorithm::Tangent::Initial;
      else if (f == "-initialThenCurrent" && type == "Newton") t = NewtonAlgorithm::Tangent::InitialThenCurrent;
      else if (f == "-factorOnce" || f == "-factoronce") once = true;
      else if (f == "-secant") a.fail("-secant is not supported");
      else if (f == "-reformRatio" && type == "ModifiedNewton") {
        // wrisees only (docs/fe-core.md §5, "ModifiedNewton -reformRatio")
        reform = a.number("-reformRatio (a ratio of successive norms in (0, 1))");
        if (!(reform > 0.0 && reform < 1.0))
          a.fail("-reformRatio: expected a ratio of successive norms in (0, 1), got " + a.word(static_cast<int>(a.pos()) - 1));
      } else a.fail("unknown option '" + f + "'");
    }
    if (reform > 0.0 && (t != NewtonAlgorithm::Tangent::Current || once))
      a.fail("-reformRatio re-forms the current tangent: it cannot be combined with -initial or -factorOnce");
    return std::make_unique<NewtonAlgorithm>(t, type == "ModifiedNewton", once, reform);
  }
  if (type == "KrylovNewton") {
    bool iterInit = false, incrInit = false;
    int maxDim = 3;
    while (a.more()) {
      std::string f = a.str("option");
      if (f == "-iterate" || f == "-increment") {
        std::string v = a.str("tangent (current or initial)");
        if (v != "current" && v != "initial") a.fail(f + ": expected current or initial, got '" + v + "'");
        (f == "-iterate" ? iterInit : incrInit) = v == "initial";
      } else if (f == "-maxDim") {
        maxDim = a.integer("-maxDim");
        if (maxDim < 1) a.fail("-maxDim must be >= 1");
      } else a.fail("unknown option '" + f + "'");
    }
    return std::make_unique<KrylovNewtonAlgorithm>(iterInit, incrInit, maxDim);
  }
  if (type == "NewtonLineSearch") {
    auto t = NewtonLineSearchAlgorithm::Type::InitialInterpolated;
    double tol = 0.8, minEta = 0.1, maxEta = 10.0;
    int maxIter = 10;
    bool print = false;
    while (a.more()) {
      std::string f = a.str("option");
      if (f == "-type") {
        std::string v = a.str("-type");
        if (v == "Bisection") t = NewtonLineSearchAlgorithm::Type::Bisection;
        else if (v == "Secant") t = NewtonLineSearchAlgorithm::Type::Secant;
        else if (v == "RegulaFalsi") t = NewtonLineSearchAlgorithm::Type::RegulaFalsi;
        else if (v == "InitialInterpolated") t = NewtonLineSearchAlgorithm::Type::InitialInterpolated;
        else a.fail("-type: expected Bisection, Secant, RegulaFalsi or InitialInterpolated, got '" + v + "'");
      } else if (f == "-tol") tol = a.number("-tol");
      else if (f == "-maxIter") maxIter = a.integer("-maxIter");
      else if (f == "-minEta") minEta = a.number("-minEta");
      else if (f == "-maxEta") maxEta = a.number("-maxEta");
      else if (f == "-pFlag") print = a.integer("-pFlag") != 0;
      else if (a.nextIsNumber() && f.size() > 0) a.fail("unknown option '" + f + "'");
      else a.fail("unknown option '" + f + "'");
    }
    return std::make_unique<NewtonLineSearchAlgorithm>(t, tol, maxIter, minEta, maxEta, print);
  }
  a.fail("unsupported algorithm '" + type +
         "'; expected Linear, Newton, ModifiedNewton, KrylovNewton or NewtonLineSearch");
}

void cmdAlgorithm(Session& s, Args& a) {
  auto alg = parseAlgorithm(a);
  if (s.analysis) s.analysis->setAlgorithm(std::move(alg));
  else s.algorithm = std::move(alg);
}

void cmdIntegrator(Session& s, Args& a) {
  std::string type = a.str("integrator type");
  a.setContext("integrator " + type);
  std::unique_ptr<Integrator> in;
  if (type == "LoadControl") {
    double dl = a.number("dLambda");
    int Jd = 1;
    double mn = dl, mx = dl;
    if (a.remaining() >= 3) {
      Jd = a.integer("Jd");
      mn = a.number("minLambda");
      mx = a.number("maxLambda");
    } else if (a.more()) {
      a.fail("give all three of Jd minLambda maxLambda, or none");
    }
    noMore(a);
    in = std::make_unique<LoadControl>(dl, Jd, mn, mx);
  } else if (type == "Newmark") {
    double g = a.number("gamma"), b = a.number("beta");
    Newmark::Predictor pred = Newmark::Predictor::Kept;
    while (a.more()) {
      if (a.accept("-form")) {
        std::string f = a.str("-form");
        if (f != "D" && f != "d" && f != "displacement")
          a.fail("-form " + f + " is not supported; only the displacement form D");
      } else if (a.accept("-predictor")) {
        // wrisees only (docs/fe-core.md §4): where Newton starts each step
        const std::string p = a.str("-predictor (kept, extrapolated or averaged)");
        if (p == "kept") pred = Newmark::Predictor::Kept;
        else if (p == "extrapolated") pred = Newmark::Predictor::Extrapolated;
        else if (p == "averaged") pred = Newmark::Predictor::Averaged;
        else a.fail("-predictor: expected kept (U of the last step, as OpenSees), extrapolated or averaged, got '" + p + "'");
      } else {
        break;
      }
    }
    noMore(a);
    if (b <= 0) a.fail("beta must be > 0");
    if (g <= 0) a.fail("gamma must be > 0");
    in = std::make_unique<Newmark>(g, b, pred);
  } else {
    a.fail("unsupported integrator '" + type + "'; expected LoadControl or Newmark");
  }
  if (s.analysis) {
    if (s.analysis->isTransient() != in->isTransient())
      a.fail(std::string("a ") + (s.analysis->isTransient() ? "transient" : "static") +
             " analysis exists; use wipeAnalysis before changing to this integrator");
    s.analysis->setIntegrator(std::move(in));
  } else {
    s.integrator = std::move(in);
  }
}

std::unique_ptr<Analysis> makeAnalysis(Session& s, bool transient, bool quiet) {
  HandlerOptions h = s.handler;
  if (!s.handlerGiven && !quiet)
    std::cerr << "WARNING analysis: no ConstraintHandler yet specified, PlainHandler default will be used\n";
  auto an = std::make_unique<Analysis>(s.domain, transient, h, s.numberer);
  an->setSolver(makeLinearSolver(s.systemName.empty() ? "ProfileSPD" : s.systemName));
  an->model().setSolverOptions(s.solverOptions);
  if (s.test) an->setTest(std::move(s.test));
  if (s.algorithm) an->setAlgorithm(std::move(s.algorithm));
  if (s.integrator) {
    if (s.integrator->isTransient() != transient)
      throw CommandError(std::string("analysis: the integrator given is ") +
                         (transient ? "static" : "transient") + "; use " +
                         (transient ? "Newmark" : "LoadControl"));
    an->setIntegrator(std::move(s.integrator));
  }
  return an;
}

void cmdAnalysis(Session& s, Args& a) {
  std::string type = a.str("analysis type");
  bool transient;
  if (type == "Static") transient = false;
  else if (type == "Transient" || type == "VariableTransient") transient = true;
  else a.fail("unsupported analysis '" + type + "'; expected Static or Transient");
  while (a.more()) {
    std::string f = a.str("option");
    if (f == "-numSubLevels" || f == "-numSubSteps") a.integer(f.c_str());
    else a.fail("unknown option '" + f + "'");
  }
  if (s.analysis) {
    if (s.analysis->isTransient() == transient) return;  // OpenSees: no-op
    std::cerr << "WARNING analysis: replacing the existing " << (transient ? "static" : "transient")
              << " analysis\n";
    s.analysis.reset();
  }
  s.analysis = makeAnalysis(s, transient, false);
  s.hookProgress();
}

void cmdAnalyze(Session& s, Args& a) {
  if (!s.analysis) a.fail("no analysis; define one with analysis Static or analysis Transient");
  int n = a.integer("numIncr");
  if (n < 0) a.fail("numIncr must be >= 0");
  double dt = 0.0;
  if (s.analysis->isTransient()) {
    if (!a.more()) a.fail("a transient analysis needs the time step: analyze numIncr dt");
    dt = a.number("dt");
    if (dt <= 0) a.fail("dt must be > 0");
  }
  while (a.more()) {
    std::string w = a.str("option");
    if (w != "-noFlush") a.fail("unexpected argument '" + w + "' (variable time steps are not supported)");
  }
  int rc = s.analysis->analyze(n, dt);
  setResult(a, rc);
}

void cmdEigen(Session& s, Args& a) {
  int n = -1;
  while (a.more()) {
    std::string w = a.peek();
    if (a.nextIsInteger()) {
      n = a.integer("numModes");
      continue;
    }
    a.str("flag");
    std::string f = w[0] == '-' ? w.substr(1) : w;
    if (f != "generalized" && f != "standard" && f != "genBandArpack" && f != "symmBandLapack" &&
        f != "fullGenLapack" && f != "findLargest" && f != "symmBandLapackEigen")
      a.fail("unknown option '" + w + "'");
    if (f == "standard" || f == "findLargest") a.fail(w + " is not supported; only the lowest generalized modes");
  }
  if (n <= 0) a.fail("expected the number of modes (a positive integer)");
  std::vector<double> lam;
  if (s.analysis) {
    lam = s.analysis->eigen(n);
  } else {
    // Unlike OpenSees, no analysis object is kept behind the user's back.
    HandlerOptions h = s.handlerGiven ? s.handler : HandlerOptions{HandlerType::Transformation, 0, 0};
    Analysis an(s.domain, true, h, s.numberer);
    an.setSolver(makeLinearSolver("UmfPack"));
    lam = an.eigen(n);
  }
  setResult(a, lam);
}

// OpenSees' testNorms / testIter: the norms and iteration count of the last step's test.
void cmdTestNorms(Session& s, Args& a) {
  noMore(a);
  ConvergenceTest* t = s.analysis ? s.analysis->test() : nullptr;
  if (!t) a.fail("no analysis with a convergence test");
  setResult(a, t->norms());
}

/// wrisees extension `analysisStats`: a dict of the current analysis' counters (steps,
/// iterations, factorizations, fallbackSteps, abandonedIterations) since it was defined.
void cmdAnalysisStats(Session& s, Args& a) {
  noMore(a);
  if (!s.analysis) a.fail("no analysis defined");
  const AnalysisStats& st = s.analysis->stats();
  Tcl_Obj* d = Tcl_NewDictObj();
  auto put = [&](const char* k, long v) {
    Tcl_DictObjPut(a.interp(), d, Tcl_NewStringObj(k, -1), Tcl_NewLongObj(v));
  };
  put("equations", s.analysis->model().map.numEquations());
  put("steps", st.steps);
  put("iterations", st.iterations);
  put("factorizations", s.analysis->model().factorizations());
  put("fallbackSteps", st.fallbackSteps);
  put("abandonedIterations", st.abandonedIterations);
  const LowRankStats& lr = s.analysis->model().lowRankStats();
  put("lowRankFormations", lr.formations);
  put("linearFactorizations", lr.linearFactorizations);
  put("columnSolves", lr.columnSolves);
  put("lowRankEquations", lr.activeEquations);
  put("capacitanceSize", lr.capacitanceSize);
  put("combinationSolves", lr.combinationSolves);
  put("capacitanceLeaves", lr.capacitanceLeaves);
  put("separatorEquations", lr.separatorEquations);
  put("hierarchicalFormations", lr.hierarchicalFormations);
  put("incrementalResiduals", s.analysis->model().incrementalResiduals());
  put("lazyCommits", s.analysis->model().lazyCommits());
  put("elementPasses", s.analysis->model().elementPasses());
  put("condensedCorrections", s.analysis->model().condensedCorrections());
  put("matrixResiduals", s.analysis->model().matrixResiduals());
  put("subspaceBlocks", lr.subspaceBlocks);
  put("wholeBlocks", lr.wholeBlocks);
  put("shiftedFactorizations", lr.shiftedFactorizations);
  put("lowRankDeclines", lr.declines);
  // The worker team (docs/fe-core.md §5g): its size, and the jobs shared out since the process
  // started (every analysis' and model's together).
  put("workerThreads", WorkerPool::shared().threads());
  put("teamRuns", WorkerPool::shared().sharedRuns());
  Tcl_DictObjPut(a.interp(), d, Tcl_NewStringObj("lowRankLastDecline", -1), Tcl_NewStringObj(lr.lastDecline, -1));
  const TimeBreakdown& tb = s.analysis->model().times;
  auto putD = [&](const char* k, double v) {
    Tcl_DictObjPut(a.interp(), d, Tcl_NewStringObj(k, -1), Tcl_NewDoubleObj(v));
  };
  putD("conditionEstimate", s.analysis->model().lastCondition());
  putD("linearPartCondition", lr.linearCondition);
  putD("elementSeconds", tb.element);
  putD("residualSeconds", tb.residual);
  putD("tangentSeconds", tb.tangent);
  putD("solveSeconds", tb.solve);
  putD("commitSeconds", tb.commit);
  // tangentSeconds' low-rank formations by part (docs/fe-core.md §5b, "Where a formation's time goes")
  putD("blockSeconds", lr.blockSeconds);
  putD("columnSeconds", lr.columnSeconds);
  putD("capacitanceSeconds", lr.capacitanceSeconds);
  Tcl_SetObjResult(a.interp(), d);
}

/// wrisees extension `progress ?-total N? ?-label text? ?-force?` / `progress off`: a progress line
/// for the committed steps of every later `analyze` (docs/commands.md).
void cmdProgress(Session& s, Args& a) {
  if (a.more() && a.peek() == "off") {
    a.str("off");
    noMore(a);
    s.progress.finish();
    return;
  }
  long total = 0;
  std::string label;
  bool force = false;
  while (a.more()) {
    std::string f = a.str("option");
    if (f == "-total") {
      total = static_cast<long>(a.integer64("-total"));
      if (total < 0) a.fail("-total must be >= 0 (0: unknown)");
    } else if (f == "-label") label = a.str("-label");
    else if (f == "-force") force = true;
    else a.fail("unknown option '" + f + "'; expected -total N, -label text, -force or off");
  }
  s.progress.start(total, label, force);
  s.hookProgress();
}

void cmdTestIter(Session& s, Args& a) {
  noMore(a);
  ConvergenceTest* t = s.analysis ? s.analysis->test() : nullptr;
  if (!t) a.fail("no analysis with a convergence test");
  setResult(a, static_cast<int>(t->norms().size()));
}

void cmdLoadConst(Session& s, Args& a) {
  s.domain.setLoadConst();
  if (a.more()) {
    std::string f = a.str("option");
    if (f != "-time") a.fail("unknown option '" + f + "'; expected -time t");
    double t = a.number("-time");
    s.domain.time = s.domain.committedTime = t;
  }
  noMore(a);
}

void cmdSetTime(Session& s, Args& a) {
  double t = a.number("time");  // finite (Args::number)
  noMore(a);
  s.domain.time = s.domain.committedTime = t;
}

/// True for a printf format with exactly one floating-point conversion (flags, width and
/// precision allowed) and no other conversion than "%%" — the only kind getTime may pass on.
bool isOneDoubleFormat(const std::string& f) {
  int conversions = 0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (f[i] != '%') continue;
    if (++i < f.size() && f[i] == '%') continue;
    while (i < f.size() && std::strchr("-+ #0", f[i])) ++i;
    while (i < f.size() && std::isdigit(static_cast<unsigned char>(f[i]))) ++i;
    if (i < f.size() && f[i] == '.') {
      ++i;
      while (i < f.size() && std::isdigit(static_cast<unsigned char>(f[i]))) ++i;
    }
    if (i >= f.size() || !std::strchr("fFeEgGaA", f[i])) return false;
    ++conversions;
  }
  return conversions == 1;
}

void cmdGetTime(Session& s, Args& a) {
  if (a.more()) {
    std::string fmt = a.str("format");
    noMore(a);
    if (!isOneDoubleFormat(fmt) || fmt.size() > 64)
      a.fail("format '" + fmt + "': expected one floating-point conversion such as %.3f or %g");
    char buf[128];
    std::snprintf(buf, sizeof buf, fmt.c_str(), s.domain.committedTime);
    setResultString(a, buf);
    return;
  }
  setResult(a, s.domain.committedTime);
}

void cmdWipe(Session& s, Args& a) {
  noMore(a);
  s.wipe();
}

void cmdWipeAnalysis(Session& s, Args& a) {
  noMore(a);
  s.wipeAnalysis();
}

void cmdRemove(Session& s, Args& a) {
  std::string what = a.str("object type");
  if (what == "element" || what == "ele") s.domain.removeElement(a.integer("element tag"));
  else if (what == "node") s.domain.removeNode(a.integer("node tag"));
  else if (what == "loadPattern" || what == "pattern") s.domain.removePattern(a.integer("pattern tag"));
  else if (what == "timeSeries") {
    int t = a.integer("time series tag");
    if (!s.series.erase(t)) a.fail("time series " + std::to_string(t) + " does not exist");
  } else if (what == "recorders") s.domain.removeRecorders();
  else if (what == "sp" || what == "SPconstraint") {
    int first = a.integer("sp tag or node tag");
    if (a.more()) {
      int dof = a.integer("dof") - 1;
      int pattern = a.more() ? a.integer("pattern tag") : -1;
      // As OpenSees: without a pattern tag only the constraints outside patterns (fix) are
      // searched; where OpenSees then silently removes nothing, the error names the pattern.
      std::vector<int> hit;
      std::string inPatterns;
      for (auto& [t, sp] : s.domain.sps()) {
        if (sp.node != first || sp.dof != dof) continue;
        if (sp.pattern == pattern) hit.push_back(t);
        else if (pattern < 0) inPatterns += (inPatterns.empty() ? "" : ", ") + std::to_string(sp.pattern);
      }
      const std::string where = "node " + std::to_string(first) + " dof " + std::to_string(dof + 1);
      if (hit.empty() && !inPatterns.empty())
        a.fail(where + " has no sp outside load patterns (without a pattern tag, as in OpenSees, only those are "
               "removed); its sp is in pattern " + inPatterns + ": give remove sp " + std::to_string(first) + " " +
               std::to_string(dof + 1) + " <patternTag>");
      if (hit.empty())
        a.fail("no sp constraint on " + where + (pattern < 0 ? "" : " in pattern " + std::to_string(pattern)));
      for (int t : hit) s.domain.removeSP(t);
    } else {
      s.domain.removeSP(first);
    }
  } else if (what == "mp" || what == "MPconstraint") s.domain.removeMP(a.integer("constrained node tag"));
  else a.fail("unknown object type '" + what + "'; expected element, node, loadPattern, timeSeries, recorders, sp or mp");
  noMore(a);
}

}  // namespace

void registerAnalysisCommands(CommandRegistry& r) {
  r.add("constraints", cmdConstraints);
  r.add("numberer", cmdNumberer);
  r.add("system", cmdSystem);
  r.add("test", cmdTest);
  r.add("algorithm", cmdAlgorithm);
  r.add("integrator", cmdIntegrator);
  r.add("analysis", cmdAnalysis);
  r.add("analyze", cmdAnalyze);
  r.add("eigen", cmdEigen);
  r.add("loadConst", cmdLoadConst);
  r.add("testNorms", cmdTestNorms);
  r.add("testIter", cmdTestIter);
  r.add("analysisStats", cmdAnalysisStats);
  r.add("progress", cmdProgress);
  r.add("setTime", cmdSetTime);
  r.add("getTime", cmdGetTime);
  r.add("wipe", cmdWipe);
  r.add("wipeAnalysis", cmdWipeAnalysis);
  r.add("remove", cmdRemove);
}

}  // namespace wrisees
