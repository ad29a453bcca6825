#include "bm/cli/parallel.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace bm::cli {
namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

bool starts_with(const std::string& s, const std::string& prefix) {
  return s.compare(0, prefix.size(), prefix) == 0;
}

// ---------------------------------------------------------------------------
// run_parallel

class ParallelThreads : public ::testing::TestWithParam<int> {};

TEST_P(ParallelThreads, RunsEveryIndexExactlyOnce) {
  constexpr std::size_t kJobs = 1000;
  std::vector<std::atomic<int>> runs(kJobs);
  run_parallel(
      kJobs, GetParam(), [&](std::size_t i) { runs[i].fetch_add(1); }, nullptr);
  for (std::size_t i = 0; i < kJobs; ++i) EXPECT_EQ(runs[i].load(), 1) << "index " << i;
}

TEST_P(ParallelThreads, ResultsByIndex) {
  std::vector<std::size_t> squares(257, 0);
  run_parallel(
      squares.size(), GetParam(), [&](std::size_t i) { squares[i] = i * i; }, nullptr);
  for (std::size_t i = 0; i < squares.size(); ++i) EXPECT_EQ(squares[i], i * i);
}

TEST_P(ParallelThreads, AdvancesProgressOncePerJob) {
  std::ostringstream out;
  Progress progress(out, "test", 50, false);
  run_parallel(
      50, GetParam(), [](std::size_t) {}, &progress);
  progress.finish();
  const std::vector<std::string> lines = lines_of(out.str());
  ASSERT_FALSE(lines.empty());
  EXPECT_TRUE(starts_with(lines.back(), "test: 50/50 done in ")) << lines.back();
}

TEST_P(ParallelThreads, PropagatesAnExceptionAndSkipsTheRest) {
  constexpr std::size_t kJobs = 10000;
  std::atomic<std::size_t> started{0};
  const auto job = [&](std::size_t i) {
    started.fetch_add(1);
    if (i == 5) throw std::runtime_error("job 5 failed");
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  };
  try {
    run_parallel(kJobs, GetParam(), job, nullptr);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "job 5 failed");
  }
  if (GetParam() == 1) {
    EXPECT_EQ(started.load(), 6u);
  } else {
    EXPECT_LT(started.load(), kJobs);
  }
}

// The prefix keeps the names under the Parallel* filter.
INSTANTIATE_TEST_SUITE_P(Parallel, ParallelThreads, ::testing::Values(1, 2, 8),
                         [](const ::testing::TestParamInfo<int>& info) {
                           return std::to_string(info.param);
                         });

TEST(Parallel, DefaultThreadCountRunsEverything) {
  for (const int threads : {0, -1}) {
    std::atomic<int> count{0};
    run_parallel(
        100, threads, [&](std::size_t) { count.fetch_add(1); }, nullptr);
    EXPECT_EQ(count.load(), 100);
  }
}

TEST(Parallel, UsesSeveralThreads) {
  std::mutex mutex;
  std::vector<std::thread::id> ids;
  run_parallel(
      8, 4,
      [&](std::size_t) {
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        const std::lock_guard<std::mutex> lock(mutex);
        ids.push_back(std::this_thread::get_id());
      },
      nullptr);
  std::sort(ids.begin(), ids.end());
  EXPECT_GT(std::unique(ids.begin(), ids.end()) - ids.begin(), 1);
}

TEST(Parallel, NoJobsIsANoOp) {
  bool called = false;
  run_parallel(
      0, 4, [&](std::size_t) { called = true; }, nullptr);
  EXPECT_FALSE(called);
}

TEST(Parallel, MoreThreadsThanJobs) {
  std::vector<std::atomic<int>> runs(3);
  run_parallel(
      3, 64, [&](std::size_t i) { runs[i].fetch_add(1); }, nullptr);
  for (const auto& r : runs) EXPECT_EQ(r.load(), 1);
}

TEST(Parallel, LowestFailedIndexWins) {
  // Job 0 is always started (indices are handed out in order) but fails
  // last; its error is still the one reported.
  const auto job = [](std::size_t i) {
    if (i == 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      throw std::runtime_error("zero");
    }
    if (i == 1) throw std::runtime_error("one");
  };
  try {
    run_parallel(100, 8, job, nullptr);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "zero");
  }
}

TEST(Parallel, PropagatesNonStandardExceptions) {
  EXPECT_THROW(run_parallel(
                   10, 3,
                   [](std::size_t i) {
                     if (i == 7) throw 42;
                   },
                   nullptr),
               int);
}

TEST(Parallel, EveryJobFailing) {
  EXPECT_THROW(run_parallel(
                   1000, 8, [](std::size_t) { throw std::logic_error("x"); }, nullptr),
               std::logic_error);
}

// ---------------------------------------------------------------------------
// Progress

TEST(Progress, NonInteractivePrintsATenthAtATime) {
  std::ostringstream out;
  Progress progress(out, "precision", 40, false, "points");
  for (int k = 0; k < 40; ++k) progress.advance();
  progress.finish();
  const std::vector<std::string> lines = lines_of(out.str());
  // 10%, 20%, ..., 90%, then the final line.
  ASSERT_EQ(lines.size(), 10u) << out.str();
  EXPECT_TRUE(starts_with(lines[0], "precision: 4/40 points, ")) << lines[0];
  EXPECT_TRUE(starts_with(lines[8], "precision: 36/40 points, ")) << lines[8];
  EXPECT_NE(lines[0].find(" s elapsed, ~"), std::string::npos) << lines[0];
  EXPECT_NE(lines[0].find(" s left"), std::string::npos) << lines[0];
  EXPECT_TRUE(starts_with(lines.back(), "precision: 40/40 points done in ")) << lines.back();
  EXPECT_EQ(lines.back().substr(lines.back().size() - 2), " s");
  EXPECT_EQ(out.str().find('\r'), std::string::npos);
}

TEST(Progress, NonInteractiveLineCountIsBounded) {
  for (const std::size_t total : {1u, 2u, 3u, 7u, 10u, 11u, 99u, 1000u, 12345u}) {
    std::ostringstream out;
    Progress progress(out, "p", total, false);
    for (std::size_t k = 0; k < total; ++k) progress.advance();
    progress.finish();
    const std::vector<std::string> lines = lines_of(out.str());
    EXPECT_LE(lines.size(), 11u) << "total " << total;
    EXPECT_EQ(lines.size(), std::min<std::size_t>(total, 10)) << "total " << total;
    EXPECT_EQ(lines.back().rfind(
                  "p: " + std::to_string(total) + "/" + std::to_string(total) + " done in ", 0),
              0u)
        << lines.back();
  }
}

TEST(Progress, FinalLineFormat) {
  std::ostringstream out;
  Progress progress(out, "precision", 0, false);
  progress.finish();
  EXPECT_EQ(out.str(), "precision: 0/0 done in 0.0 s\n");
}

TEST(Progress, FinishOnlyOnce) {
  std::ostringstream out;
  Progress progress(out, "p", 2, false);
  progress.advance();
  progress.advance();
  progress.finish();
  progress.advance();
  progress.finish();
  EXPECT_EQ(lines_of(out.str()).size(), 2u) << out.str();
}

TEST(Progress, ReportsPartialCountWhenFinishedEarly) {
  std::ostringstream out;
  Progress progress(out, "p", 10, false);
  for (int k = 0; k < 3; ++k) progress.advance();
  progress.finish();
  EXPECT_TRUE(starts_with(lines_of(out.str()).back(), "p: 3/10 done in "));
}

TEST(Progress, InteractiveRedrawsOneLineAndIsThrottled) {
  std::ostringstream out;
  const auto start = std::chrono::steady_clock::now();
  {
    Progress progress(out, "precision", 100000, true, "points");
    for (int k = 0; k < 100000; ++k) progress.advance();
    progress.finish();
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::string text = out.str();
  // Exactly one newline, at the end: everything else redraws in place.
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1);
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n');
  const auto redraws = std::count(text.begin(), text.end(), '\r');
  // Initial line, at most ten a second, final line (plus slack for rounding).
  EXPECT_LE(redraws, 3 + static_cast<long>(seconds * 10)) << seconds << " s";
  const std::string last = text.substr(text.rfind('\r') + 1);
  EXPECT_TRUE(starts_with(last, "precision: 100000/100000 points done in ")) << last;
}

TEST(Progress, InteractiveBlanksLeftoversOfLongerLines) {
  std::ostringstream out;
  Progress progress(out, "p", 3, true);
  std::this_thread::sleep_for(std::chrono::milliseconds(120));
  progress.advance();  // "p: 1/3, 0.1 s elapsed, ~0.2 s left" replaces "p: 0/3"
  progress.finish();   // shorter than the line before it
  const std::string text = out.str();
  const std::size_t first = text.find('\r', 1);
  ASSERT_NE(first, std::string::npos) << text;
  const std::size_t last = text.rfind('\r');
  ASSERT_GT(last, first) << text;
  const std::string previous = text.substr(first + 1, last - first - 1);
  const std::string final_line = text.substr(last + 1, text.size() - last - 2);
  EXPECT_EQ(final_line.size(), previous.size()) << "'" << previous << "' then '" << final_line;
  EXPECT_NE(final_line.find("done in"), std::string::npos);
}

TEST(Progress, ConcurrentAdvances) {
  std::ostringstream out;
  Progress progress(out, "p", 8000, false);
  std::vector<std::thread> threads;
  for (int t = 0; t < 8; ++t) {
    threads.emplace_back([&] {
      for (int k = 0; k < 1000; ++k) progress.advance();
    });
  }
  for (std::thread& t : threads) t.join();
  progress.finish();
  const std::vector<std::string> lines = lines_of(out.str());
  EXPECT_EQ(lines.size(), 10u);
  EXPECT_TRUE(starts_with(lines.back(), "p: 8000/8000 done in "));
}

TEST(Progress, CiIsNeverInteractive) {
  const char* old = std::getenv("CI");
  const std::string saved = old != nullptr ? old : "";
  ::setenv("CI", "true", 1);
  EXPECT_FALSE(stderr_is_interactive());
  if (old != nullptr) {
    ::setenv("CI", saved.c_str(), 1);
  } else {
    ::unsetenv("CI");
  }
}

}  // namespace
}  // namespace bm::cli
