// The `progress` command's line on stderr for long analyses: steps done, simulated time,
// steps per second and the time left, refreshed in place on a terminal, silent otherwise.
#pragma once
#include <chrono>
#include <string>

namespace wrisees {

class ProgressLine {
 public:
  /// Start counting committed steps toward `total` (0: unknown, no ETA).
  void start(long total, std::string label, bool force);
  /// One committed analysis step at simulated time t.
  void step(double t);
  /// End the line (newline) and stop counting.
  void finish();
  bool active() const { return active_; }
  long steps() const { return done_; }

 private:
  void print(double t, bool last);
  bool active_ = false, show_ = false;
  long total_ = 0, done_ = 0;
  std::string label_;
  std::chrono::steady_clock::time_point t0_, lastPrint_;
};

}  // namespace wrisees
