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
  std::string scenes = "flat,plane,sphere,torus";  // of the standard scenes
  std::string weights;                // "1,1,2,1": per scene; empty: by pixels
  std::vector<std::string> targets;   // "within1=99.5", "psnr=50", "bytes=4096"
  double ambient = 0.05;              // the scenes' material
  double specular = 0.3;
  double shininess = 32.0;
  std::string maps;   // folder for the error maps; empty: none
  bool propose = false;  // the narrowest widths meeting the targets
};

CLI::App* add_precision_command(CLI::App& app, PrecisionOptions& options);
void run_precision(const PrecisionOptions& options, std::ostream& out, std::ostream& err);

}  // namespace bm::cli
