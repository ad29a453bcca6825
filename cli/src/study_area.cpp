#include "bm/cli/study_area.hpp"

#include <map>
#include <ostream>
#include <stdexcept>

#include "bm/model/params_json.hpp"

namespace bm::cli {

double texel_cache_bytes(const model::Params& p) {
  const model::MicroArchParams& m = p.microarchitecture;
  if (m.memory_system.kind == model::MemorySystemKind::kPrivate) {
    return static_cast<double>(m.cache_bytes) * m.pipes;
  }
  return static_cast<double>(m.memory_system.l1.bytes) * m.pipes + m.memory_system.l2.bytes;
}

const std::vector<std::string>& area_modes() {
  static const std::vector<std::string> modes = {"model", "synth", "off"};
  return modes;
}

void add_area_figures(const std::vector<StudyPoint>& points, std::vector<PointResult>& results,
                      const StudyAreaOptions& o, std::ostream& log) {
  if (o.mode == "off") return;
  std::map<std::size_t, const StudyPoint*> by_index;
  for (const StudyPoint& p : points) by_index[p.index] = &p;
  AreaSynthesis synthesis(o.synthesis);
  // Per hash: the figures, or the synthesis' error.
  std::map<std::string, model::AreaFigures> figures;
  std::map<std::string, std::string> errors;
  for (PointResult& r : results) {
    const auto it = by_index.find(r.index);
    if (!r.ok || it == by_index.end()) continue;
    const model::Params p = model::params_from_json(it->second->params);
    model::AreaFigures f;
    if (o.mode == "model") {
      try {
        f = model::estimate_area(p, model::committed_area_coefficients()).total;
      } catch (const std::invalid_argument& e) {
        r.ok = false;
        r.error = e.what();
        continue;
      }
    } else {
      const std::string hash = hardware_hash(p);
      if (errors.count(hash) == 0 && figures.count(hash) == 0) {
        try {
          figures[hash] = synthesis.figures(p);
        } catch (const std::runtime_error& e) {
          errors[hash] = e.what();
        }
      }
      if (errors.count(hash) > 0) {
        r.ok = false;
        r.error = errors[hash];
        continue;
      }
      f = figures[hash];
    }
    r.figures["area_cells"] = static_cast<std::int64_t>(f.cells + 0.5);
    r.figures["area_ffs"] = static_cast<std::int64_t>(f.ffs + 0.5);
    r.figures["area_levels"] = static_cast<std::int64_t>(f.levels + 0.5);
    // The texel caches are SRAM, which synthesis to gates does not see.
    const double sram = texel_cache_bytes(p);
    r.figures["sram_bytes"] = static_cast<std::int64_t>(sram);
    r.figures["area_total_cells"] =
        static_cast<std::int64_t>(f.cells + 8.0 * sram * kCellsPerSramBit + 0.5);
  }
  if (o.mode == "synth" && synthesis.synthesized() + synthesis.cached() > 0) {
    log << "  area: " << synthesis.synthesized() << " configuration(s) synthesized, "
        << synthesis.cached() << " from the cache\n";
  }
}

}  // namespace bm::cli
