#include "bvhlab/util/page_pool.h"

#include <gtest/gtest.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstring>
#include <vector>

#include "bvhlab/util/buffer.h"

namespace bvhlab {
namespace {

constexpr std::size_t kMiB = std::size_t{1} << 20;

/* Each test starts with nothing kept and keeps up to `limit` while it runs. */
class PagePool : public ::testing::Test {
 protected:
  void keep(std::size_t limit) {
    release_kept_pages();
    keep_freed_pages(limit);
  }
  void TearDown() override {
    keep_freed_pages(0);
    release_kept_pages();
  }
};

/* A kept block keeps what was written to it; the kernel's fresh pages are zero. */
bool fresh(void* block) {
  return static_cast<volatile char*>(block)[0] == 0;
}
void mark(void* block) {
  static_cast<volatile char*>(block)[0] = 1;
}

/* How many of the block's pages are resident, by mincore. */
std::size_t resident_pages(void* block, std::size_t bytes) {
  const std::size_t page = std::size_t(sysconf(_SC_PAGESIZE));
  std::vector<unsigned char> in_core((bytes + page - 1) / page);
  EXPECT_EQ(mincore(block, bytes, in_core.data()), 0);
  std::size_t resident = 0;
  for (const unsigned char c : in_core) resident += c & 1;
  return resident;
}

TEST_F(PagePool, BlocksAreWholeHugePagesAligned) {
  keep(64 * kMiB);
  const std::size_t mapped = mapped_page_bytes();
  void* p = take_pages(3 * kMiB, true, true);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(p) % kHugePageBytes, 0u);
  EXPECT_EQ(mapped_page_bytes() - mapped, 4 * kMiB);
  std::memset(p, 1, 4 * kMiB);  // the rounding to two huge pages is the caller's to use
  give_pages(p);
  EXPECT_EQ(kept_page_bytes(), 4 * kMiB);
  release_kept_pages();
  EXPECT_EQ(kept_page_bytes(), 0u);
}

TEST_F(PagePool, NothingIsKeptUnlessAsked) {
  keep(0);
  void* p = take_pages(8 * kMiB, true, true);
  mark(p);
  give_pages(p);
  EXPECT_EQ(kept_page_bytes(), 0u);
  void* again = take_pages(8 * kMiB, true, true);
  EXPECT_TRUE(fresh(again));
  give_pages(again);
}

TEST_F(PagePool, AFreedBlockServesTheNextOfItsSize) {
  keep(64 * kMiB);
  void* first = take_pages(8 * kMiB, true, true);
  mark(first);
  give_pages(first);
  const std::size_t mapped = mapped_page_bytes();
  void* second = take_pages(7 * kMiB, true, true);
  EXPECT_EQ(second, first);
  EXPECT_FALSE(fresh(second));  // kept, not zeroed again
  EXPECT_EQ(mapped_page_bytes(), mapped);
  EXPECT_EQ(kept_page_bytes(), 0u);
  give_pages(second);
}

TEST_F(PagePool, AKeptBlockServesTheSmallestFitWithinTwiceTheSize) {
  keep(256 * kMiB);
  void* big = take_pages(40 * kMiB, true, true);
  void* fit = take_pages(24 * kMiB, true, true);
  void* exact = take_pages(20 * kMiB, true, true);
  for (void* p : {big, fit, exact}) {
    mark(p);
    give_pages(p);
  }
  EXPECT_EQ(take_pages(20 * kMiB, true, true), exact);
  EXPECT_EQ(take_pages(20 * kMiB, true, true), fit);
  void* over = take_pages(18 * kMiB, true, true);  // 40 MiB is more than twice 18
  EXPECT_TRUE(fresh(over));
  EXPECT_EQ(take_pages(20 * kMiB, true, true), big);  // exactly twice
  for (void* p : {exact, fit, over, big}) give_pages(p);
}

TEST_F(PagePool, AKeptBlockServesOnlyItsKind) {
  keep(64 * kMiB);
  void* huge = take_pages(16 * kMiB, true, true);
  mark(huge);
  give_pages(huge);
  void* small_pages = take_pages(16 * kMiB, false, true);
  EXPECT_TRUE(fresh(small_pages));
  void* unkept = take_pages(16 * kMiB, true, false);
  EXPECT_TRUE(fresh(unkept));
  EXPECT_EQ(kept_page_bytes(), 16 * kMiB);
  mark(unkept);
  give_pages(unkept);  // never kept
  EXPECT_EQ(kept_page_bytes(), 16 * kMiB);
  give_pages(small_pages);
}

TEST_F(PagePool, AKeepableBlockIsFaultedInWholeOnlyWhereItCanBeKept) {
  const std::size_t bytes = 8 * kMiB, pages = bytes / std::size_t(sysconf(_SC_PAGESIZE));
  void* probe = mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  ASSERT_NE(probe, MAP_FAILED);
  const bool kernel_populates = madvise(probe, bytes, MADV_POPULATE_WRITE) == 0;
  munmap(probe, bytes);
  if (!kernel_populates) GTEST_SKIP() << "the kernel has no MADV_POPULATE_WRITE";
  keep(64 * kMiB);
  void* kept = take_pages(bytes, true, true);
  EXPECT_EQ(resident_pages(kept, bytes), pages);
  EXPECT_TRUE(fresh(kept));
  void* unkept = take_pages(bytes, true, false);
  EXPECT_EQ(resident_pages(unkept, bytes), 0u);
  void* over_the_limit = take_pages(2 * bytes + 64 * kMiB, true, true);  // never kept
  EXPECT_EQ(resident_pages(over_the_limit, bytes), 0u);
  give_pages(over_the_limit);
  keep(0);
  void* while_none_kept = take_pages(bytes, true, true);
  EXPECT_EQ(resident_pages(while_none_kept, bytes), 0u);
  for (void* p : {kept, unkept, while_none_kept}) give_pages(p);
}

TEST_F(PagePool, KeepsNoMoreThanItsLimitOldestOut) {
  keep(48 * kMiB);
  void* a = take_pages(16 * kMiB, true, true);
  void* b = take_pages(40 * kMiB, true, true);
  give_pages(a);
  give_pages(b);
  EXPECT_EQ(kept_page_bytes(), 40 * kMiB);  // a, the oldest, went back to the kernel
  EXPECT_EQ(take_pages(40 * kMiB, true, true), b);
  give_pages(b);
  keep_freed_pages(8 * kMiB);
  EXPECT_EQ(kept_page_bytes(), 0u);
}

TEST_F(PagePool, BuffersFromTwoMebibytesUseIt) {
  keep(64 * kMiB);
  const void* at = nullptr;
  {
    Buffer<char> bytes(kHugePageBytes);
    at = bytes.data();
  }
  EXPECT_EQ(kept_page_bytes(), kHugePageBytes);
  { const Buffer<char> below(kHugePageBytes - 1); }
  EXPECT_EQ(kept_page_bytes(), kHugePageBytes);
  Buffer<char> again(kHugePageBytes);
  EXPECT_EQ(again.data(), at);
  { const FreshBuffer<char> never_kept(kHugePageBytes); }
  EXPECT_EQ(kept_page_bytes(), 0u);
}

}  // namespace
}  // namespace bvhlab
