// The worker team of WorkerPool.h: a job is published by bumping a generation counter; workers
// spin on it for a short while (the next job of a Newton iteration follows within ~0.1 ms), then
// sleep on a condition variable.
#include "wrisees/WorkerPool.h"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <string>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#define WRISEES_RELAX() _mm_pause()
#else
#define WRISEES_RELAX() std::this_thread::yield()
#endif

namespace wrisees {

namespace {
// How long an idle worker spins before it sleeps: longer than the gap between the two shared
// passes of a Newton iteration and between iterations (a solve, a residual), so that a worker is
// awake when the next job comes, short enough not to hold a core between analyze calls.
constexpr auto kSpin = std::chrono::microseconds(300);

int teamSize() {
  if (const char* s = std::getenv("WRISEES_THREADS")) {
    char* end = nullptr;
    const long v = std::strtol(s, &end, 10);
    if (end != s && *end == '\0' && v >= 1 && v <= 64) return static_cast<int>(v);
    // An environment variable has no command to report to: a bad value keeps one thread.
    return 1;
  }
  const unsigned hw = std::thread::hardware_concurrency();
  return static_cast<int>(std::clamp(hw, 1u, 2u));
}
}  // namespace

WorkerPool& WorkerPool::shared() {
  static WorkerPool pool(teamSize());
  return pool;
}

WorkerPool::WorkerPool(int threads) {
  // Each worker starts from generation 0, not from what it reads when it starts running: a job
  // published before a new thread's first instruction must not be taken for an old one.
  for (int k = 1; k < threads; ++k) workers_.emplace_back([this, k] { workerLoop(0, k); });
}

WorkerPool::~WorkerPool() {
  stop_.store(true);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    generation_.fetch_add(1);
  }
  wake_.notify_all();
  for (std::thread& t : workers_) t.join();
}

void WorkerPool::work(int thread) {
  for (int i; (i = next_.fetch_add(1)) < n_;) task_(ctx_, i, thread);
}

void WorkerPool::run(int n, Task task, void* ctx) {
  ++sharedRuns_;
  n_ = n;
  task_ = task;
  ctx_ = ctx;
  next_.store(0);
  finished_.store(0);
  generation_.fetch_add(1);  // seq_cst: a worker that reads it sees the job above
  if (sleeping_.load() > 0) {
    std::lock_guard<std::mutex> lock(mutex_);
    wake_.notify_all();
  }
  work(0);
  // Every worker leaves work() only when no index is left and its last call has returned.
  const int w = static_cast<int>(workers_.size());
  while (finished_.load() < w) WRISEES_RELAX();
}

void WorkerPool::workerLoop(unsigned seen, int thread) {
  for (;;) {
    auto start = std::chrono::steady_clock::now();
    int spins = 0;
    while (generation_.load() == seen) {
      WRISEES_RELAX();
      if (++spins % 64 != 0 || std::chrono::steady_clock::now() - start < kSpin) continue;
      std::unique_lock<std::mutex> lock(mutex_);
      sleeping_.fetch_add(1);
      // (run() bumps the generation before it reads sleeping_, both seq_cst: a job published
      // while this worker was going to sleep is seen by this predicate or woken by run.)
      wake_.wait(lock, [&] { return generation_.load() != seen; });
      sleeping_.fetch_sub(1);
      start = std::chrono::steady_clock::now();
    }
    seen = generation_.load();
    if (stop_.load()) return;
    work(thread);
    finished_.fetch_add(1);
  }
}

}  // namespace wrisees
