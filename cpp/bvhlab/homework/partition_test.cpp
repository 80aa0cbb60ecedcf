#include "bvhlab/homework/partition.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "bvhlab/geom/rng.h"
#include "bvhlab/homework/node.h"

namespace bvhlab {
namespace {

using Keys = std::vector<uint64_t>;

enum class Pattern { kSorted, kReversed, kAllEqual, kOrganPipe, kRandom, kFewDistinct };
constexpr Pattern kPatterns[] = {Pattern::kSorted,    Pattern::kReversed, Pattern::kAllEqual,
                                 Pattern::kOrganPipe, Pattern::kRandom,   Pattern::kFewDistinct};

const char* name(Pattern p) {
  switch (p) {
    case Pattern::kSorted:
      return "sorted";
    case Pattern::kReversed:
      return "reversed";
    case Pattern::kAllEqual:
      return "all-equal";
    case Pattern::kOrganPipe:
      return "organ-pipe";
    case Pattern::kRandom:
      return "random";
    default:
      return "few-distinct";
  }
}

Keys make_keys(Pattern p, std::size_t n) {
  Keys a(n);
  SplitMix64 rng(n * 7 + 1);
  for (std::size_t i = 0; i < n; ++i) {
    switch (p) {
      case Pattern::kSorted:
        a[i] = i;
        break;
      case Pattern::kReversed:
        a[i] = n - i;
        break;
      case Pattern::kAllEqual:
        a[i] = 42;
        break;
      case Pattern::kOrganPipe:
        a[i] = i < n / 2 ? i : n - i;
        break;
      case Pattern::kRandom:
        a[i] = rng.next();
        break;
      case Pattern::kFewDistinct:
        a[i] = rng.next() % 4;
        break;
    }
  }
  return a;
}

/* a[0, k) must be the k smallest of `input`: a permutation of it, split at k. */
void expect_selected(const Keys& input, const Keys& a, std::size_t k, const std::string& what) {
  Keys got = a, want = input;
  std::sort(got.begin(), got.end());
  std::sort(want.begin(), want.end());
  ASSERT_EQ(got, want) << what << ": not a permutation of the input";
  if (k == 0 || k >= a.size()) return;
  const uint64_t left_max = *std::max_element(a.begin(), a.begin() + k);
  const uint64_t right_min = *std::min_element(a.begin() + k, a.end());
  ASSERT_LE(left_max, right_min) << what;
  ASSERT_EQ(left_max, want[k - 1]) << what;
}

TEST(Quickselect, PutsTheKSmallestFirstForEveryCutoffPatternSizeAndK) {
  const std::size_t sizes[] = {1, 2, 3, 7, 8, 9, 100, 1000, 1023, 1025};
  for (const Pattern p : kPatterns) {
    for (const std::size_t n : sizes) {
      const Keys input = make_keys(p, n);
      // The homework's k is the left subtree's size, bit_floor(n - 1).
      std::vector<std::size_t> ks = {0, 1, n / 2, n - 1, n};
      if (n >= 2) ks.push_back(left_size(uint32_t(n)));
      std::vector<std::size_t> cutoffs;
      for (std::size_t c = 1; c <= 64; ++c) cutoffs.push_back(c);
      cutoffs.push_back(kMaxCutoff);
      for (const std::size_t cutoff : cutoffs) {
        for (const std::size_t k : ks) {
          Keys a = input;
          quickselect(std::span<uint64_t>(a), k, cutoff, std::less<uint64_t>{});
          expect_selected(input, a, k,
                          std::string(name(p)) + " n=" + std::to_string(n) +
                              " k=" + std::to_string(k) + " cutoff=" + std::to_string(cutoff));
          if (HasFatalFailure()) return;
        }
      }
    }
  }
}

/* Counts comparisons through a pointer, since quickselect and std::nth_element copy it; throws
   past the budget so a quadratic run fails in moments instead of minutes. */
struct CountingLess {
  uint64_t* count;
  uint64_t budget;
  bool operator()(uint64_t a, uint64_t b) const {
    if (++*count > budget) throw std::runtime_error("comparison budget exceeded");
    return a < b;
  }
};

/* McIlroy's adversary ("A Killer Adversary for Quicksort", 1999): items start as "gas", and a
   comparison of two gas items freezes one into the next smallest solid value, the likely pivot
   first. The values it settles on are an input that makes this very algorithm choose bad pivots. */
struct Adversary {
  std::vector<uint64_t>* val;
  uint64_t* nsolid;
  uint64_t* candidate;
  uint64_t gas;
  bool operator()(uint64_t x, uint64_t y) const {
    std::vector<uint64_t>& v = *val;
    if (v[x] == gas && v[y] == gas) v[x == *candidate ? x : y] = (*nsolid)++;
    if (v[x] == gas) {
      *candidate = x;
    } else if (v[y] == gas) {
      *candidate = y;
    }
    return v[x] < v[y];
  }
};

Keys median_of_three_killer(std::size_t n, std::size_t k, std::size_t cutoff) {
  std::vector<uint64_t> val(n, n);
  uint64_t nsolid = 0, candidate = 0;
  Keys items(n);
  for (std::size_t i = 0; i < n; ++i) items[i] = i;
  quickselect(std::span<uint64_t>(items), k, cutoff, Adversary{&val, &nsolid, &candidate, n});
  return val;  // item i's settled value; the unfrozen rest are equal and largest
}

uint64_t count_comparisons(Keys a, std::size_t k, std::size_t cutoff, uint64_t budget) {
  uint64_t count = 0;
  try {
    quickselect(std::span<uint64_t>(a), k, cutoff, CountingLess{&count, budget});
  } catch (const std::runtime_error&) {
    return count;
  }
  return count;
}

TEST(Quickselect, ComparisonsStayWithinNLogNOnHardInputs) {
  constexpr std::size_t n = 100000;
  const uint64_t budget = uint64_t(8 * n * std::log2(double(n)));
  std::vector<std::pair<std::string, Keys>> inputs;
  for (const Pattern p : kPatterns) inputs.emplace_back(name(p), make_keys(p, n));
  const std::size_t ks[] = {1, n / 2, left_size(n), n - 1};
  for (const std::size_t k : ks) {
    // A killer is specific to (k, cutoff); made for the default cutoff.
    inputs.emplace_back("killer k=" + std::to_string(k),
                        median_of_three_killer(n, k, kDefaultCutoff));
  }
  for (const auto& [label, keys] : inputs) {
    for (const std::size_t k : ks) {
      const uint64_t c = count_comparisons(keys, k, kDefaultCutoff, budget);
      EXPECT_LE(c, budget) << label << " k=" << k << ": quadratic?";
    }
  }
}

// The killer must actually be hard, or the test above proves little: without the introselect
// hand-over, its rounds would each shed only a few elements.
TEST(Quickselect, KillerForcesManyMoreComparisonsThanRandom) {
  constexpr std::size_t n = 100000;
  const std::size_t k = n / 2;
  const uint64_t unlimited = ~uint64_t{0};
  const uint64_t random =
      count_comparisons(make_keys(Pattern::kRandom, n), k, kDefaultCutoff, unlimited);
  const Keys killer = median_of_three_killer(n, k, kDefaultCutoff);
  const uint64_t hard = count_comparisons(killer, k, kDefaultCutoff, unlimited);
  EXPECT_GT(hard, 2 * random);
  Keys a = killer;  // and on it quickselect is still correct
  quickselect(std::span<uint64_t>(a), k, kDefaultCutoff, std::less<uint64_t>{});
  expect_selected(killer, a, k, "killer");
}

TEST(InsertionSort, SortsEveryPattern) {
  for (const Pattern p : kPatterns) {
    for (std::size_t n = 0; n <= 70; ++n) {
      const Keys input = make_keys(p, n);
      Keys a = input, want = input;
      insertion_sort(std::span<uint64_t>(a), std::less<uint64_t>{});
      std::sort(want.begin(), want.end());
      ASSERT_EQ(a, want) << name(p) << " n=" << n;
    }
  }
}

}  // namespace
}  // namespace bvhlab
