#include "bm/golden/parallel_for.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

namespace bm::golden {

void parallel_for(std::size_t n, int threads, const std::function<void(std::size_t)>& job,
                  const std::function<void()>& after_each) {
  if (n == 0) return;
  std::size_t workers =
      threads > 0 ? static_cast<std::size_t>(threads) : std::thread::hardware_concurrency();
  workers = std::clamp<std::size_t>(workers, 1, n);

  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::mutex failure_mutex;
  std::size_t failure_index = n;
  std::exception_ptr failure;

  const auto work = [&] {
    while (!failed.load(std::memory_order_relaxed)) {
      const std::size_t i = next.fetch_add(1, std::memory_order_relaxed);
      if (i >= n) return;
      try {
        job(i);
        if (after_each) after_each();
      } catch (...) {
        const std::lock_guard<std::mutex> lock(failure_mutex);
        if (i < failure_index) {
          failure_index = i;
          failure = std::current_exception();
        }
        failed.store(true, std::memory_order_relaxed);
      }
    }
  };

  std::vector<std::thread> pool;
  pool.reserve(workers - 1);
  for (std::size_t t = 1; t < workers; ++t) {
    try {
      pool.emplace_back(work);
    } catch (const std::system_error&) {
      // Out of threads: the ones already started, and this one, do the rest.
      break;
    }
  }
  work();
  for (std::thread& thread : pool) thread.join();
  if (failure) std::rethrow_exception(failure);
}

void parallel_rows(int rows, const std::function<void(int, int)>& job, int block) {
  if (rows <= 0) return;
  block = std::max(block, 1);
  const auto blocks = static_cast<std::size_t>((rows + block - 1) / block);
  parallel_for(blocks, 0, [&](std::size_t b) {
    const int first = static_cast<int>(b) * block;
    job(first, std::min(rows, first + block));
  });
}

}  // namespace bm::golden
