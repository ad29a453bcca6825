#pragma once
// Fitting the area model (area_model.hpp) to synthesized units, and its
// error on units it was not fitted on. A sample is one unit synthesized at
// one set of parameters: Yosys' cells, flip-flops and longest path.
#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bm/model/area_model.hpp"

namespace bm::model {

struct AreaSample {
  std::string unit;
  std::map<std::string, std::int64_t> parameters;
  AreaFigures measured;
};

// {"unit": ..., "parameters": {...}, "cells": n, "ffs": n, "levels": n}
// (other keys are ignored). Throws std::invalid_argument naming the problem.
AreaSample area_sample_from_json(const nlohmann::json& j);

// Least squares per unit over its samples. Throws std::invalid_argument for
// a unit whose samples cannot fix its coefficients (too few, or a feature
// that does not vary independently), naming the unit.
AreaCoefficients fit_area_model(const std::vector<AreaSample>& samples);

// The model's relative error on samples, per unit: |model - measured| /
// measured, in percent (a measured 0 counts the model's figure as the error).
struct AreaError {
  std::string unit;
  std::size_t samples = 0;
  AreaFigures mean_percent;
  AreaFigures max_percent;
};
std::vector<AreaError> area_errors(const AreaCoefficients& c,
                                   const std::vector<AreaSample>& samples);

}  // namespace bm::model
