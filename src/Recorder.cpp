#include "wrisees/Recorder.h"

#include <charconv>

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "wrisees/Domain.h"
#include "wrisees/Error.h"
#include "wrisees/Reactions.h"

namespace wrisees {

FileRecorder::FileRecorder(RecorderOutput out) : out_(std::move(out)) {
  if (out_.file.empty()) return;
  fd_ = openFile(true);
  if (out_.closeOnWrite) {
    ::close(fd_);
    fd_ = -1;
  }
}

FileRecorder::~FileRecorder() {
  if (fd_ >= 0) ::close(fd_);
}

int FileRecorder::openFile(bool truncate) const {
  const int fd = ::open(out_.file.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC | (truncate ? O_TRUNC : O_APPEND), 0644);
  if (fd < 0)
    throw InputError("recorder: cannot open file '" + out_.file + "' for writing: " + std::strerror(errno));
  return fd;
}

void FileRecorder::append(double v) {
  // The text of std::ostream with setprecision(p): %.{p}g, or %.{p}e with -scientific.
  // std::to_chars with a precision is specified as printf's %.*g / %.*e in the C locale (the
  // same text, NaN and infinities too; checked on 24 million values) and takes half the time:
  // the recorders of an eight-car train write ~2 000 numbers a step.
  char buf[64];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v,
                                       out_.scientific ? std::chars_format::scientific : std::chars_format::general,
                                       out_.precision);
  if (ec == std::errc{}) {
    line_.append(buf, static_cast<std::size_t>(end - buf));
    return;
  }
  // More than 64 characters (a -precision of ~50 or more): printf's text, formatted straight
  // into the line, never cut short.
  const char* fmt = out_.scientific ? "%.*e" : "%.*g";
  const int n = std::snprintf(nullptr, 0, fmt, out_.precision, v);
  if (n < 0) throw InputError("recorder: cannot format a value for '" + out_.file + "'");
  const std::size_t at = line_.size();
  line_.resize(at + static_cast<std::size_t>(n) + 1);
  std::snprintf(&line_[at], static_cast<std::size_t>(n) + 1, fmt, out_.precision, v);
  line_.resize(at + static_cast<std::size_t>(n));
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
  line_.clear();
  bool first = true;
  if (out_.echoTime) {
    append(time);
    first = false;
  }
  for (double v : values) {
    if (!first) line_.push_back(out_.separator);
    append(v);
    first = false;
  }
  line_.push_back('\n');
  const int fd = out_.closeOnWrite ? openFile(false) : fd_;
  const char* p = line_.data();
  std::size_t left = line_.size();
  while (left > 0) {
    const ssize_t w = ::write(fd, p, left);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) {
      const int err = errno;
      if (out_.closeOnWrite) ::close(fd);
      throw InputError("recorder: writing '" + out_.file + "' failed: " +
                       (w < 0 ? std::strerror(err) : "nothing written"));
    }
    p += w;
    left -= static_cast<std::size_t>(w);
  }
  if (out_.closeOnWrite) ::close(fd);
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
    d.syncElementsFor(*e);
    buf_.clear();
    if (e->response(args_, buf_)) row_.insert(row_.end(), buf_.begin(), buf_.end());
  }
  writeRow(time, row_);
}

}  // namespace wrisees
