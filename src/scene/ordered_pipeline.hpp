// Parallel work with an in-order reduction, for the OBJ reader: consumes a count of jobs and
// two steps; runs produce(k) for every k on `threads` threads (the caller included) and
// consume(k) once per k in order of k, each on whichever thread is free then, never two at
// once. What produce(k) writes is consume(k)'s alone, so the result is the same for any
// thread count.
#pragma once

#include <cstddef>
#include <functional>

namespace phong {

// At most `window` jobs are produced ahead of the last one consumed (memory stays bounded).
// The first exception of consume (in order of k) or of produce is rethrown; nothing more is
// started after it.
void orderedPipeline(std::size_t count, int threads, std::size_t window,
                     const std::function<void(std::size_t)>& produce, const std::function<void(std::size_t)>& consume);

// 0 → all cores, else `threads` itself (at least 1).
int loaderThreads(int threads);

} // namespace phong
