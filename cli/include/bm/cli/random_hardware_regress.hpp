#pragma once
// `bumpsim regress --random-hardware N --seed S`: N random hardware
// configurations (random_hardware.hpp), each verilated once into the build
// cache (hardware_build.hpp) and regressed there by its own bumpsim-regress
// with the frames and options of this command line, under the drawn
// backpressure, bubbles and texture memory. Each configuration's parameter
// file, log and report go to <out-dir>/config-<k>/; a failing one's
// parameter file reproduces it, and the summary prints the command. The
// engines: local (one verilation at a time, since each uses every core, and
// up to --jobs regressions beside it) and slurm (a job-array task per
// configuration, slurm_array.hpp).
#include <iosfwd>
#include <string>
#include <vector>

#include "bm/cli/regress_command.hpp"

namespace bm::cli {

// True when every configuration passed.
bool run_random_hardware_regress(const RegressOptions& options, std::ostream& out,
                                 std::ostream& err);

// `args` without the options named in `with_value` (and the value that
// follows each, or after '=') and in `flags`.
std::vector<std::string> without_options(const std::vector<std::string>& args,
                                         const std::vector<std::string>& with_value,
                                         const std::vector<std::string>& flags);

}  // namespace bm::cli
