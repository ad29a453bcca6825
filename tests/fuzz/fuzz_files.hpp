#pragma once
// Files for the harnesses whose reader takes a path: each process writes its
// inputs into a temporary folder of its own (removed at exit), so harnesses
// and libFuzzer's parallel jobs never share a file. The folder lies in
// $TMPDIR, else /dev/shm (memory, no disk write per input), else /tmp.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace bm::fuzz {

// The process's folder, created on first use.
const std::string& scratch_dir();

// Writes bytes to scratch_dir()/name, replacing it, and returns its path.
std::string write_input(const std::string& name, std::string_view bytes);

// Removes scratch_dir()/name if it exists.
void remove_input(const std::string& name);

inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// Splits text at the first occurrence of separator: {before, after}; after is
// empty and found false when it does not occur.
struct SplitText {
  std::string_view head;
  std::string_view tail;
  bool found = false;
};
SplitText split_at(std::string_view text, std::string_view separator);

// A property the harness checks does not hold: says which on stderr and
// aborts, so libFuzzer keeps the input.
[[noreturn]] void broken(const char* property);

}  // namespace bm::fuzz
