// The allocator setting of a sweep's process: a trial-sized buffer comes from the heap, not
// from its own mmap, and stays mapped after free for the next trial to reuse.
#include <gtest/gtest.h>
#include <malloc.h>

#include <cstdlib>
#include <cstring>

#include "gyrorig/core/allocator.hpp"

namespace {

using gyrorig::core::keep_freed_buffers_for_reuse;

// Larger than glibc's default 128 KiB mmap threshold, smaller than the kept heap buffers.
constexpr std::size_t kTrialBuffer_bytes = std::size_t{16} << 20;

TEST(Allocator, TrialSizedBuffersComeFromTheHeapAndStayMappedAfterFree) {
#if defined(__SANITIZE_ADDRESS__)
  // AddressSanitizer replaces glibc's allocator: its mallopt does nothing and returns 0, and
  // mallinfo2 reports glibc's unused arena, so there is no setting to test (scripts/sanitize.sh).
  GTEST_SKIP() << "the allocator is AddressSanitizer's, not glibc's";
#endif
  ASSERT_TRUE(keep_freed_buffers_for_reuse());
  const auto mapped_before = mallinfo2().hblkhd;
  void* buffer = std::malloc(kTrialBuffer_bytes);
  ASSERT_NE(buffer, nullptr);
  std::memset(buffer, 1, kTrialBuffer_bytes);
  // Without the setting this buffer is an mmap of its own (hblkhd grows by its size).
  EXPECT_EQ(mallinfo2().hblkhd, mapped_before);
  std::free(buffer);
  // Without the setting the heap's free top above 128 KiB would be returned to the kernel.
  EXPECT_GE(mallinfo2().fordblks, kTrialBuffer_bytes);
}

}  // namespace
