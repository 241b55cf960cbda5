// The worker team of WorkerPool.h: a job is published as a new generation in the ticket; idle
// workers spin on it for a short while (the next job of a Newton iteration follows within
// ~0.1 ms), yielding after the first microseconds, then sleep on a condition variable.
#include "wrisees/WorkerPool.h"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <stdexcept>
#include <string>
#ifdef __linux__
#include <sched.h>
#endif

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
  // The CPUs this process may run on (a Slurm task with --cpus-per-task=1, taskset), not the
  // machine's: a second thread on a process bound to one CPU only waits for the first.
  unsigned cpus = std::thread::hardware_concurrency();
#ifdef __linux__
  cpu_set_t set;
  if (sched_getaffinity(0, sizeof set, &set) == 0) cpus = static_cast<unsigned>(CPU_COUNT(&set));
#endif
  return static_cast<int>(std::clamp(cpus, 1u, 2u));
}
}  // namespace

WorkerPool& WorkerPool::shared() {
  static WorkerPool pool(teamSize());
  return pool;
}

WorkerPool::WorkerPool(int threads) {
  for (int k = 1; k < threads; ++k) workers_.emplace_back([this, k] { workerLoop(k); });
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_.store(true);
  }
  wake_.notify_all();
  for (std::thread& t : workers_) t.join();
}

void WorkerPool::work(unsigned job, int thread) {
  // The job's fields are read after its generation was seen; if the job has been closed or
  // replaced since, the claim below fails (the ticket is no longer gen | i with i < n).
  const int n = n_.load();
  const Task task = task_.load();
  void* const ctx = ctx_.load();
  std::uint64_t t = ticket_.load();
  while ((t >> 32) == job && (t & 0xffffffffu) < static_cast<std::uint64_t>(n)) {
    if (!ticket_.compare_exchange_weak(t, t + 1)) continue;  // t reloaded
    task(ctx, static_cast<int>(t & 0xffffffffu), thread);
    done_.fetch_add(1);
    t = ticket_.load();
  }
}

void WorkerPool::run(int n, Task task, void* ctx) {
  // A job published from inside a job would replace the running one's ticket under its workers.
  if (running_.exchange(true)) throw std::logic_error("WorkerPool: forEach called inside a job of the team");
  ++sharedRuns_;
  const unsigned job = ++generation_;
  n_.store(n);
  task_.store(task);
  ctx_.store(ctx);
  done_.store(0);
  ticket_.store(static_cast<std::uint64_t>(job) << 32);  // seq_cst: published after the fields
  if (sleeping_.load() > 0) {
    std::lock_guard<std::mutex> lock(mutex_);
    wake_.notify_all();
  }
  work(job, 0);
  // Only the indices a worker claimed are waited for; a worker descheduled meanwhile (a
  // loaded machine) gets this core by the yield.
  for (int spins = 0; done_.load() < n; ++spins) {
    if (spins < 2000) WRISEES_RELAX();
    else std::this_thread::yield();
  }
  ticket_.store(static_cast<std::uint64_t>(job) << 32 | kClosed);  // late workers claim nothing
  running_.store(false);
}

void WorkerPool::workerLoop(int thread) {
  std::uint64_t seen = kClosed;  // (no job yet: generation 0 is never published)
  for (;;) {
    auto start = std::chrono::steady_clock::now();
    int spins = 0;
    std::uint64_t t;
    // A new job: another generation whose ticket is open.
    auto fresh = [&](std::uint64_t v) { return (v >> 32) != (seen >> 32) && (v & 0xffffffffu) != kClosed; };
    while (!fresh(t = ticket_.load()) && !stop_.load()) {
      ++spins;
      // First a pure spin (the next job of an iteration follows within microseconds), then
      // spinning with yields (a loaded machine's other threads run), then asleep.
      if (spins < 512) {
        WRISEES_RELAX();
        continue;
      }
      if (spins % 64 != 0 || std::chrono::steady_clock::now() - start < kSpin) {
        std::this_thread::yield();
        continue;
      }
      std::unique_lock<std::mutex> lock(mutex_);
      sleeping_.fetch_add(1);
      // (run() publishes the ticket before it reads sleeping_, both seq_cst: a job published
      // while this worker was going to sleep is seen by this predicate or woken by run.)
      wake_.wait(lock, [&] { return fresh(ticket_.load()) || stop_.load(); });
      sleeping_.fetch_sub(1);
      start = std::chrono::steady_clock::now();
      spins = 0;
    }
    if (stop_.load()) return;
    seen = t;
    work(static_cast<unsigned>(t >> 32), thread);
  }
}

}  // namespace wrisees
