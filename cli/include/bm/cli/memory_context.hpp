#pragma once
// What the command is doing, for the one-line error when memory runs out:
// each large phase (importing a scene, converting a texture, building the
// host stream, simulating) names itself and the size it works on for as long
// as it runs, and `bumpsim` reports std::bad_alloc as "out of memory while
// <the innermost phase>" with the process's peak memory, instead of the bare
// "std::bad_alloc".
#include <string>

namespace bm::cli {

class MemoryContext {
 public:
  explicit MemoryContext(std::string what);
  ~MemoryContext();
  MemoryContext(const MemoryContext&) = delete;
  MemoryContext& operator=(const MemoryContext&) = delete;

  // The innermost phase; outside any, the innermost one an exception left
  // (so that the top level can name it), or "".
  static std::string current();

 private:
  int uncaught_;
};

// "out of memory while <phase> (peak resident memory N MB)".
std::string out_of_memory_message();

}  // namespace bm::cli
