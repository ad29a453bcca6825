#pragma once
// Independent jobs on worker threads: the points of a sweep, or the row
// blocks of a texture conversion (a 4096x4096 map is 16.8 million texels, each
// an atan2 or two, so one thread per core pays off). The golden layer holds it
// because it is the lowest one; every layer above may use it.
#include <cstddef>
#include <functional>

namespace bm::golden {

// Runs job(i) for every i in [0, n) on `threads` threads (<= 0: one per
// hardware thread), the calling thread being one of them, and calls
// after_each() (if set) after each job that returns. Jobs are started in index
// order. Once a job throws, no further job starts; when all running jobs have
// ended, the exception of the lowest-index failed job is rethrown, so that a
// failure reads the same however many threads run. Results are the caller's:
// jobs write into storage sized beforehand and indexed by i.
void parallel_for(std::size_t n, int threads, const std::function<void(std::size_t)>& job,
                  const std::function<void()>& after_each = {});

// parallel_for over the rows [0, rows) of an image, in blocks of `block`
// consecutive rows: job(first_row, end_row). The first failing block (in row
// order) is the one whose exception is rethrown, so a per-texel check reports
// the first bad texel in row-major order, as a serial loop would.
void parallel_rows(int rows, const std::function<void(int, int)>& job, int block = 32);

}  // namespace bm::golden
