// A scope's wall time added to a counter: the phase timings of analysisStats (AnalysisModel's
// TimeBreakdown, LowRankSystem's formation parts).
#pragma once
#include <chrono>

namespace wrisees::detail {

/// Adds the scope's wall time to a counter (also when the scope is left by return or throw).
class ScopeTimer {
 public:
  explicit ScopeTimer(double& sink) : sink_(sink), t0_(std::chrono::steady_clock::now()) {}
  ~ScopeTimer() {
    sink_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  }
  ScopeTimer(const ScopeTimer&) = delete;
  ScopeTimer& operator=(const ScopeTimer&) = delete;

 private:
  double& sink_;
  std::chrono::steady_clock::time_point t0_;
};

}  // namespace wrisees::detail
