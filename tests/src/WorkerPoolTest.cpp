// WorkerPool: every index once per job, the thread numbers in range, jobs back to back and after
// the workers have gone to sleep (a lost wake-up hangs, and the test's timeout fails it).
#include "wrisees/WorkerPool.h"

#include <gtest/gtest.h>
#ifdef __linux__
#include <sched.h>
#endif

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

namespace wrisees {
namespace {

TEST(WorkerPool, EveryIndexOnceOverManyJobs) {
  WorkerPool pool(2);
  ASSERT_EQ(pool.threads(), 2);
  std::vector<std::atomic<int>> hits(64);
  std::atomic<int> badThread{0};
  for (int job = 0; job < 20000; ++job) {
    const int n = job % 64;
    for (int i = 0; i < n; ++i) hits[i].store(0);
    auto f = [&](int i, int t) {
      hits[i].fetch_add(1);
      if (t < 0 || t >= 2) badThread.fetch_add(1);
    };
    pool.forEach(n, f);
    for (int i = 0; i < n; ++i) ASSERT_EQ(hits[i].load(), 1) << "job " << job << " index " << i;
  }
  EXPECT_EQ(badThread.load(), 0);
}

// Whether a worker takes part in a given job depends on the scheduler (the caller claims what
// no worker has: on a loaded machine it may do every index itself). A job whose first call
// waits for the second to start can only finish with the worker taking the second.
TEST(WorkerPool, TheWorkerTakesPart) {
  WorkerPool pool(2);
  std::atomic<int> started{0};
  std::atomic<int> threadsSeen{0};
  std::atomic<bool> timedOut{false};
  auto f = [&](int, int t) {
    threadsSeen.fetch_or(1 << t);
    started.fetch_add(1);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (started.load() < 2)
      if (std::chrono::steady_clock::now() > deadline) {
        timedOut.store(true);
        return;
      }
  };
  pool.forEach(2, f);
  EXPECT_FALSE(timedOut.load());
  EXPECT_EQ(threadsSeen.load(), 3);  // threads 0 and 1
}

TEST(WorkerPool, JobsAfterTheWorkersSlept) {
  WorkerPool pool(2);
  for (int round = 0; round < 5; ++round) {
    std::this_thread::sleep_for(std::chrono::milliseconds(3));  // past the spin: the worker sleeps
    std::vector<int> out(10, 0);
    auto f = [&](int i, int) { out[i] = i + 1; };
    pool.forEach(10, f);
    for (int i = 0; i < 10; ++i) EXPECT_EQ(out[i], i + 1);
  }
}

TEST(WorkerPool, OneThreadRunsOnTheCaller) {
  WorkerPool pool(1);
  EXPECT_EQ(pool.threads(), 1);
  const auto caller = std::this_thread::get_id();
  int others = 0, calls = 0;
  auto f = [&](int, int t) {
    ++calls;
    if (std::this_thread::get_id() != caller || t != 0) ++others;
  };
  pool.forEach(7, f);
  EXPECT_EQ(calls, 7);
  EXPECT_EQ(others, 0);
  EXPECT_EQ(pool.sharedRuns(), 0);
}

// On one CPU (a loaded machine, a process bound by Slurm or taskset) a worker is descheduled
// between reading a job and claiming an index, and comes back to a job closed or replaced: it
// must claim nothing of it. Each index once, every job; the caller never waits for a worker
// that claimed nothing (the protocol before 2026-12-24's second session did: a timeslice per
// job, 3.1 s for these jobs without their work; now ~30 ms with it).
TEST(WorkerPool, OneCpuForTwoThreads) {
#ifdef __linux__
  cpu_set_t saved, one;
  ASSERT_EQ(sched_getaffinity(0, sizeof saved, &saved), 0);
  CPU_ZERO(&one);
  for (int c = 0; c < CPU_SETSIZE; ++c)
    if (CPU_ISSET(c, &saved)) {
      CPU_SET(c, &one);
      break;
    }
  ASSERT_EQ(sched_setaffinity(0, sizeof one, &one), 0);
  {
    WorkerPool pool(2);  // its worker inherits the one CPU
    std::vector<std::atomic<int>> hits(8);
    int bad = 0;
    for (int job = 0; job < 5000; ++job) {
      const int n = 2 + job % 7;
      for (int i = 0; i < n; ++i) hits[i].store(0);
      auto f = [&](int i, int) {
        // ~1 µs of work, so that the scheduler switches threads inside jobs too.
        const auto until = std::chrono::steady_clock::now() + std::chrono::microseconds(1);
        while (std::chrono::steady_clock::now() < until) {
        }
        hits[i].fetch_add(1);
      };
      pool.forEach(n, f);
      for (int i = 0; i < n; ++i) bad += hits[i].load() != 1;
    }
    EXPECT_EQ(bad, 0);
  }
  ASSERT_EQ(sched_setaffinity(0, sizeof saved, &saved), 0);
#else
  GTEST_SKIP() << "CPU affinity is Linux's";
#endif
}

TEST(WorkerPool, AJobInsideAJobIsALogicError) {
  WorkerPool pool(2);
  std::atomic<int> refused{0};
  auto inner = [](int, int) {};
  auto outer = [&](int, int) {
    try {
      pool.forEach(2, inner);
    } catch (const std::logic_error&) {
      refused.fetch_add(1);
    }
  };
  pool.forEach(3, outer);
  EXPECT_EQ(refused.load(), 3);
  std::atomic<int> sum{0};
  auto f = [&](int i, int) { sum.fetch_add(i); };
  pool.forEach(4, f);  // the team still works
  EXPECT_EQ(sum.load(), 6);
}

TEST(WorkerPool, ADestroyedPoolJoinsItsWorkers) {
  for (int k = 0; k < 50; ++k) {
    WorkerPool pool(2);
    std::atomic<int> sum{0};
    auto f = [&](int i, int) { sum.fetch_add(i); };
    pool.forEach(5, f);
    EXPECT_EQ(sum.load(), 10);
  }
}

}  // namespace
}  // namespace wrisees
