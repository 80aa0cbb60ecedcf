#include "bvhlab/util/progress.h"

#include <gtest/gtest.h>

#include <mutex>
#include <thread>
#include <vector>

namespace bvhlab {
namespace {

TEST(Progress, EveryStepOnceInOrderOnOneThread) {
  std::vector<int> told;
  Progress p(1000, 10, [&](int percent) { told.push_back(percent); });
  p.add(5);
  EXPECT_TRUE(told.empty());
  p.add(95);
  EXPECT_EQ(told, (std::vector<int>{10}));
  p.add(350);  // crosses 20, 30 and 40 at once
  EXPECT_EQ(told, (std::vector<int>{10, 20, 30, 40}));
  p.add(550);
  EXPECT_EQ(told, (std::vector<int>{10, 20, 30, 40, 50, 60, 70, 80, 90, 100}));
  p.add(10);  // past the total: nothing more
  EXPECT_EQ(told.size(), 10u);
}

TEST(Progress, EveryStepOnceFromManyThreads) {
  std::mutex m;
  std::vector<int> told;
  Progress p(4 * 100000, 10, [&](int percent) {
    const std::lock_guard lock(m);
    told.push_back(percent);
  });
  {
    std::vector<std::jthread> threads;
    for (int t = 0; t < 4; ++t)
      threads.emplace_back([&] {
        for (int i = 0; i < 100000; ++i) p.add(1);
      });
  }
  EXPECT_EQ(told, (std::vector<int>{10, 20, 30, 40, 50, 60, 70, 80, 90, 100}));  // in order
}

TEST(Progress, NoStepsOrNoWorkTellsNothing) {
  int calls = 0;
  Progress none(100, 0, [&](int) { ++calls; });
  none.add(100);
  Progress empty(0, 10, [&](int) { ++calls; });
  empty.add(1);
  EXPECT_EQ(calls, 0);
}

}  // namespace
}  // namespace bvhlab
