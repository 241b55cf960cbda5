// WorkerPool: every index once per job, the thread numbers in range, jobs back to back and after
// the workers have gone to sleep (a lost wake-up hangs, and the test's timeout fails it).
#include "wrisees/WorkerPool.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

namespace wrisees {
namespace {

TEST(WorkerPool, EveryIndexOnceOverManyJobs) {
  WorkerPool pool(2);
  ASSERT_EQ(pool.threads(), 2);
  std::vector<std::atomic<int>> hits(64);
  std::atomic<int> badThread{0};
  std::atomic<int> onWorker{0};
  for (int job = 0; job < 20000; ++job) {
    const int n = job % 64;
    for (int i = 0; i < n; ++i) hits[i].store(0);
    auto f = [&](int i, int t) {
      hits[i].fetch_add(1);
      if (t < 0 || t >= 2) badThread.fetch_add(1);
      if (t == 1) onWorker.fetch_add(1);
    };
    pool.forEach(n, f);
    for (int i = 0; i < n; ++i) ASSERT_EQ(hits[i].load(), 1) << "job " << job << " index " << i;
  }
  EXPECT_EQ(badThread.load(), 0);
  EXPECT_GT(onWorker.load(), 0);  // the worker did take part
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
