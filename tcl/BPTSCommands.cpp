// `wriTrain`: train the BP-network tangent from recorded WRI samples (paper §2.2, §3.2):
// per-group MSE (Eq. 9) and the MAPE (Eq. 10) of the paper's three reported components.
#include <cmath>
#include <cstdio>

#include "CommandRegistry.h"
#include "Session.h"
#include "wri/BPNetwork.h"
#include "wri/SampleFile.h"

namespace wrisees {

namespace {

void cmdWriTrain(Session&, Args& a) {
  std::vector<std::string> files;
  std::string out;
  wri::BPNetwork::TrainOptions o;
  int inputs = 36;
  while (a.more()) {
    const std::string f = a.str("option");
    if (f == "-samples") {
      while (a.more() && a.peek().rfind("-", 0) != 0) files.push_back(a.str("sample file"));
    } else if (f == "-out") out = a.str("-out network file");
    else if (f == "-hidden") o.hidden = a.integer("-hidden");
    else if (f == "-groups") o.groups = a.integer("-groups");
    else if (f == "-targetMSE") o.targetMSE = a.number("-targetMSE");
    else if (f == "-maxEpochs") o.maxEpochs = a.integer("-maxEpochs");
    else if (f == "-validation") o.validation = a.number("-validation");
    else if (f == "-seed") o.seed = static_cast<unsigned>(a.integer("-seed"));
    else if (f == "-inputs") inputs = a.integer("-inputs");
    else a.fail("unknown option '" + f + "'");
  }
  if (files.empty()) a.fail("missing -samples file ...");
  if (out.empty()) a.fail("missing -out network file");
  if (inputs != 36 && inputs != 37) a.fail("-inputs must be 36 or 37");
  if (o.hidden < 1) a.fail("-hidden must be >= 1");
  if (o.groups < 1 || 216 % o.groups != 0) a.fail("-groups must divide 216 (e.g. 12)");
  if (o.validation < 0 || o.validation >= 0.9) a.fail("-validation must be in [0, 0.9)");
  std::vector<wri::Sample> all;
  for (const std::string& f : files) {
    try {
      auto s = wri::readSamples(f);
      all.insert(all.end(), s.begin(), s.end());
    } catch (const std::exception& e) {
      a.fail(e.what());
    }
  }
  const int n = static_cast<int>(all.size());
  if (n < 10) a.fail("only " + std::to_string(n) + " samples; at least 10 are needed");
  // X = [u; v] (+ xi), Y = [dRw/du, dRr/du, dRw/dv, dRr/dv] row-major (432).
  Eigen::MatrixXd X(n, inputs), Y(n, 432);
  for (int i = 0; i < n; ++i) {
    const wri::Sample& s = all[i];
    X.block(i, 0, 1, 18) = s.u.transpose();
    X.block(i, 18, 1, 18) = s.v.transpose();
    if (inputs == 37) X(i, 36) = s.xi;
    int k = 0;
    for (const wri::Mat6x18* m : {&s.dRw_du, &s.dRr_du, &s.dRw_dv, &s.dRr_dv})
      for (int r = 0; r < 6; ++r)
        for (int c = 0; c < 18; ++c) Y(i, k++) = (*m)(r, c);
  }
  wri::BPNetwork::TrainOptions oo = o;
  oo.groups = 2 * o.groups;  // the same split for the K and the C blocks
  std::vector<wri::BPNetwork::GroupReport> rep;
  wri::BPNetwork net;
  try {
    net = wri::BPNetwork::train(X, Y, oo, &rep);
    net.save(out);
  } catch (const std::exception& e) {
    a.fail(e.what());
  }
  // MAPE (Eq. 10) of dRw1/du1, dRr2/du2, dRr4/du16; near-zero true values (below 1e-6 of the
  // component's largest magnitude) are left out and counted, since |Y - Y'|/|Y| explodes there.
  const int comps[3] = {0 * 18 + 0, 108 + 1 * 18 + 1, 108 + 3 * 18 + 15};
  double mape[3] = {0, 0, 0};
  int used[3] = {0, 0, 0}, skipped[3] = {0, 0, 0};
  Eigen::VectorXd x, y;
  double maxAbs[3] = {0, 0, 0};
  for (int c = 0; c < 3; ++c) maxAbs[c] = Y.col(comps[c]).cwiseAbs().maxCoeff();
  for (int i = 0; i < n; ++i) {
    x = X.row(i).transpose();
    net.evaluate(x, y);
    for (int c = 0; c < 3; ++c) {
      const double t = Y(i, comps[c]);
      if (std::fabs(t) <= 1e-6 * maxAbs[c]) {
        ++skipped[c];
        continue;
      }
      mape[c] += std::fabs((t - y[comps[c]]) / t);
      ++used[c];
    }
  }
  std::fprintf(stderr, "wriTrain: %d samples, %d inputs, %d hidden, %d groups (K) + %d (C)\n", n, inputs,
               o.hidden, o.groups, o.groups);
  Tcl_Obj* mseList = Tcl_NewListObj(0, nullptr);
  for (std::size_t g = 0; g < rep.size(); ++g) {
    std::fprintf(stderr, "  group %2zu (%s): MSE train %.3e validation %.3e, %d iterations\n", g,
                 g < rep.size() / 2 ? "K" : "C", rep[g].trainMSE, rep[g].validationMSE, rep[g].epochs);
    Tcl_ListObjAppendElement(a.interp(), mseList, Tcl_NewDoubleObj(rep[g].validationMSE));
  }
  const char* names[3] = {"dRw1/du1", "dRr2/du2", "dRr4/du16"};
  Tcl_Obj* mapeList = Tcl_NewListObj(0, nullptr);
  for (int c = 0; c < 3; ++c) {
    const double m = used[c] ? 100.0 * mape[c] / used[c] : 0.0;
    std::fprintf(stderr, "  MAPE %-10s %.4f %% (%d samples, %d near-zero left out)\n", names[c], m, used[c],
                 skipped[c]);
    Tcl_ListObjAppendElement(a.interp(), mapeList, Tcl_NewDoubleObj(m));
  }
  Tcl_Obj* res = Tcl_NewListObj(0, nullptr);
  Tcl_ListObjAppendElement(a.interp(), res, Tcl_NewStringObj("samples", -1));
  Tcl_ListObjAppendElement(a.interp(), res, Tcl_NewIntObj(n));
  Tcl_ListObjAppendElement(a.interp(), res, Tcl_NewStringObj("mse", -1));
  Tcl_ListObjAppendElement(a.interp(), res, mseList);
  Tcl_ListObjAppendElement(a.interp(), res, Tcl_NewStringObj("mape", -1));
  Tcl_ListObjAppendElement(a.interp(), res, mapeList);
  Tcl_SetObjResult(a.interp(), res);
}

/// `wriPredict -samples f -bp net -out file <-every 50>`: true and predicted values of
/// dRw1/du1, dRr2/du2, dRr4/du16 (paper Figs. 9-11), one line per kept sample.
void cmdWriPredict(Session&, Args& a) {
  std::string samples, netFile, out;
  int every = 50;
  while (a.more()) {
    const std::string f = a.str("option");
    if (f == "-samples") samples = a.str("-samples file");
    else if (f == "-bp") netFile = a.str("-bp network file");
    else if (f == "-out") out = a.str("-out file");
    else if (f == "-every") every = a.integer("-every");
    else a.fail("unknown option '" + f + "'");
  }
  if (samples.empty() || netFile.empty() || out.empty()) a.fail("needs -samples, -bp and -out");
  if (every < 1) a.fail("-every must be >= 1");
  std::vector<wri::Sample> all;
  wri::BPNetwork net;
  try {
    all = wri::readSamples(samples);
    net = wri::BPNetwork::load(netFile);
  } catch (const std::exception& e) {
    a.fail(e.what());
  }
  std::FILE* f = std::fopen(out.c_str(), "w");
  if (!f) a.fail("cannot write '" + out + "'");
  std::fprintf(f, "# sample true_dRw1du1 bp_dRw1du1 true_dRr2du2 bp_dRr2du2 true_dRr4du16 bp_dRr4du16\n");
  Eigen::VectorXd x(net.inputs()), y;
  for (std::size_t i = 0; i < all.size(); i += every) {
    const wri::Sample& s = all[i];
    x.head<18>() = s.u;
    x.segment<18>(18) = s.v;
    if (net.inputs() == 37) x[36] = s.xi;
    net.evaluate(x, y);
    std::fprintf(f, "%zu %.9g %.9g %.9g %.9g %.9g %.9g\n", i, s.dRw_du(0, 0), y[0], s.dRr_du(1, 1),
                 y[108 + 19], s.dRr_du(3, 15), y[108 + 3 * 18 + 15]);
  }
  std::fclose(f);
  setResult(a, static_cast<int>((all.size() + every - 1) / every));
}

}  // namespace

void registerBPTSCommands(CommandRegistry& r) {
  r.add("wriTrain", cmdWriTrain);
  r.add("wriPredict", cmdWriPredict);
}

}  // namespace wrisees
