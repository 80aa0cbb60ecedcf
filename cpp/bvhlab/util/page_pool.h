#pragma once
// The pages of the large buffers (buffer.h), mapped from the kernel in blocks of whole huge pages
// and kept when a buffer is freed, for the next buffer of about that size. A kernel with free page
// reporting hands freed memory back to the hypervisor, which backs it anew at its next touch,
// not always with huge pages: on this project's VM a SAH build at 10^6 whose buffers were handed
// back and touched again took 1.5-2x as long as one on kept pages. Kept pages make repeated
// builds equal, as a renderer that rebuilds every frame sees them, and skip the kernel's zeroing.
// By default no more memory is held than the buffers held at once: a request that no kept block
// fits unmaps every kept block first, so a tool's peak memory is what its buffers need. The
// benchmarks, which time builds of several builders in turn rather than measure memory, keep up
// to kPoolKeepsAtMost past such a request (keep_pages_past_a_miss).

#include <cstddef>

namespace bvhlab {

/* Kept blocks beyond this many bytes are unmapped, oldest first: the buffers of the SAH builders
   at 10^6 take about 250 MB a builder. */
inline constexpr std::size_t kPoolKeepsAtMost = std::size_t{1} << 30;

/* How many bytes of kept blocks stay mapped when a request fits none (the oldest are unmapped
   first): 0 unless set, at most kPoolKeepsAtMost. */
void keep_pages_past_a_miss(std::size_t bytes) noexcept;

/* A block of at least `bytes` (rounded up to whole 2 MiB pages), 2 MiB aligned, offered to the
   kernel for transparent huge pages or kept from them; a kept block of the same kind when one
   fits within twice the size. Throws std::bad_alloc when the kernel has no memory. */
void* take_pages(std::size_t bytes, bool huge_pages);
/* Gives back a block take_pages returned. */
void give_pages(void* block) noexcept;
/* Unmaps every kept block: the next buffers get fresh pages from the kernel. */
void release_kept_pages() noexcept;
/* Bytes in kept blocks. */
std::size_t kept_page_bytes() noexcept;
/* Bytes mapped afresh since the process began: a buffer that grows it got fresh pages. */
std::size_t mapped_page_bytes() noexcept;

}  // namespace bvhlab
