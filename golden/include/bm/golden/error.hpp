#pragma once
// Invalid input to a reference function: a degenerate triangle, a zero-length
// light, a NaN. The message is one line that names the problem; the CLI
// prints it as it is.
#include <stdexcept>
#include <string>

namespace bm::golden {

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace bm::golden
