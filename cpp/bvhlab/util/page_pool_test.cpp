#include "bvhlab/util/page_pool.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>

#include "bvhlab/util/buffer.h"

namespace bvhlab {
namespace {

constexpr std::size_t kMiB = std::size_t{1} << 20;

TEST(PagePool, BlocksAreWholeHugePagesAligned) {
  release_kept_pages();
  const std::size_t mapped = mapped_page_bytes();
  void* p = take_pages(3 * kMiB, true);
  EXPECT_EQ(mapped_page_bytes() - mapped, 4 * kMiB);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(p) % (2 * kMiB), 0u);
  std::memset(p, 1, 4 * kMiB);  // the rounding to two huge pages is the caller's to use
  give_pages(p);
  EXPECT_EQ(kept_page_bytes(), 4 * kMiB);
  release_kept_pages();
  EXPECT_EQ(kept_page_bytes(), 0u);
}

TEST(PagePool, AFreedBlockServesTheNextOfItsSize) {
  release_kept_pages();
  void* first = take_pages(8 * kMiB, true);
  static_cast<volatile char*>(first)[0] = 7;
  give_pages(first);
  const std::size_t mapped = mapped_page_bytes();
  void* second = take_pages(7 * kMiB, true);
  EXPECT_EQ(second, first);
  EXPECT_EQ(mapped_page_bytes(), mapped);
  EXPECT_EQ(static_cast<volatile char*>(second)[0], 7);  // kept, not zeroed again
  EXPECT_EQ(kept_page_bytes(), 0u);
  give_pages(second);
  release_kept_pages();
}

/* A kept block keeps what was written to it; the kernel's fresh pages are zero. */
TEST(PagePool, AKeptBlockServesOnlyItsKindAndAtMostTwiceTheSize) {
  release_kept_pages();
  void* huge = take_pages(16 * kMiB, true);
  static_cast<volatile char*>(huge)[0] = 1;
  give_pages(huge);
  void* small_pages = take_pages(16 * kMiB, false);
  EXPECT_EQ(static_cast<volatile char*>(small_pages)[0], 0);
  EXPECT_EQ(kept_page_bytes(), 0u);  // the huge block was unmapped, not kept beside
  static_cast<volatile char*>(small_pages)[0] = 1;
  give_pages(small_pages);
  void* quarter = take_pages(4 * kMiB, false);
  EXPECT_EQ(static_cast<volatile char*>(quarter)[0], 0);
  EXPECT_EQ(kept_page_bytes(), 0u);
  give_pages(quarter);
  release_kept_pages();
}

TEST(PagePool, KeepsWhatItIsToldPastAMiss) {
  release_kept_pages();
  keep_pages_past_a_miss(48 * kMiB);
  void* a = take_pages(16 * kMiB, true);
  give_pages(a);
  void* b = take_pages(40 * kMiB, true);  // fits no kept block, and a stays
  EXPECT_EQ(kept_page_bytes(), 16 * kMiB);
  give_pages(b);
  void* c = take_pages(2 * kMiB, true);  // fits neither: the oldest, a, goes, down to 48 MiB
  EXPECT_EQ(kept_page_bytes(), 40 * kMiB);
  give_pages(c);
  keep_pages_past_a_miss(0);
  release_kept_pages();
}

TEST(PagePool, KeepsNoMoreThanItsLimit) {
  release_kept_pages();
  const std::size_t block = kPoolKeepsAtMost / 2 + 2 * kMiB;  // mapped, never touched
  void* a = take_pages(block, true);
  void* b = take_pages(block, true);
  give_pages(a);
  give_pages(b);
  EXPECT_LE(kept_page_bytes(), kPoolKeepsAtMost);
  EXPECT_EQ(kept_page_bytes(), block);  // the oldest went back to the kernel
  EXPECT_EQ(take_pages(block, true), b);
  give_pages(b);
  release_kept_pages();
}

TEST(PagePool, BuffersOfTwoMebibytesOrMoreUseIt) {
  release_kept_pages();
  const void* at = nullptr;
  {
    Buffer<float> floats(kMiB);  // 4 MiB
    at = floats.data();
  }
  EXPECT_EQ(kept_page_bytes(), 4 * kMiB);
  Buffer<float> again(kMiB);
  EXPECT_EQ(again.data(), at);
  EXPECT_EQ(kept_page_bytes(), 0u);
}

}  // namespace
}  // namespace bvhlab
