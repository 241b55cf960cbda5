// One WRI parser, two front ends: the words read through Tcl objects (wrisees, tcl/Args) and as
// plain strings (the OpenSees plugin, StringWords) give the same options and the same errors.
#include <gtest/gtest.h>
#include <tcl.h>

#include <string>
#include <vector>

#include "Args.h"
#include "StringWords.h"
#include "WRIOptionParser.h"
#include "wrisees/Error.h"

using namespace wrisees;

namespace {

struct Outcome {
  bool ok = false;
  std::string error;
  WRISpec spec;
};

/// The words as the element command sees them after the tag (Tcl's own word splitting).
std::vector<std::string> splitWords(Tcl_Interp* interp, const std::string& script) {
  int n = 0;
  const char** w = nullptr;
  EXPECT_EQ(Tcl_SplitList(interp, script.c_str(), &n, &w), TCL_OK);
  std::vector<std::string> words(w, w + n);
  Tcl_Free(reinterpret_cast<char*>(w));
  return words;
}

Outcome viaTcl(Tcl_Interp* interp, const std::string& script) {
  std::vector<Tcl_Obj*> objs;
  objs.push_back(Tcl_NewStringObj("cmd", -1));
  for (const std::string& w : splitWords(interp, script)) objs.push_back(Tcl_NewStringObj(w.c_str(), -1));
  for (Tcl_Obj* o : objs) Tcl_IncrRefCount(o);
  Args a(interp, static_cast<int>(objs.size()), objs.data(), "element WRI 7");
  Outcome r;
  try {
    r.spec = parseWRI(a);
    r.ok = true;
  } catch (const std::exception& e) {
    r.error = e.what();
  }
  for (Tcl_Obj* o : objs) Tcl_DecrRefCount(o);
  return r;
}

Outcome viaStrings(Tcl_Interp* interp, const std::string& script) {
  const std::vector<std::string> words = splitWords(interp, script);
  StringWords a(words, "element WRI 7");
  Outcome r;
  try {
    r.spec = parseWRI(a);
    r.ok = true;
  } catch (const InputError& e) {
    r.error = e.what();
  }
  return r;
}

class WRIOptionParser : public ::testing::Test {
 protected:
  void SetUp() override { interp_ = Tcl_CreateInterp(); }
  void TearDown() override { Tcl_DeleteInterp(interp_); }
  Tcl_Interp* interp_ = nullptr;
};

const char* kBase = "101 -rail 1 2 3 4 -v 20 -side left -r0 0.43 -E 2.06e11 -nu 0.296 -mu 0.3 -creep polach";

}  // namespace

TEST_F(WRIOptionParser, SameOptionsFromTclObjectsAndPlainStrings) {
  const std::vector<std::string> cases = {
      kBase,
      std::string(kBase) + " -tangent perturb -perturbStep 1e-7",
      "101 -rail {1 2 3 4} -v 0 -side right -cant 20 -datum nodes",
      "0x65 -rail 1 2 -v 20 -side left -tangent auto -trainAfter 10 -train {-inputs 37 -maxEpochs 5}",
      std::string(kBase) + " -connect segments",
      std::string(kBase) + " -connect window -window 5",
      std::string(kBase) + " -connect all",
  };
  for (const std::string& c : cases) {
    SCOPED_TRACE(c);
    const Outcome t = viaTcl(interp_, c), s = viaStrings(interp_, c);
    ASSERT_TRUE(t.ok) << t.error;
    ASSERT_TRUE(s.ok) << s.error;
    EXPECT_EQ(t.spec.wheel, s.spec.wheel);
    EXPECT_EQ(t.spec.rails, s.spec.rails);
    const WRIOptions &a = t.spec.options, &b = s.spec.options;
    EXPECT_EQ(a.setup.V, b.setup.V);
    EXPECT_EQ(a.setup.side, b.setup.side);
    EXPECT_EQ(a.setup.cant, b.setup.cant);
    EXPECT_EQ(a.setup.r0, b.setup.r0);
    EXPECT_EQ(a.setup.mu, b.setup.mu);
    EXPECT_EQ(a.setup.creep, b.setup.creep);
    EXPECT_EQ(a.tangent, b.tangent);
    EXPECT_EQ(a.perturbStep, b.perturbStep);
    EXPECT_EQ(a.seatOnRail, b.seatOnRail);
    EXPECT_EQ(a.reference, b.reference);
    EXPECT_EQ(a.trainAfter, b.trainAfter);
    EXPECT_EQ(a.trainInputs, b.trainInputs);
    EXPECT_EQ(a.train.maxEpochs, b.train.maxEpochs);
    EXPECT_EQ(a.fallbackIter, b.fallbackIter);
    EXPECT_EQ(a.connect, b.connect);
    EXPECT_EQ(a.windowSegments, b.windowSegments);
  }
  EXPECT_EQ(viaStrings(interp_, "0x65 -rail 1 2 -v 1 -side left").spec.wheel, 101);
  EXPECT_EQ(viaStrings(interp_, std::string(kBase) + " -connect all").spec.options.connect, WRIConnect::All);
  EXPECT_EQ(viaStrings(interp_, std::string(kBase) + " -connect segments").spec.options.connect, WRIConnect::Segments);
  EXPECT_EQ(viaStrings(interp_, kBase).spec.options.connect, WRIConnect::Segments);
  const WRIOptions w = viaStrings(interp_, std::string(kBase) + " -connect window -window 12").spec.options;
  EXPECT_EQ(w.connect, WRIConnect::Window);
  EXPECT_EQ(w.windowSegments, 12);
}

TEST_F(WRIOptionParser, SameErrorTextFromBothFrontEnds) {
  const std::vector<std::string> cases = {
      "101 -rail 1 2 3 -v fast -side left",
      "101 -rail 1 2 3 -v 20 -side up",
      "101 -rail 1 2 3 -v 20",
      "101 -rail 1 -v 20 -side left",
      "1.5 -rail 1 2 -v 20 -side left",
      "101 -rail 1 2 -v 20 -side left -mu Inf",
      "101 -rail 1 2 -v 20 -side left -bogus 3",
      "101 -rail 1 2 -v 20 -side left -fallback 3",
      "101 -rail 1 2 -v 20 -side left -connect some",
      "101 -rail 1 2 -v 20 -side left -connect window -window 2",
      "101 -rail 1 2 -v 20 -side left -connect segments -window 6",
      "101 -rail 1 2 101 -v 20 -side left",
      "101 -rail 1 2 -v 20 -side left -tangent BP",
  };
  for (const std::string& c : cases) {
    SCOPED_TRACE(c);
    const Outcome t = viaTcl(interp_, c), s = viaStrings(interp_, c);
    ASSERT_FALSE(t.ok);
    ASSERT_FALSE(s.ok);
    EXPECT_EQ(t.error, s.error);
    EXPECT_EQ(t.error.rfind("element WRI 7: ", 0), 0u) << t.error;
  }
}

TEST(StringWords, NumbersAsTclReadsThem) {
  int i = 0;
  double d = 0;
  EXPECT_TRUE(StringWords::parseInt("42", i));
  EXPECT_EQ(i, 42);
  EXPECT_TRUE(StringWords::parseInt(" -7 ", i));
  EXPECT_EQ(i, -7);
  EXPECT_TRUE(StringWords::parseInt("0x10", i));
  EXPECT_EQ(i, 16);
  EXPECT_FALSE(StringWords::parseInt("1.0", i));
  EXPECT_FALSE(StringWords::parseInt("12abc", i));
  EXPECT_FALSE(StringWords::parseInt("99999999999", i));
  EXPECT_TRUE(StringWords::parseDouble("2.06e11", d));
  EXPECT_EQ(d, 2.06e11);
  EXPECT_TRUE(StringWords::parseDouble("3", d));
  EXPECT_FALSE(StringWords::parseDouble("1,5", d));
  EXPECT_FALSE(StringWords::parseDouble("", d));
  EXPECT_EQ(StringWords::splitWhite("  -inputs 37\t-epochs  5 "),
            (std::vector<std::string>{"-inputs", "37", "-epochs", "5"}));
}

TEST_F(WRIOptionParser, OneTangentChoice) {
  struct Case {
    const char* words;
    WRITangent tangent;
    wri::TangentMode kernel;
  };
  const std::string base = "101 -rail 1 2 -v 20 -side left ";
  const Case cases[] = {
      {"", WRITangent::CTS, wri::TangentMode::CTS},
      {"-tangent perturb", WRITangent::Perturb, wri::TangentMode::PerturbCentral},
      {"-tangent perturbForward", WRITangent::PerturbForward, wri::TangentMode::PerturbForward},
      {"-tangent auto -trainAfter 5", WRITangent::Auto, wri::TangentMode::CTS},
      {"-tangent auto -trainAfter 5 -reference perturb", WRITangent::Auto, wri::TangentMode::PerturbCentral},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.words);
    const Outcome r = viaStrings(interp_, base + c.words);
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_EQ(r.spec.options.tangent, c.tangent);
    EXPECT_EQ(r.spec.options.kernelMode(), c.kernel);
    EXPECT_EQ(r.spec.options.usesNetwork(), c.tangent == WRITangent::Auto);
  }
  // -reference only names the fallback of a network tangent: with CTS or perturb it would
  // silently replace the tangent asked for.
  for (const char* w : {"-tangent CTS -reference perturb", "-reference perturb", "-tangent perturb -reference CTS"}) {
    const Outcome r = viaStrings(interp_, base + w);
    EXPECT_FALSE(r.ok) << w;
    EXPECT_NE(r.error.find("-reference is used with -tangent BP or -tangent auto"), std::string::npos) << r.error;
  }
  // A repeated option is an error (it used to take the last value silently).
  const Outcome twice = viaStrings(interp_, base + "-tangent perturb -tangent CTS");
  EXPECT_FALSE(twice.ok);
  EXPECT_NE(twice.error.find("-tangent is given twice"), std::string::npos) << twice.error;
  const Outcome mu = viaStrings(interp_, base + "-mu 0.3 -mu 0.25");
  EXPECT_NE(mu.error.find("-mu is given twice"), std::string::npos) << mu.error;
  // Options for profile files without one: errors, and their values are checked anyway.
  for (const char* w : {"-fileFlipY", "-fileUnits mm", "-wheelFileDatum tread", "-railFileDatum top"}) {
    const Outcome r = viaStrings(interp_, base + w);
    EXPECT_FALSE(r.ok) << w;
    EXPECT_NE(r.error.find("not given"), std::string::npos) << r.error;
  }
  EXPECT_NE(viaStrings(interp_, base + "-fileUnits furlongs").error.find("-fileUnits: expected mm or m, got 'furlongs'"),
            std::string::npos);
  EXPECT_NE(viaStrings(interp_, base + "-wheelFileDatum sideways").error.find("expected centre or tread"), std::string::npos);
}
