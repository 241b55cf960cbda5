#include "ProgressLine.h"

#include <unistd.h>

#include <cstdio>

namespace wrisees {

namespace {
constexpr double kRefreshSeconds = 0.25;  // a line redrawn more often only flickers
}

void ProgressLine::start(long total, std::string label, bool force) {
  if (active_) finish();
  active_ = true;
  // Only a terminal gets the line: a log file or a pipe would fill with carriage returns.
  show_ = force || isatty(STDERR_FILENO) != 0;
  total_ = total;
  done_ = 0;
  label_ = std::move(label);
  t0_ = lastPrint_ = std::chrono::steady_clock::now();
}

void ProgressLine::step(double t) {
  if (!active_) return;
  ++done_;
  const auto now = std::chrono::steady_clock::now();
  const bool last = total_ > 0 && done_ >= total_;
  if (show_ && (last || std::chrono::duration<double>(now - lastPrint_).count() >= kRefreshSeconds)) {
    lastPrint_ = now;
    print(t, last);
  }
  if (last) finish();
}

void ProgressLine::print(double t, bool last) {
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  const double rate = wall > 0 ? done_ / wall : 0.0;
  char eta[64] = "";
  if (total_ > 0 && rate > 0)
    std::snprintf(eta, sizeof eta, ", %s %.0f s", last ? "took" : "ETA",
                  last ? wall : (total_ - done_) / rate);
  char totalText[32] = "";
  if (total_ > 0) std::snprintf(totalText, sizeof totalText, "/%ld", total_);
  std::fprintf(stderr, "\r%s%sstep %ld%s, t = %.4f s, %.0f steps/s%s   ", label_.c_str(),
               label_.empty() ? "" : ": ", done_, totalText, t, rate, eta);
  std::fflush(stderr);
}

void ProgressLine::finish() {
  if (active_ && show_ && done_ > 0) std::fputc('\n', stderr);
  active_ = false;
}

}  // namespace wrisees
