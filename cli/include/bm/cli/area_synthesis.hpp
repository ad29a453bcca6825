#pragma once
// The whole pipe (bm_top) synthesized by scripts/synth for one hardware
// configuration: Yosys cells, flip-flops and logic levels, cached in a
// folder as one JSON file per configuration, named by a hash of the
// parameter set's hardware part (model::hardware_json), so that no
// configuration is synthesized twice.
#include <string>

#include "bm/model/area_model.hpp"
#include "bm/cli/text_hash.hpp"
#include "bm/model/params.hpp"

namespace bm::cli {

struct AreaSynthesisOptions {
  std::string cache_dir;  // default_area_cache() when empty
  // The synthesis command, run as `<command> --params FILE --keep DIR bm_top`,
  // which prints a line "bm_top <cells> <flip-flops> <levels>" (scripts/synth
  // does). Empty: $BM_SYNTH if set, else the source tree's scripts/synth.
  std::string command;
};

// $XDG_CACHE_HOME/bumpsim/area, else $HOME/.cache/bumpsim/area.
std::string default_area_cache();
// The cache names p's hardware by hardware_hash (text_hash.hpp).

// Creates the cache folder and checks that it can be written: FileError
// "'<dir>': cannot write (--area-cache): <reason>" otherwise.
void prepare_area_cache(const AreaSynthesisOptions& o);

class AreaSynthesis {
 public:
  explicit AreaSynthesis(AreaSynthesisOptions o);
  // The figures of p's hardware: from the cache, or by running the command
  // (then stored in the cache). Throws std::runtime_error with the command
  // and its first line of output when the synthesis fails.
  model::AreaFigures figures(const model::Params& p);
  int synthesized() const { return synthesized_; }  // runs of the command so far
  int cached() const { return cached_; }            // answers from the cache so far

 private:
  AreaSynthesisOptions options_;
  int synthesized_ = 0;
  int cached_ = 0;
};

}  // namespace bm::cli
