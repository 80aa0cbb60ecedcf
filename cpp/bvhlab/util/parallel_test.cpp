#include "bvhlab/util/parallel.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

namespace bvhlab {
namespace {

TEST(Parallel, ChunksAreAThreadEachAndNoneSmall) {
  EXPECT_EQ(chunks_for(0, 4), 1u);
  EXPECT_EQ(chunks_for(100000, 0), 1u);
  EXPECT_EQ(chunks_for(100000, 1), 1u);
  EXPECT_EQ(chunks_for(100000, 2), 2u);
  EXPECT_EQ(chunks_for(3 * 4096, 8), 3u);  // no chunk below 4096 items
}

/* A merge that is associative but not commutative: the chunks' ranges concatenated must give the
   one-thread value, whatever the count, only if the parts are merged in chunk order. */
TEST(Parallel, ReduceMergesThePartsInOrder) {
  const std::size_t n = 40000;
  const auto part = [](std::size_t begin, std::size_t end) {
    return std::to_string(begin) + "-" + std::to_string(end) + ";";
  };
  const auto merge = [](const std::string& a, const std::string& b) {
    const std::size_t dash = a.rfind('-', a.size() - 2);
    const std::string a_end = a.substr(dash + 1, a.size() - dash - 2);
    const std::string b_begin = b.substr(0, b.find('-'));
    EXPECT_EQ(a_end, b_begin);  // adjacent, in order
    return a.substr(0, dash) + b.substr(b.find('-'));
  };
  for (int threads = 1; threads <= 8; ++threads)
    EXPECT_EQ(parallel_reduce<std::string>(n, threads, part, merge), "0-40000;") << threads;
  EXPECT_EQ(parallel_reduce<std::string>(0, 4, part, merge), "0-0;");
}

TEST(Parallel, ForVisitsEveryItemOnce) {
  std::vector<int> seen(50000, 0);
  parallel_for(seen.size(), 3, [&](std::size_t i) { ++seen[i]; });
  EXPECT_EQ(std::count(seen.begin(), seen.end(), 1), 50000);
}

}  // namespace
}  // namespace bvhlab
