#pragma once
// The fitted area model: for each RTL unit of the pipe, its Yosys cells,
// flip-flops and logic levels (longest topological path) as a linear
// function of features drawn from the unit's structure (an adder grows with
// its width, a multiplier with the product of its widths, a register or a
// FIFO with width times depth, a table with entries times bits). The
// coefficients are fitted on synthesized units (area_fit.hpp,
// scripts/area-fit) and committed as model/data/area_coefficients.json,
// which the build embeds.
//
// The pipe's cells and flip-flops are the sums over its unit instances
// (area_units.hpp); its levels are the deepest unit's, since every unit's
// inputs and outputs are registered.
#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bm/model/area_units.hpp"
#include "bm/model/params.hpp"

namespace bm::model {

struct AreaFigures {
  double cells = 0.0;
  double ffs = 0.0;
  double levels = 0.0;
};

// A unit's features: one set for cells and flip-flops, one for levels.
// Every set starts with the constant "1".
struct UnitFeatures {
  std::vector<double> size;
  std::vector<double> levels;
};

// The units the model knows, in pipe order.
const std::vector<std::string>& area_model_units();
// The names of a unit's features ("W*D", "log2(D)", ...), in order.
const std::vector<std::string>& size_feature_names(const std::string& unit);
const std::vector<std::string>& level_feature_names(const std::string& unit);
// Throws std::invalid_argument for an unknown unit or a missing parameter.
UnitFeatures unit_features(const std::string& unit,
                           const std::map<std::string, std::int64_t>& parameters);

struct UnitCoefficients {
  std::vector<double> cells;   // one per size feature
  std::vector<double> ffs;     // one per size feature
  std::vector<double> levels;  // one per level feature
};

struct AreaCoefficients {
  std::map<std::string, UnitCoefficients> units;
};

// {"units": {"<unit>": {"size_features": [...], "cells": [...], "ffs": [...],
//  "level_features": [...], "levels": [...]}}}; the feature names must be the
// model's (a file fitted for other features is refused). Throws
// std::invalid_argument naming the problem.
AreaCoefficients area_coefficients_from_json(const nlohmann::json& j);
nlohmann::json to_json(const AreaCoefficients& c);
// The committed coefficients (model/data/area_coefficients.json).
const AreaCoefficients& committed_area_coefficients();

// One unit's figures (cells and flip-flops at least 0, levels at least 1).
// Throws std::invalid_argument for a unit the coefficients lack.
AreaFigures unit_area(const AreaCoefficients& c, const std::string& unit,
                      const std::map<std::string, std::int64_t>& parameters);

struct UnitAreaEstimate {
  AreaUnitInstance instance;
  AreaFigures each;  // one copy
};

struct AreaEstimate {
  std::vector<UnitAreaEstimate> units;
  AreaFigures total;  // cells and flip-flops: the sums of count x each; levels: the deepest
};

AreaEstimate estimate_area(const Params& p, const AreaCoefficients& c);

}  // namespace bm::model
