#include "BPTraining.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace wri {

const char* const kReportedNames[3] = {"dRw1/du1", "dRr2/du2", "dRr4/du16"};
const int kReportedIndex[3] = {0 * 18 + 0, 108 + 1 * 18 + 1, 108 + 3 * 18 + 15};

void fillNetworkInput(const Vec18& u, const Vec18& v, double xi, Eigen::VectorXd& x) {
  x.head<18>() = u;
  x.segment<18>(18) = v;
  if (x.size() == 37) x[36] = xi;
}

void buildTrainingSet(const std::vector<Sample>& samples, int inputs, Eigen::MatrixXd& X,
                      Eigen::MatrixXd& Y) {
  if (inputs != 36 && inputs != 37) throw std::runtime_error("inputs must be 36 or 37");
  const int n = static_cast<int>(samples.size());
  X.resize(n, inputs);
  Y.resize(n, 432);
  Eigen::VectorXd x(inputs);
  for (int i = 0; i < n; ++i) {
    const Sample& s = samples[i];
    fillNetworkInput(s.u, s.v, s.xi, x);
    X.row(i) = x.transpose();
    int k = 0;
    for (const Mat6x18* m : {&s.dRw_du, &s.dRr_du, &s.dRw_dv, &s.dRr_dv})
      for (int r = 0; r < 6; ++r)
        for (int c = 0; c < 18; ++c) Y(i, k++) = (*m)(r, c);
  }
}

BPNetwork trainFromSamples(const std::vector<Sample>& samples, int inputs,
                           const BPNetwork::TrainOptions& o, TrainingSummary* summary) {
  const auto t0 = std::chrono::steady_clock::now();
  const int n = static_cast<int>(samples.size());
  if (n < 10) throw std::runtime_error("only " + std::to_string(n) + " samples; at least 10 are needed");
  if (o.groups < 1 || 216 % o.groups != 0)
    throw std::runtime_error("groups must divide 216 (e.g. 12), got " + std::to_string(o.groups));
  Eigen::MatrixXd X, Y;
  buildTrainingSet(samples, inputs, X, Y);
  BPNetwork::TrainOptions oo = o;
  oo.groups = 2 * o.groups;  // the same split for the K and the C blocks
  std::vector<BPNetwork::GroupReport> rep;
  std::vector<Eigen::VectorXd> weights;
  if (o.relativeLoss) {
    // w_i = (median norm / norm_i)^2 of the sample's K block (K groups) or C block (C groups),
    // the norm floored at 1e-3 of the median so that lift-off-like samples stay bounded.
    Eigen::VectorXd wK(n), wC(n);
    for (int half = 0; half < 2; ++half) {
      Eigen::VectorXd& w = half ? wC : wK;
      for (int i = 0; i < n; ++i) w[i] = Y.row(i).segment(216 * half, 216).norm();
      std::vector<double> sorted(w.data(), w.data() + n);
      std::nth_element(sorted.begin(), sorted.begin() + n / 2, sorted.end());
      const double med = std::max(sorted[n / 2], 1e-300);
      for (int i = 0; i < n; ++i) {
        const double r = med / std::max(w[i], 1e-3 * med);
        w[i] = r * r;
      }
    }
    for (int g = 0; g < oo.groups; ++g) weights.push_back(g < o.groups ? wK : wC);
  }
  BPNetwork net = BPNetwork::train(X, Y, oo, &rep, o.relativeLoss ? &weights : nullptr);
  if (!summary) return net;
  TrainingSummary& s = *summary;
  s = TrainingSummary{};
  s.samples = n;
  s.inputs = inputs;
  s.hidden = o.hidden;
  s.groupsK = o.groups;
  s.groups = rep;
  s.mseK[0] = s.mseC[0] = 1e300;
  for (std::size_t g = 0; g < rep.size(); ++g) {
    double* m = g < rep.size() / 2 ? s.mseK : s.mseC;
    m[0] = std::min(m[0], rep[g].validationMSE);
    m[1] = std::max(m[1], rep[g].validationMSE);
  }
  measureNetwork(net, samples, s);
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return net;
}

namespace {

double toNumber(const std::string& opt, const std::string& w) {
  char* end = nullptr;
  const double v = std::strtod(w.c_str(), &end);
  if (w.empty() || *end != '\0' || !std::isfinite(v))
    throw std::invalid_argument(opt + ": expected a number, got '" + w + "'");
  return v;
}

int toInteger(const std::string& opt, const std::string& w) {
  char* end = nullptr;
  const long v = std::strtol(w.c_str(), &end, 10);
  if (w.empty() || *end != '\0' || v < -2147483647L || v > 2147483647L)
    throw std::invalid_argument(opt + ": expected an integer, got '" + w + "'");
  return static_cast<int>(v);
}

}  // namespace

TrainRequest parseTrainRequest(const std::vector<std::string>& words, bool needFiles) {
  TrainRequest r;
  BPNetwork::TrainOptions& o = r.options;
  std::size_t i = 0;
  auto value = [&](const std::string& opt) -> const std::string& {
    if (i >= words.size()) throw std::invalid_argument(opt + ": missing value");
    return words[i++];
  };
  while (i < words.size()) {
    const std::string f = words[i++];
    if (f == "-samples") {
      while (i < words.size() && words[i].rfind("-", 0) != 0) r.sampleFiles.push_back(words[i++]);
      if (r.sampleFiles.empty()) throw std::invalid_argument("-samples: expected one or more sample files");
    } else if (f == "-out") r.out = value(f);
    else if (f == "-hidden") o.hidden = toInteger(f, value(f));
    else if (f == "-groups") o.groups = toInteger(f, value(f));
    else if (f == "-targetMSE") o.targetMSE = toNumber(f, value(f));
    else if (f == "-maxEpochs") o.maxEpochs = toInteger(f, value(f));
    else if (f == "-validation") o.validation = toNumber(f, value(f));
    else if (f == "-seed") o.seed = static_cast<unsigned>(toInteger(f, value(f)));
    else if (f == "-inputs") r.inputs = toInteger(f, value(f));
    else if (f == "-threads") o.threads = toInteger(f, value(f));
    else if (f == "-loss") {
      const std::string v = value(f);
      if (v == "mse") o.relativeLoss = false;
      else if (v == "relative") o.relativeLoss = true;
      else throw std::invalid_argument("-loss: expected mse or relative, got '" + v + "'");
    }
    else throw std::invalid_argument("unknown option '" + f + "'");
  }
  if (needFiles && r.sampleFiles.empty()) throw std::invalid_argument("missing -samples file ...");
  if (needFiles && r.out.empty()) throw std::invalid_argument("missing -out network file");
  if (r.inputs != 36 && r.inputs != 37) throw std::invalid_argument("-inputs must be 36 or 37");
  if (o.hidden < 1) throw std::invalid_argument("-hidden must be >= 1");
  if (o.groups < 1 || 216 % o.groups != 0) throw std::invalid_argument("-groups must divide 216 (e.g. 12)");
  if (o.maxEpochs < 0) throw std::invalid_argument("-maxEpochs must be >= 0");
  if (!(o.targetMSE >= 0)) throw std::invalid_argument("-targetMSE must be >= 0");
  if (o.validation < 0 || o.validation >= 0.9) throw std::invalid_argument("-validation must be in [0, 0.9)");
  if (o.threads < 0) throw std::invalid_argument("-threads must be >= 0 (0: one per core)");
  return r;
}

void measureNetwork(const BPNetwork& net, const std::vector<Sample>& samples, TrainingSummary& s) {
  const int n = static_cast<int>(samples.size());
  if (n == 0) throw std::runtime_error("no samples to measure the network on");
  Eigen::MatrixXd X, Y;
  buildTrainingSet(samples, net.inputs(), X, Y);
  if (net.outputs() != 432) throw std::runtime_error("the network has " + std::to_string(net.outputs()) + " outputs; measuring needs 432");
  s.samples = n;
  s.inputs = net.inputs();
  for (int c = 0; c < 3; ++c) s.mapeUsed[c] = s.mapeSkipped[c] = 0;
  const int inputs = net.inputs();
  // MAPE (Eq. 10): true values near zero (below 1e-6 of the component's largest magnitude)
  // are left out and counted, since |Y - Y'|/|Y| is unbounded there.
  double maxAbs[3];
  for (int c = 0; c < 3; ++c) maxAbs[c] = Y.col(kReportedIndex[c]).cwiseAbs().maxCoeff();
  double sum[3] = {0, 0, 0};
  Eigen::VectorXd x(inputs), y;
  std::vector<double> errK(n), errC(n);
  for (int i = 0; i < n; ++i) {
    x = X.row(i).transpose();
    net.evaluate(x, y);
    const double nk = Y.row(i).head(216).norm(), nc = Y.row(i).tail(216).norm();
    errK[i] = nk > 0 ? (y.head(216) - Y.row(i).head(216).transpose()).norm() / nk : 0.0;
    errC[i] = nc > 0 ? (y.tail(216) - Y.row(i).tail(216).transpose()).norm() / nc : 0.0;
    for (int c = 0; c < 3; ++c) {
      const double t = Y(i, kReportedIndex[c]);
      if (std::fabs(t) <= 1e-6 * maxAbs[c]) {
        ++s.mapeSkipped[c];
        continue;
      }
      sum[c] += std::fabs((t - y[kReportedIndex[c]]) / t);
      ++s.mapeUsed[c];
    }
  }
  for (int c = 0; c < 3; ++c) s.mape[c] = s.mapeUsed[c] ? 100.0 * sum[c] / s.mapeUsed[c] : 0.0;
  auto quantiles = [](std::vector<double>& v, double* q) {
    std::sort(v.begin(), v.end());
    q[0] = v[v.size() / 2];
    q[1] = v[std::min(v.size() - 1, static_cast<std::size_t>(0.95 * v.size()))];
  };
  quantiles(errK, s.blockErrK);
  quantiles(errC, s.blockErrC);
}

std::string summaryText(const TrainingSummary& s) {
  std::string out;
  char line[256];
  std::snprintf(line, sizeof line, "wriTrain: %d samples, %d inputs, %d hidden, %d groups (K) + %d (C), %.1f s\n",
                s.samples, s.inputs, s.hidden, s.groupsK, s.groupsK, s.seconds);
  out += line;
  for (std::size_t g = 0; g < s.groups.size(); ++g) {
    std::snprintf(line, sizeof line, "  group %2zu (%s): MSE train %.3e validation %.3e, %d iterations\n", g,
                  g < s.groups.size() / 2 ? "K" : "C", s.groups[g].trainMSE, s.groups[g].validationMSE,
                  s.groups[g].epochs);
    out += line;
  }
  std::snprintf(line, sizeof line,
                "  relative error of the tangent blocks: K median %.3e, 95%% %.3e; C median %.3e, 95%% %.3e\n",
                s.blockErrK[0], s.blockErrK[1], s.blockErrC[0], s.blockErrC[1]);
  out += line;
  for (int c = 0; c < 3; ++c) {
    std::snprintf(line, sizeof line, "  MAPE %-10s %.4f %% (%d samples, %d near-zero left out)\n", kReportedNames[c],
                  s.mape[c], s.mapeUsed[c], s.mapeSkipped[c]);
    out += line;
  }
  return out;
}

}  // namespace wri
