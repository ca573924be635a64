#pragma once
// The process's allocator setting for work made of many like trials (docs/performance.md,
// "Where a sweep case's time goes"). A trial allocates and frees buffers of a megabyte or
// more (a 120 001-sample channel is 0.96 MB); glibc's defaults serve each from a fresh mmap
// and return it on free, so every trial faulted its buffers in again: a quarter of a sweep's
// CPU was the kernel's page faults. Called once at the start of a process (gyrorig's main,
// the benchmarks), never by a library on its embedder's behalf.
#include <cstddef>

namespace gyrorig::core {

// Buffers up to this size come from the heap and are reused after free: glibc's largest
// accepted mmap threshold on 64-bit (half its 64 MiB per-thread heap), above any trial's.
inline constexpr std::size_t kHeapBufferMax_bytes = std::size_t{32} << 20;
// Free memory at a heap's top kept mapped for the next trial instead of returned at once.
inline constexpr std::size_t kKeptFreeTop_bytes = std::size_t{256} << 20;

// Sets both with mallopt; returns false if the C library refused either (a non-glibc libc
// has no mallopt and keeps its defaults: slower, not wrong).
bool keep_freed_buffers_for_reuse();

}  // namespace gyrorig::core
