#include "bm/cli/memory_context.hpp"

#include <sys/resource.h>

#include <exception>
#include <vector>

namespace bm::cli {

namespace {

constexpr std::size_t kMaxPhase = 200;

// Reserved up front, so that naming a phase never allocates on the way to
// reporting that memory ran out (a phase's own string is built before).
std::vector<std::string>& phases() {
  static std::vector<std::string> p = [] {
    std::vector<std::string> v;
    v.reserve(16);
    return v;
  }();
  return p;
}

// The innermost phase an exception left, kept for the message the top level
// prints after the phases have unwound; its capacity is reserved.
std::string& failed_phase() {
  static std::string f = [] {
    std::string s;
    s.reserve(kMaxPhase);
    return s;
  }();
  return f;
}

}  // namespace

MemoryContext::MemoryContext(std::string what) : uncaught_(std::uncaught_exceptions()) {
  // A new command's phases: what an earlier one left is forgotten.
  if (phases().empty()) failed_phase().clear();
  if (what.size() > kMaxPhase) what.resize(kMaxPhase);
  phases().push_back(std::move(what));
}

MemoryContext::~MemoryContext() {
  if (std::uncaught_exceptions() > uncaught_ && failed_phase().empty()) {
    failed_phase().assign(phases().back());  // fits the reserved capacity
  }
  phases().pop_back();
}

std::string MemoryContext::current() {
  if (!phases().empty()) return phases().back();
  return failed_phase();
}

std::string out_of_memory_message() {
  std::string m = "out of memory";
  const std::string phase = MemoryContext::current();
  if (!phase.empty()) m += " while " + phase;
  rusage usage{};
  if (getrusage(RUSAGE_SELF, &usage) == 0) {
    m += " (peak resident memory " + std::to_string(usage.ru_maxrss / 1024) + " MB)";
  }
  return m;
}

}  // namespace bm::cli
