#include "bm/model/area_fit.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "bm/model/least_squares.hpp"

namespace bm::model {

AreaSample area_sample_from_json(const nlohmann::json& j) {
  AreaSample s;
  try {
    s.unit = j.at("unit").get<std::string>();
    s.parameters = j.at("parameters").get<std::map<std::string, std::int64_t>>();
    s.measured.cells = j.at("cells").get<double>();
    s.measured.ffs = j.at("ffs").get<double>();
    s.measured.levels = j.at("levels").get<double>();
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(std::string("area sample: ") + e.what());
  }
  return s;
}

AreaCoefficients fit_area_model(const std::vector<AreaSample>& samples) {
  std::map<std::string, std::vector<const AreaSample*>> by_unit;
  for (const AreaSample& s : samples) by_unit[s.unit].push_back(&s);
  AreaCoefficients c;
  for (const auto& [unit, list] : by_unit) {
    std::vector<std::vector<double>> size, levels;
    std::vector<double> cells, ffs, depth;
    for (const AreaSample* s : list) {
      const UnitFeatures f = unit_features(unit, s->parameters);
      size.push_back(f.size);
      levels.push_back(f.levels);
      cells.push_back(s->measured.cells);
      ffs.push_back(s->measured.ffs);
      depth.push_back(s->measured.levels);
    }
    try {
      c.units[unit] = {least_squares(size, cells), least_squares(size, ffs),
                       least_squares(levels, depth)};
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("area fit: unit " + unit + ": " + e.what());
    }
  }
  return c;
}

std::vector<AreaError> area_errors(const AreaCoefficients& c,
                                   const std::vector<AreaSample>& samples) {
  std::map<std::string, AreaError> by_unit;
  const auto percent = [](double model, double measured) {
    return measured != 0.0 ? 100.0 * std::abs(model - measured) / measured
                           : 100.0 * std::abs(model);
  };
  for (const AreaSample& s : samples) {
    const AreaFigures m = unit_area(c, s.unit, s.parameters);
    AreaError& e = by_unit[s.unit];
    e.unit = s.unit;
    ++e.samples;
    const double pc = percent(m.cells, s.measured.cells);
    const double pf = percent(m.ffs, s.measured.ffs);
    const double pl = percent(m.levels, s.measured.levels);
    e.mean_percent.cells += pc;
    e.mean_percent.ffs += pf;
    e.mean_percent.levels += pl;
    e.max_percent.cells = std::max(e.max_percent.cells, pc);
    e.max_percent.ffs = std::max(e.max_percent.ffs, pf);
    e.max_percent.levels = std::max(e.max_percent.levels, pl);
  }
  std::vector<AreaError> out;
  for (const std::string& unit : area_model_units()) {
    auto it = by_unit.find(unit);
    if (it == by_unit.end()) continue;
    AreaError e = it->second;
    const double n = static_cast<double>(e.samples);
    e.mean_percent.cells /= n;
    e.mean_percent.ffs /= n;
    e.mean_percent.levels /= n;
    out.push_back(e);
  }
  return out;
}

}  // namespace bm::model
