#include "gyrorig/core/allocator.hpp"

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace gyrorig::core {

bool keep_freed_buffers_for_reuse() {
#if defined(__GLIBC__)
  // A fixed mmap threshold also stops glibc's own adjustment, which raises it only after a
  // buffer was mapped and unmapped once per size, and lowers the trim threshold with it.
  const bool mmap_set = mallopt(M_MMAP_THRESHOLD, static_cast<int>(kHeapBufferMax_bytes)) == 1;
  const bool trim_set = mallopt(M_TRIM_THRESHOLD, static_cast<int>(kKeptFreeTop_bytes)) == 1;
  return mmap_set && trim_set;
#else
  return false;
#endif
}

}  // namespace gyrorig::core
