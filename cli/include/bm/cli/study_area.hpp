#pragma once
// The area figures of a study's points (area_cells, area_ffs, area_levels,
// sram_bytes and area_total_cells):
// from the fitted area model (model/area_model.hpp), from the whole pipe's
// synthesis (area_synthesis.hpp, once per distinct hardware configuration,
// cached), or none.
#include <iosfwd>
#include <string>
#include <vector>

#include "bm/cli/area_synthesis.hpp"
#include "bm/cli/study.hpp"

namespace bm::cli {

struct StudyAreaOptions {
  std::string mode = "model";  // model | synth | off
  AreaSynthesisOptions synthesis;
};

// The texel caches' SRAM, which the pipe's synthesis to gates leaves out:
// the private cache or the shared system's L1 of every pipe, and its L2.
double texel_cache_bytes(const model::Params& p);
// An SRAM bit in the generic cells Yosys counts: a 6T bit cell with its
// share of the array's decoders and sense amplifiers is about a quarter of a
// simple logic cell's area (e.g. 0.12 um^2 against 0.5 um^2 in a 28 nm
// library); area_total_cells = area_cells + 8 sram_bytes x this.
inline constexpr double kCellsPerSramBit = 0.25;

// The modes --area takes, for the option's check and help.
const std::vector<std::string>& area_modes();

// Adds the area figures to every successful result whose point is in
// `points` (by index). With synth, each distinct hardware is synthesized at
// most once (and not at all when the cache has it); a line on `log` says how
// many ran. A synthesis that fails turns its points' results into failures
// naming it.
void add_area_figures(const std::vector<StudyPoint>& points, std::vector<PointResult>& results,
                      const StudyAreaOptions& o, std::ostream& log);

}  // namespace bm::cli
