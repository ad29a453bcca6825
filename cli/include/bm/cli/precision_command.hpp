#pragma once
// `bumpsim precision`: the fixed-point precision study. A base parameter set
// and a sweep (one or more keys over ranges or lists) give the points; each
// point renders the standard scenes through the datapath, in parallel, and
// reports quantization and algorithmic error apart, with CSV, JSON and SVG
// plots of error against bits and against table bytes.
#include <iosfwd>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace bm::cli {

struct PrecisionOptions {
  std::string params;               // base parameter file; empty: defaults
  std::vector<std::string> sweeps;  // "key=8:14", "key=off,table", ...
  std::string size = "128x128";     // image size of every standard scene
  std::string out_dir = "out/precision";
  int threads = 0;  // 0: one per hardware thread
};

CLI::App* add_precision_command(CLI::App& app, PrecisionOptions& options);
void run_precision(const PrecisionOptions& options, std::ostream& out, std::ostream& err);

}  // namespace bm::cli
