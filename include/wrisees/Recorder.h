// Node and element recorders writing OpenSees' plain-text format (one line per
// committed step, values separated by one space, default 6 significant digits). Each line goes
// to the file in one write when its step is committed: a file holds whole lines up to the last
// committed step even after an error, SIGTERM or SIGKILL (docs/commands.md, recorder).
#pragma once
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

/// Shared file handling: the file is created (truncated) with the recorder, so a path that
/// cannot be written is an error of the `recorder` command; rows are formatted into a buffer and
/// written whole, unbuffered; a failed write (disk full) is an error naming the file.
class FileRecorder : public Recorder {
 public:
  explicit FileRecorder(RecorderOutput out);
  ~FileRecorder() override;
  FileRecorder(const FileRecorder&) = delete;
  FileRecorder& operator=(const FileRecorder&) = delete;
  void flush() override {}

 protected:
  bool due(double time);
  void writeRow(double time, const std::vector<double>& values);

  RecorderOutput out_;
  int fd_ = -1;
  double nextTime_ = 0.0;
  std::vector<double> row_;
  std::string line_;

 private:
  void append(double v);
  int openFile(bool truncate) const;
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
