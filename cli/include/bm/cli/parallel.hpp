#pragma once
// Running independent jobs (the points of a sweep) on worker threads, with a
// progress report on stderr that suits both a terminal and a CI log.
#include <chrono>
#include <cstddef>
#include <functional>
#include <iosfwd>
#include <mutex>
#include <string>

namespace bm::cli {

// Thread-safe progress report. On a terminal (interactive) one line is redrawn
// in place with '\r', at most about ten times a second, so that a fast sweep
// does not spend its time printing. In a log (non-interactive) a line is
// printed each time another tenth of the work is done, so a run adds at most
// eleven lines however many units it has. Lines read
//   "precision: 12/40 points, 3.1 s elapsed, ~7.2 s left"
// and finish() prints
//   "precision: 40/40 points done in 12.3 s".
// The unit ("points") is optional; without it the lines read "12/40, ...".
class Progress {
 public:
  Progress(std::ostream& out, std::string what, std::size_t total, bool interactive,
           std::string unit = {});
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  // One unit done.
  void advance();
  // Prints the final line; later calls of advance() and finish() print nothing.
  void finish();

 private:
  using Clock = std::chrono::steady_clock;

  std::string counts() const;
  std::string status_line(Clock::time_point now) const;
  void draw(const std::string& line, bool final_line);

  std::mutex mutex_;
  std::ostream& out_;
  const std::string what_;
  const std::string unit_;
  const std::size_t total_;
  const bool interactive_;
  const Clock::time_point start_;
  Clock::time_point last_draw_;
  std::size_t done_ = 0;
  std::size_t tenths_reported_ = 0;
  std::size_t drawn_width_ = 0;  // of the line on screen, to blank what a shorter one leaves
  bool finished_ = false;
};

// Runs job(i) for every i in [0, n) on `threads` threads (<= 0: one per
// hardware thread), the calling thread being one of them, and calls
// progress->advance() (if progress is not null) after each job that returns.
// Jobs are started in index order. Once a job throws, no further job starts;
// when all running jobs have ended, the exception of the lowest-index failed
// job is rethrown, so that a failing sweep reports the same error however many
// threads it uses. Results are the caller's: jobs write into storage sized
// beforehand and indexed by i.
void run_parallel(std::size_t n, int threads, const std::function<void(std::size_t)>& job,
                  Progress* progress);

// True if stderr is a terminal and the CI environment variable is unset: CI
// services set CI, and some of them attach a pseudo-terminal whose log would
// fill with redrawn lines.
bool stderr_is_interactive();

}  // namespace bm::cli
