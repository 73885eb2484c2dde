// Prefetching for writing: the lines a pass is about to store into, fetched while it still works
// on the ones before — the image's next row pair in the fragment stage, the next 16 triangle
// records in primitive assembly. Where another renderer's frame or other work has pushed them
// out of the caches (the speed suite's turns), each store otherwise waited for its line from
// memory when it reached it, one after another (docs/design-notes.md, "Session 14").
#pragma once

#include <cstddef>
#include <cstdint>

namespace phong::soft {

// PREFETCHW: the cache line at p into this core's cache, owned, as a store would take it. A read
// prefetch (prefetcht0) in its place gave back most of the gain. Call only where
// avx512Available(): every AVX-512 CPU has the instruction, which GCC emits for
// __builtin_prefetch only in files compiled for it (these are not).
inline void prefetchForWriting(const void* p) { asm volatile("prefetchw %0" ::"m"(*static_cast<const char*>(p))); }

// Every line of [p, p + bytes).
inline void prefetchRangeForWriting(const void* p, std::size_t bytes) {
    if (bytes == 0) return;
    const auto* first = static_cast<const char*>(p);
    const auto* last = first + bytes - 1;
    for (const char* q = first - (reinterpret_cast<std::uintptr_t>(first) & 63); q <= last; q += 64)
        prefetchForWriting(q);
}

} // namespace phong::soft
