#include "bm/cli/parallel.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ostream>
#include <utility>
#include <vector>

#include "bm/golden/parallel_for.hpp"

namespace bm::cli {

namespace {

constexpr std::chrono::milliseconds kRedrawInterval{100};

// Seconds up to a minute keep one decimal ("12.3 s"); longer runs read better
// in minutes or hours than as "4187.6 s".
std::string format_duration(double seconds) {
  char buf[64];
  if (seconds < 60.0) {
    std::snprintf(buf, sizeof buf, "%.1f s", seconds);
  } else if (seconds < 3600.0) {
    const long s = std::lround(seconds);
    std::snprintf(buf, sizeof buf, "%ld min %02ld s", s / 60, s % 60);
  } else {
    const long m = std::lround(seconds / 60.0);
    std::snprintf(buf, sizeof buf, "%ld h %02ld min", m / 60, m % 60);
  }
  return buf;
}

double seconds_between(std::chrono::steady_clock::time_point from,
                       std::chrono::steady_clock::time_point to) {
  return std::chrono::duration<double>(to - from).count();
}

}  // namespace

Progress::Progress(std::ostream& out, std::string what, std::size_t total, bool interactive,
                   std::string unit)
    : out_(out),
      what_(std::move(what)),
      unit_(std::move(unit)),
      total_(total),
      interactive_(interactive),
      start_(Clock::now()),
      last_draw_(start_) {
  // A first job can take long; on a terminal, show at once that work began.
  if (interactive_) draw(what_ + ": " + counts(), false);
}

std::string Progress::counts() const {
  std::string s = std::to_string(done_) + "/" + std::to_string(total_);
  if (!unit_.empty()) s += " " + unit_;
  return s;
}

std::string Progress::status_line(Clock::time_point now) const {
  const double elapsed = seconds_between(start_, now);
  std::string line = what_ + ": " + counts() + ", " + format_duration(elapsed) + " elapsed";
  if (done_ > 0 && done_ < total_) {
    // Assumes the remaining units cost what the finished ones did on average.
    const double left = elapsed / static_cast<double>(done_) * static_cast<double>(total_ - done_);
    line += ", ~" + format_duration(left) + " left";
  }
  return line;
}

void Progress::draw(const std::string& line, bool final_line) {
  if (interactive_) {
    std::string text = "\r" + line;
    if (line.size() < drawn_width_) text.append(drawn_width_ - line.size(), ' ');
    drawn_width_ = final_line ? 0 : line.size();
    out_ << text;
    if (final_line) out_ << '\n';
    out_.flush();
  } else {
    out_ << line << '\n';
  }
}

void Progress::advance() {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (finished_) return;
  ++done_;
  const Clock::time_point now = Clock::now();
  if (interactive_) {
    if (now - last_draw_ < kRedrawInterval) return;
    last_draw_ = now;
    draw(status_line(now), false);
    return;
  }
  // The last tenth is left to finish(), which reports the total time.
  if (done_ >= total_) return;
  const std::size_t tenths = done_ * 10 / total_;
  if (tenths <= tenths_reported_) return;
  tenths_reported_ = tenths;
  draw(status_line(now), false);
}

void Progress::finish() {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (finished_) return;
  finished_ = true;
  draw(what_ + ": " + counts() + " done in " +
           format_duration(seconds_between(start_, Clock::now())),
       true);
}

void run_parallel(std::size_t n, int threads, const std::function<void(std::size_t)>& job,
                  Progress* progress) {
  std::function<void()> advance;
  if (progress != nullptr) advance = [progress] { progress->advance(); };
  golden::parallel_for(n, threads, job, advance);
}

bool stderr_is_interactive() {
  return ::isatty(STDERR_FILENO) == 1 && std::getenv("CI") == nullptr;
}

}  // namespace bm::cli
