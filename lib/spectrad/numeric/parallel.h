#pragma once
// A parallel loop over an index range, on std::threads (the batch paths of color/batch.h).
//
// [0, n) is cut into contiguous chunks of at least `grain` indices; fn(begin, end) runs once
// per chunk, on up to `threads` threads (0: all hardware threads; never more threads than
// chunks, and the caller's thread is one of them). The first exception thrown by fn is
// rethrown on the caller's thread after every worker has stopped (workers stop taking chunks
// once one has failed). Results must not depend on the chunking: fn writes only to its own
// indices.
#include <cstddef>
#include <functional>

namespace spectrad::numeric {

/// Returns the number of threads used.
int parallel_for(std::size_t n, std::size_t grain, const std::function<void(std::size_t, std::size_t)>& fn,
                 int threads = 0);

}  // namespace spectrad::numeric
