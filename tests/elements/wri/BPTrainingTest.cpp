// The shared wriTrain / wri_train option parser and the training set layout.
#include "wri/BPTraining.h"

#include <gtest/gtest.h>

using namespace wri;

TEST(BPTraining, ParsesTheWriTrainOptions) {
  const TrainRequest r = parseTrainRequest({"-samples", "a", "b", "-out", "net", "-hidden", "30", "-groups", "24",
                                            "-targetMSE", "1e-4", "-maxEpochs", "50", "-validation", "0.2",
                                            "-seed", "9", "-inputs", "37", "-threads", "1"});
  EXPECT_EQ(r.sampleFiles, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(r.out, "net");
  EXPECT_EQ(r.options.hidden, 30);
  EXPECT_EQ(r.options.groups, 24);
  EXPECT_DOUBLE_EQ(r.options.targetMSE, 1e-4);
  EXPECT_EQ(r.options.maxEpochs, 50);
  EXPECT_DOUBLE_EQ(r.options.validation, 0.2);
  EXPECT_EQ(r.options.seed, 9u);
  EXPECT_EQ(r.inputs, 37);
  EXPECT_EQ(r.options.threads, 1);
}

TEST(BPTraining, RejectsBadOptionsWithTheirNames) {
  auto message = [](std::vector<std::string> w, bool files = true) {
    try {
      parseTrainRequest(w, files);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message({"-out", "n"}), "missing -samples file ...");
  EXPECT_EQ(message({"-samples", "a"}), "missing -out network file");
  EXPECT_EQ(message({"-samples", "a", "-out", "n", "-groups", "7"}), "-groups must divide 216 (e.g. 12)");
  EXPECT_EQ(message({"-samples", "a", "-out", "n", "-inputs", "38"}), "-inputs must be 36 or 37");
  EXPECT_EQ(message({"-hidden", "x"}, false), "-hidden: expected an integer, got 'x'");
  EXPECT_EQ(message({"-hidden"}, false), "-hidden: missing value");
  EXPECT_EQ(message({"-bogus"}, false), "unknown option '-bogus'");
  EXPECT_EQ(message({"-hidden", "5"}, false), "no error");
}

TEST(BPTraining, TrainingSetRowsAreInputsAndTheFourTangentBlocks) {
  Sample s;
  for (int i = 0; i < 18; ++i) {
    s.u[i] = i;
    s.v[i] = 100 + i;
  }
  s.xi = 0.25;
  s.dRw_du.setConstant(1);
  s.dRr_du.setConstant(2);
  s.dRw_dv.setConstant(3);
  s.dRr_dv.setConstant(4);
  s.dRr_du(1, 1) = 7;
  s.dRr_du(3, 15) = 8;
  Eigen::MatrixXd X, Y;
  buildTrainingSet({s}, 37, X, Y);
  ASSERT_EQ(X.cols(), 37);
  ASSERT_EQ(Y.cols(), 432);
  EXPECT_EQ(X(0, 5), 5);
  EXPECT_EQ(X(0, 20), 102);
  EXPECT_EQ(X(0, 36), 0.25);
  EXPECT_EQ(Y(0, 0), 1);
  EXPECT_EQ(Y(0, 108), 2);
  EXPECT_EQ(Y(0, 216), 3);
  EXPECT_EQ(Y(0, 431), 4);
  EXPECT_EQ(Y(0, kReportedIndex[1]), 7);
  EXPECT_EQ(Y(0, kReportedIndex[2]), 8);
}
