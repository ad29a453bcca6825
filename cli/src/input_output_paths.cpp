#include "bm/cli/input_output_paths.hpp"

#include <sys/stat.h>

#include "bm/cli/option_values.hpp"

namespace bm::cli {

void refuse_overwriting_inputs(const std::vector<NamedPath>& outputs,
                               const std::vector<NamedPath>& inputs) {
  for (const NamedPath& in : inputs) {
    struct stat input {};
    // An input that does not exist cannot be overwritten; its reader reports it.
    if (in.path.empty() || ::stat(in.path.c_str(), &input) != 0) continue;
    for (const NamedPath& out : outputs) {
      struct stat output {};
      if (out.path.empty() || ::stat(out.path.c_str(), &output) != 0) continue;
      if (input.st_dev == output.st_dev && input.st_ino == output.st_ino) {
        throw UsageError(out.option + ": '" + out.path + "' is the input of " + in.option +
                         "; write the output elsewhere");
      }
    }
  }
}

}  // namespace bm::cli
