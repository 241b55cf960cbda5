#include "wrisees/Recorder.h"

#include <iomanip>

#include "wrisees/Domain.h"
#include "wrisees/Error.h"
#include "wrisees/Reactions.h"

namespace wrisees {

void FileRecorder::flush() {
  if (opened_) stream_.flush();
}

bool FileRecorder::due(double time) {
  if (out_.deltaT <= 0.0) return true;
  // OpenSees: record when t - t_next >= -dT * 1e-5, then t_next = t + dT.
  if (time - nextTime_ >= -out_.deltaT * 1e-5) {
    nextTime_ = time + out_.deltaT;
    return true;
  }
  return false;
}

void FileRecorder::writeRow(double time, const std::vector<double>& values) {
  if (out_.file.empty()) return;
  if (!opened_) {
    stream_.open(out_.file, std::ios::out | std::ios::trunc);
    if (!stream_) throw InputError("recorder: cannot open file '" + out_.file + "' for writing");
    opened_ = true;
    stream_ << std::setprecision(out_.precision);
    if (out_.scientific) stream_ << std::scientific;
  } else if (out_.closeOnWrite && !stream_.is_open()) {
    stream_.open(out_.file, std::ios::out | std::ios::app);
    stream_ << std::setprecision(out_.precision);
    if (out_.scientific) stream_ << std::scientific;
  }
  bool first = true;
  if (out_.echoTime) {
    stream_ << time;
    first = false;
  }
  for (double v : values) {
    if (!first) stream_ << out_.separator;
    stream_ << v;
    first = false;
  }
  stream_ << '\n';
  if (out_.closeOnWrite) stream_.close();
}

NodeRecorder::NodeRecorder(RecorderOutput out, std::vector<int> nodes, std::vector<int> dofs,
                           Quantity q, int mode)
    : FileRecorder(std::move(out)), nodes_(std::move(nodes)), dofs_(std::move(dofs)), q_(q),
      mode_(mode) {}

void NodeRecorder::record(Domain& d, double time) {
  if (!due(time)) return;
  if (q_ == Quantity::Reaction) computeReactions(d, ReactionMode::Static);
  if (q_ == Quantity::ReactionIncInertia) computeReactions(d, ReactionMode::IncInertia);
  row_.clear();
  std::size_t k = 0;
  if (q_ == Quantity::IncrDisp && lastDisp_.empty()) lastDisp_.assign(nodes_.size() * dofs_.size(), 0.0);
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    Node* n = d.node(nodes_[i]);
    if (!n) continue;  // as OpenSees: missing nodes are dropped
    for (int dof : dofs_) {
      double v = 0.0;
      if (dof < n->ndf()) {
        switch (q_) {
          case Quantity::Disp: v = n->commitDisp[dof]; break;
          case Quantity::Vel: v = n->commitVel[dof]; break;
          case Quantity::Accel: v = n->commitAccel[dof]; break;
          case Quantity::IncrDisp: {
            double& last = lastDisp_[k];
            v = n->commitDisp[dof] - last;
            last = n->commitDisp[dof];
            break;
          }
          case Quantity::Reaction:
          case Quantity::ReactionIncInertia: v = n->reaction[dof]; break;
          case Quantity::Eigen:
            v = mode_ - 1 < n->eigenvectors.cols() ? n->eigenvectors(dof, mode_ - 1) : 0.0;
            break;
        }
      }
      row_.push_back(v);
      ++k;
    }
  }
  writeRow(time, row_);
}

ElementRecorder::ElementRecorder(RecorderOutput out, std::vector<int> elements,
                                 std::vector<std::string> args)
    : FileRecorder(std::move(out)), elements_(std::move(elements)), args_(std::move(args)) {}

void ElementRecorder::record(Domain& d, double time) {
  if (!due(time)) return;
  row_.clear();
  for (int tag : elements_) {
    Element* e = d.element(tag);
    if (!e) continue;
    buf_.clear();
    if (e->response(args_, buf_)) row_.insert(row_.end(), buf_.begin(), buf_.end());
  }
  writeRow(time, row_);
}

}  // namespace wrisees
