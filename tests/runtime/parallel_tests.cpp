// runInOrder (parallel.hpp): tasks on several threads, commits in order.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

#include "beltc/runtime/parallel.hpp"

namespace beltc::rt {
namespace {

// Later tasks finish first (they sleep less), yet the commits come in order,
// each after its task, on every number of workers.
TEST(RunInOrder, CommitsInOrderWhateverFinishesFirst) {
  for (const int workers : {1, 2, 3, 8}) {
    constexpr std::size_t count = 12;
    std::vector<std::atomic<bool>> ran(count);
    std::vector<std::size_t> committed;
    std::atomic<int> badWorker{0};
    const bool ok = runInOrder(
        count, workers,
        [&](std::size_t k, int worker) {
          if (worker < 0 || worker >= workers) ++badWorker;
          std::this_thread::sleep_for(std::chrono::milliseconds(count - k));
          ran[k] = true;
          return true;
        },
        [&](std::size_t k) {
          EXPECT_TRUE(ran[k]) << k;
          committed.push_back(k);
          return true;
        });
    EXPECT_TRUE(ok);
    EXPECT_EQ(badWorker, 0);
    ASSERT_EQ(committed.size(), count) << workers << " workers";
    for (std::size_t k = 0; k < count; ++k) EXPECT_EQ(committed[k], k);
  }
}

// A task that returns false: its commit still comes, then no more (the tasks
// after it may have run, but are not committed).
TEST(RunInOrder, ATaskThatFailsStopsTheCommitsAfterIt) {
  for (const int workers : {1, 4}) {
    std::vector<std::size_t> committed;
    const bool ok = runInOrder(
        20, workers, [&](std::size_t k, int) { return k != 5; },
        [&](std::size_t k) {
          committed.push_back(k);
          return true;
        });
    EXPECT_TRUE(ok);
    ASSERT_GE(committed.size(), 6u) << workers;
    for (std::size_t k = 0; k < committed.size(); ++k) EXPECT_EQ(committed[k], k);
    EXPECT_EQ(committed.back(), 5u) << workers << " workers";
  }
}

TEST(RunInOrder, ACommitThatRefusesEndsTheRun) {
  for (const int workers : {1, 4}) {
    std::vector<std::size_t> committed;
    const bool ok = runInOrder(
        20, workers, [](std::size_t, int) { return true; },
        [&](std::size_t k) {
          committed.push_back(k);
          return k != 3;
        });
    EXPECT_FALSE(ok);
    EXPECT_EQ(committed, (std::vector<std::size_t>{0, 1, 2, 3})) << workers << " workers";
  }
}

TEST(RunInOrder, NoTasks) {
  int calls = 0;
  EXPECT_TRUE(runInOrder(
      0, 4, [&](std::size_t, int) { return ++calls, true; }, [&](std::size_t) { return ++calls, true; }));
  EXPECT_EQ(calls, 0);
}

TEST(WorkerCount, JobsCappedByTasksAndMaximum) {
  EXPECT_EQ(workerCount(3, 10, 100), 3);
  EXPECT_EQ(workerCount(8, 5, 100), 5);
  EXPECT_EQ(workerCount(8, 10, 1), 1);
  EXPECT_EQ(workerCount(4, 0, 100), 1);
  const int automatic = workerCount(0, 1000, 1000);
  EXPECT_GE(automatic, 1);
  EXPECT_LE(automatic, static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
}

}  // namespace
}  // namespace beltc::rt
