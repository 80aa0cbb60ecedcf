#pragma once
// The pages of the large buffers (buffer.h), mapped from the kernel in blocks of whole huge pages
// and, where the process asks for it, kept when a buffer is freed, for the next buffer of about
// that size. A kernel with free page reporting hands freed memory back to the hypervisor, which
// backs it anew at its next touch, not always with huge pages: on this project's VM, in a loop of
// sah_hybrid builds at 10^6 whose buffers went back to the kernel, about one build in ten took
// 1.4-1.6x as long as the others, and in the experiments' runs half took up to 2x; on kept pages
// every build took the same. Kept pages make repeated builds equal, as a renderer that rebuilds
// every frame sees them, and skip the kernel's zeroing. Nothing is kept unless asked
// (keep_freed_pages): a tool's peak memory is what its buffers need.

#include <cstddef>

namespace bvhlab {

inline constexpr std::size_t kHugePageBytes = std::size_t{2} << 20;

/* The most keep_freed_pages allows: the buffers of one SAH builder at 10^6 take about 250 MB. */
inline constexpr std::size_t kPoolKeepsAtMost = std::size_t{1} << 30;

/* Up to `bytes` (at most kPoolKeepsAtMost) of freed blocks are kept from now on, the oldest
   unmapped first beyond it; 0, the default, keeps none. */
void keep_freed_pages(std::size_t bytes) noexcept;
std::size_t freed_pages_kept_limit() noexcept;

/* A block of at least `bytes` (rounded up to whole huge pages), 2 MiB aligned, offered to the
   kernel for transparent huge pages or kept from them. A `keepable` block is kept when freed,
   within the limit, and a kept block of the same kind serves a request it fits within twice the
   size; the others are fresh pages from the kernel and go back to it when freed. While the
   process keeps freed pages, a keepable block within the limit is faulted in whole when it is
   mapped. Throws std::bad_alloc when the kernel has no memory, even once the kept blocks are
   unmapped. */
void* take_pages(std::size_t bytes, bool huge_pages, bool keepable);
/* Gives back a block take_pages returned; anything else aborts the process. */
void give_pages(void* block) noexcept;
/* Unmaps every kept block. */
void release_kept_pages() noexcept;
/* Bytes in kept blocks. */
std::size_t kept_page_bytes() noexcept;
/* Bytes mapped afresh since the process began; of them, only the keepable blocks within the
   limit were faulted in when mapped. */
std::size_t mapped_page_bytes() noexcept;

}  // namespace bvhlab
