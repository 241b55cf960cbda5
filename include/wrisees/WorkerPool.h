// A fixed team of worker threads that shares out the independent work of a Newton iteration
// (the WRI elements' updates, tangents and blocks; the linear part's products) between cores.
#pragma once
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <thread>
#include <vector>

namespace wrisees {

/// forEach(n, f) calls f(i, t) once for every i in [0, n), on the caller's thread (t = 0) and the
/// workers' (t = 1 … threads() − 1), and returns when all calls have returned. f must not throw
/// (callers catch inside it) and the calls must touch disjoint state, or state of their thread t:
/// which thread runs which i, and in what order, is not fixed.
/// f must not call forEach (a logic_error: the team runs one job at a time). No allocation per
/// call. The team's size is WRISEES_THREADS (1: everything on the caller's thread) or else
/// min(2, the CPUs of the process' affinity mask); docs/fe-core.md §5g.
class WorkerPool {
 public:
  /// The process' team, made at the first use.
  static WorkerPool& shared();
  explicit WorkerPool(int threads);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  /// Threads that take part in a forEach, the caller's included.
  int threads() const { return static_cast<int>(workers_.size()) + 1; }
  /// forEach calls that were shared out (n ≥ 2 and more than one thread).
  long sharedRuns() const { return sharedRuns_; }

  template <class F>
  void forEach(int n, F& f) {
    if (workers_.empty() || n < 2) {
      for (int i = 0; i < n; ++i) f(i, 0);
      return;
    }
    run(n, [](void* c, int i, int t) { (*static_cast<F*>(c))(i, t); }, &f);
  }

 private:
  using Task = void (*)(void*, int, int);
  void run(int n, Task task, void* ctx);
  /// Claim and run the current job's indices while it is `job` and open.
  void work(unsigned job, int thread);
  void workerLoop(int thread);

  // A job is its generation and the next index to claim, in one word (ticket_): a claim is a
  // compare-and-swap within the generation, so a worker that arrives late, after the job has
  // been closed (index kClosed) or replaced, claims nothing of it. The caller waits only for
  // the indices claimed (done_), never for a worker that is asleep or descheduled.
  static constexpr std::uint64_t kClosed = 0x7fffffffu;
  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::atomic<std::uint64_t> ticket_{kClosed};  ///< generation << 32 | next index
  std::atomic<int> sleeping_{0};                ///< workers blocked on wake_
  std::atomic<int> done_{0};                    ///< indices of the current job completed
  std::atomic<bool> stop_{false};
  std::atomic<bool> running_{false};  ///< a job is being run (forEach is not reentrant)
  // The current job (written before its generation is published, read by claimants).
  std::atomic<int> n_{0};
  std::atomic<Task> task_{nullptr};
  std::atomic<void*> ctx_{nullptr};
  unsigned generation_ = 0;  ///< the caller's count of jobs
  long sharedRuns_ = 0;
};

}  // namespace wrisees
