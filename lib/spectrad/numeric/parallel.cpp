#include "spectrad/numeric/parallel.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace spectrad::numeric {

int parallel_for(std::size_t n, std::size_t grain, const std::function<void(std::size_t, std::size_t)>& fn,
                 int threads) {
  if (n == 0) return 0;
  grain = std::max<std::size_t>(grain, 1);
  const std::size_t hw = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t want = threads > 0 ? static_cast<std::size_t>(threads) : hw;
  const std::size_t max_chunks = (n + grain - 1) / grain;
  const std::size_t nthreads = std::max<std::size_t>(1, std::min(want, max_chunks));
  if (nthreads == 1) {
    fn(0, n);
    return 1;
  }
  // A few chunks per thread, so a slow chunk does not leave the others idle.
  const std::size_t chunks = std::min(max_chunks, nthreads * 4);
  const std::size_t size = (n + chunks - 1) / chunks;
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr first;
  std::mutex m;
  auto worker = [&] {
    for (;;) {
      if (failed.load(std::memory_order_relaxed)) return;
      const std::size_t c = next.fetch_add(1);
      const std::size_t b = c * size;
      if (b >= n) return;
      try {
        fn(b, std::min(n, b + size));
      } catch (...) {
        const std::lock_guard<std::mutex> lock(m);
        if (!first) first = std::current_exception();
        failed = true;
        return;
      }
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(nthreads - 1);
  for (std::size_t i = 1; i < nthreads; ++i) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (first) std::rethrow_exception(first);
  return static_cast<int>(nthreads);
}

}  // namespace spectrad::numeric
