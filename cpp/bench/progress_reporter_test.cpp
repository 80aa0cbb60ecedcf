#include "progress_reporter.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace bvhlab::bench {
namespace {

using Calls = std::vector<std::pair<std::string, std::int64_t>>;

RepetitionCounter counter_of(const std::vector<std::string>& benchmarks, std::size_t repetitions) {
  RepetitionCounter counter;
  for (const std::string& b : benchmarks) counter.add(b);
  counter.expect_repetitions(repetitions);
  return counter;
}

std::vector<std::size_t> done_after_each(RepetitionCounter& counter, const Calls& calls) {
  std::vector<std::size_t> done;
  for (const auto& [benchmark, iterations] : calls) {
    counter.starting(benchmark, iterations);
    done.push_back(counter.repetitions_done());
  }
  return done;
}

// The calls Google Benchmark 1.7.1 made for two benchmarks, 3 repetitions, interleaved: a's
// first repetition probes 1, 10, 100 iterations, b's 1 and 19; later repetitions are one call.
TEST(RepetitionCounter, CountsProbingCallsAsOneRepetition) {
  RepetitionCounter counter = counter_of({"a", "b"}, 3);
  const Calls calls = {{"a", 1},  {"a", 10},  {"a", 100}, {"b", 1},
                       {"b", 19}, {"a", 100}, {"b", 19},  {"b", 19}};
  EXPECT_EQ(done_after_each(counter, calls), (std::vector<std::size_t>{0, 0, 0, 1, 1, 2, 3, 4}));
  EXPECT_EQ(counter.benchmarks_done(), 0u);  // two of three each; b's third call has not ended
  EXPECT_TRUE(counter.reported("b", 3));
  EXPECT_EQ(counter.repetitions_done(), 5u);
  EXPECT_EQ(counter.benchmarks_done(), 1u);
  counter.starting("a", 100);
  EXPECT_TRUE(counter.reported("a", 3));
  EXPECT_EQ(counter.repetitions_done(), counter.repetitions_total());
  EXPECT_EQ(counter.benchmarks_done(), 2u);
}

TEST(RepetitionCounter, ARepetitionRightAfterTheFirstOneIsItsOwn) {
  RepetitionCounter counter = counter_of({"a"}, 3);
  EXPECT_EQ(done_after_each(counter, {{"a", 1}, {"a", 50}, {"a", 50}, {"a", 50}}),
            (std::vector<std::size_t>{0, 0, 1, 2}));
  EXPECT_TRUE(counter.reported("a", 3));
  EXPECT_FALSE(counter.reported("a", 3));
  EXPECT_EQ(counter.repetitions_done(), 3u);
  EXPECT_EQ(counter.benchmarks_done(), 1u);
}

TEST(RepetitionCounter, AReportNeverCountsBackwards) {
  RepetitionCounter counter = counter_of({"a", "b"}, 2);
  done_after_each(counter, {{"a", 5}, {"b", 5}, {"a", 5}, {"b", 5}});
  EXPECT_EQ(counter.repetitions_done(), 3u);
  EXPECT_TRUE(counter.reported("b", 2));
  EXPECT_FALSE(counter.reported("a", 1));
  EXPECT_EQ(counter.repetitions_done(), 4u);
  EXPECT_EQ(counter.benchmarks_done(), 2u);
}

}  // namespace
}  // namespace bvhlab::bench
