// Node and element recorders writing OpenSees' plain-text format (one line per
// committed step, values separated by one space, default 6 significant digits).
#pragma once
#include <fstream>
#include <memory>
#include <string>
#include <vector>

namespace wrisees {

class Domain;

class Recorder {
 public:
  virtual ~Recorder() = default;
  int tag = 0;
  /// Called after every committed step.
  virtual void record(Domain& d, double time) = 0;
  virtual void flush() = 0;
};

struct RecorderOutput {
  std::string file;
  char separator = ' ';
  int precision = 6;
  bool scientific = false;
  bool echoTime = false;
  double deltaT = 0.0;
  bool closeOnWrite = false;
};

/// Shared file handling: opens (truncates) at the first record, formats rows.
class FileRecorder : public Recorder {
 public:
  explicit FileRecorder(RecorderOutput out) : out_(std::move(out)) {}
  void flush() override;

 protected:
  bool due(double time);
  void writeRow(double time, const std::vector<double>& values);

  RecorderOutput out_;
  std::ofstream stream_;
  bool opened_ = false;
  double nextTime_ = 0.0;
  std::vector<double> row_;
};

class NodeRecorder : public FileRecorder {
 public:
  enum class Quantity { Disp, Vel, Accel, IncrDisp, Reaction, ReactionIncInertia, Eigen };
  NodeRecorder(RecorderOutput out, std::vector<int> nodes, std::vector<int> dofs, Quantity q,
               int mode);
  void record(Domain& d, double time) override;

 private:
  std::vector<int> nodes_, dofs_;
  Quantity q_;
  int mode_;
  std::vector<double> lastDisp_;
};

class ElementRecorder : public FileRecorder {
 public:
  ElementRecorder(RecorderOutput out, std::vector<int> elements, std::vector<std::string> args);
  void record(Domain& d, double time) override;

 private:
  std::vector<int> elements_;
  std::vector<std::string> args_;
  std::vector<double> buf_;
};

}  // namespace wrisees
