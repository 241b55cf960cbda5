// BPTS training from recorded WRI samples (paper §2.2, §3.2), shared by `wriTrain`, the
// `wri_train` command-line tool and the element's train-then-switch mode (-tangent auto).
#pragma once
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "BPNetwork.h"
#include "SampleFile.h"

namespace wri {

/// Network input of a state: [u; v] (36) or [u; v; xi] (37, the wheel's local coordinate
/// along the active segment). `x` must have 36 or 37 rows.
void fillNetworkInput(const Vec18& u, const Vec18& v, double xi, Eigen::VectorXd& x);

/// X: samples x inputs; Y: samples x 432 = [dRw/du, dRr/du, dRw/dv, dRr/dv], each 6x18 row-major.
void buildTrainingSet(const std::vector<Sample>& samples, int inputs, Eigen::MatrixXd& X,
                      Eigen::MatrixXd& Y);

/// What a training run measured: per-group MSE (Eq. 9, normalised outputs) and the MAPE
/// (Eq. 10) of the paper's three reported components.
struct TrainingSummary {
  int samples = 0, inputs = 36, hidden = 0, groupsK = 0;
  double seconds = 0;
  std::vector<BPNetwork::GroupReport> groups;  ///< K groups first, then C groups
  /// dRw1/du1, dRr2/du2, dRr4/du16 in percent, over all samples whose true value is not
  /// near zero (|y| > 1e-6 max|y| of the component); the left-out ones are counted.
  double mape[3] = {0, 0, 0};
  int mapeUsed[3] = {0, 0, 0}, mapeSkipped[3] = {0, 0, 0};
  /// Relative Frobenius error of the predicted 12x18 stiffness [dRw/du; dRr/du] and damping
  /// [dRw/dv; dRr/dv] per sample, ||pred - true|| / ||true||: median and 95th percentile.
  /// Unlike the MAPE of single entries it does not blow up where an entry changes sign.
  double blockErrK[2] = {0, 0}, blockErrC[2] = {0, 0};
  /// Smallest / largest validation MSE over the K groups and over the C groups.
  double mseK[2] = {0, 0}, mseC[2] = {0, 0};
};

/// Names and output indices (into the 432 outputs) of the paper's three reported components.
extern const char* const kReportedNames[3];
extern const int kReportedIndex[3];

/// Train with `o.groups` groups for the 216 K outputs and the same split for the 216 C
/// outputs. Throws std::runtime_error on bad data.
BPNetwork trainFromSamples(const std::vector<Sample>& samples, int inputs,
                           const BPNetwork::TrainOptions& o, TrainingSummary* summary = nullptr);

/// The options of `wriTrain` / `wri_train`, parsed from words (shared so that both accept
/// exactly the same syntax); throws std::invalid_argument naming the option and what it needs.
struct TrainRequest {
  std::vector<std::string> sampleFiles;
  std::string out;
  int inputs = 36;
  BPNetwork::TrainOptions options;
};
/// `needFiles` false: -samples and -out are not required (the element's -train options).
TrainRequest parseTrainRequest(const std::vector<std::string>& words, bool needFiles = true);

/// Fill the MAPE and block-error fields of `s` for `net` on `samples` (e.g. another run's).
void measureNetwork(const BPNetwork& net, const std::vector<Sample>& samples, TrainingSummary& s);

/// Multi-line text of a summary (what `wriTrain` and `wri_train` print).
std::string summaryText(const TrainingSummary& s);

}  // namespace wri
