// The area model: the pipe's unit instances, the evaluation of the
// coefficients, the least-squares fit and its error figures.
#include "bm/model/area_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "bm/model/area_fit.hpp"
#include "bm/model/area_units.hpp"
#include "bm/model/least_squares.hpp"

namespace bm::model {
namespace {

int count_of(const std::vector<AreaUnitInstance>& units, const std::string& unit) {
  int n = 0;
  for (const AreaUnitInstance& u : units) {
    if (u.unit == unit) n += u.count;
  }
  return n;
}

const AreaUnitInstance& instance(const std::vector<AreaUnitInstance>& units,
                                 const std::string& name) {
  for (const AreaUnitInstance& u : units) {
    if (u.instance == name) return u;
  }
  throw std::logic_error("no instance " + name);
}

TEST(AreaUnits, TheDefaultPipeAsBmPipeBuildsIt) {
  const std::vector<AreaUnitInstance> units = area_units(Params{});
  // l1_ii = 2: the shared rotator; vectors: L2 interpolates, A1 converts twice.
  EXPECT_EQ(count_of(units, "l1_rotate_shared"), 1);
  EXPECT_EQ(count_of(units, "l1_rotate"), 0);
  EXPECT_EQ(count_of(units, "a1_to_angles"), 2);
  EXPECT_EQ(count_of(units, "padded_stage"), 4);
  EXPECT_EQ(count_of(units, "a2_fetch"), 1);
  EXPECT_EQ(count_of(units, "renormalize_table"), 0);
  // L1's set-up: l' and h' of three vertices, 2 x 9 x 16 bits, behind the
  // shared rotator (3 cycles) in a stage of latency 4 and depth 32.
  const AreaUnitInstance& l1 = instance(units, "l1_stage");
  EXPECT_EQ(l1.parameters.at("Width"), 288);
  EXPECT_EQ(l1.parameters.at("UnitLatency"), 3);
  EXPECT_EQ(l1.parameters.at("Latency"), 4);
  EXPECT_EQ(l1.parameters.at("Depth"), 32);
  // A1 of l' carries the flags and the fragment's fields: 2 + 1 + 32 + 32.
  EXPECT_EQ(instance(units, "a1_light").parameters.at("UserWidth"), 67);
  EXPECT_EQ(instance(units, "a1_half").parameters.at("UserWidth"), 1);
  EXPECT_EQ(instance(units, "state").parameters.at("Fragments"), 4 + 28 + 24 + 6);
}

TEST(AreaUnits, AnglesRenormalizationFilterAndPipes) {
  Params angle;
  angle.light_unit.domain = Domain::kAngle;
  const auto a = area_units(angle);
  EXPECT_EQ(count_of(a, "a1_to_angles"), 6);  // per vertex in L1, none per fragment
  EXPECT_EQ(count_of(a, "l2_angles"), 1);
  EXPECT_EQ(count_of(a, "l2_interpolate"), 0);

  Params renorm;
  renorm.light_unit.renormalize = Renormalize::kNewton;
  renorm.angular_unit.sampler = golden::SamplerMode::kTrilinear;
  renorm.microarchitecture.pipes = 3;
  const auto r = area_units(renorm);
  EXPECT_EQ(count_of(r, "renormalize_newton"), 3);
  EXPECT_EQ(count_of(r, "a2_filter_trilinear"), 3);
  EXPECT_EQ(count_of(r, "a2_fetch"), 0);
  EXPECT_EQ(count_of(r, "padded_stage"), 12);
}

// Coefficients chosen by hand for the state unit alone.
AreaCoefficients hand_coefficients() {
  return area_coefficients_from_json(nlohmann::json::parse(R"json({"units": {"state": {
      "size_features": ["1", "SB*Cf", "R*Es", "SB*log2(Frag)", "log2(Tri)"],
      "cells": [100, 2, 3, 4, 5],
      "ffs": [10, 1, 0, 1, 1],
      "level_features": ["1", "log2(Frag)"],
      "levels": [3, 0.5]}}})json"));
}

TEST(AreaModel, EvaluatesTheCoefficientsOnTheFeatures) {
  // The default state unit: SB = 1, Cf = 10, R = 1, Es = 12, 62 fragments
  // (6 bits), 32 triangles (6 bits).
  const AreaFigures f =
      unit_area(hand_coefficients(), "state", instance(area_units(Params{}), "state").parameters);
  EXPECT_DOUBLE_EQ(f.cells, 100 + 2 * 10 + 3 * 12 + 4 * 6 + 5 * 6);
  EXPECT_DOUBLE_EQ(f.ffs, 10 + 10 + 0 + 6 + 6);
  EXPECT_DOUBLE_EQ(f.levels, 3 + 0.5 * 6);
  // A unit without coefficients is named.
  EXPECT_THROW(estimate_area(Params{}, hand_coefficients()), std::invalid_argument);
}

TEST(AreaModel, CommittedCoefficientsOfTheDefaultStateByHand) {
  // model/data/area_coefficients.json's state unit (rounded), at SB = 1,
  // Cf = 10, R = 1, Es = 12, log2(Frag) = log2(Tri) = 6; Yosys gives this
  // unit 364 cells, 38 flip-flops and 25 levels (model/data/area_train.jsonl).
  const AreaFigures f = unit_area(committed_area_coefficients(), "state",
                                  instance(area_units(Params{}), "state").parameters);
  EXPECT_NEAR(f.cells, 253.4036 + 2.5302 * 10 + 1.3258 * 12 + 11.5844 * 6 + 0.2198 * 6, 0.01);
  EXPECT_NEAR(f.ffs, 7.3946 + 2.0771 * 10 - 0.0289 * 12 + 1.3695 * 6 + 0.3288 * 6, 0.01);
  EXPECT_NEAR(f.levels, 19.6667 + 1.0 * 6, 0.01);
}

TEST(AreaModel, CommittedCoefficientsCoverEveryUnitAndScaleWithPipes) {
  const AreaCoefficients& c = committed_area_coefficients();
  for (const std::string& unit : area_model_units()) EXPECT_EQ(c.units.count(unit), 1u) << unit;
  Params one, two;
  two.microarchitecture.pipes = 2;
  const AreaEstimate a = estimate_area(one, c), b = estimate_area(two, c);
  EXPECT_GT(a.total.cells, 0);
  EXPECT_NEAR(b.total.cells, 2 * a.total.cells, 1e-6 * a.total.cells);
  EXPECT_NEAR(b.total.ffs, 2 * a.total.ffs, 1e-6 * a.total.ffs);
  EXPECT_DOUBLE_EQ(b.total.levels, a.total.levels);  // side by side: no deeper
  double cells = 0, levels = 0;
  for (const UnitAreaEstimate& u : a.units) {
    cells += u.instance.count * u.each.cells;
    levels = std::max(levels, u.each.levels);
  }
  EXPECT_DOUBLE_EQ(a.total.cells, cells);
  EXPECT_DOUBLE_EQ(a.total.levels, levels);
}

TEST(AreaModel, RefusesCoefficientsForOtherFeatures) {
  auto j = to_json(hand_coefficients());
  j["units"]["state"]["size_features"][1] = "SB*Cf*2";
  EXPECT_THROW(area_coefficients_from_json(j), std::invalid_argument);
  j = to_json(hand_coefficients());
  j["units"]["state"]["cells"].erase(0);
  EXPECT_THROW(area_coefficients_from_json(j), std::invalid_argument);
  j = to_json(hand_coefficients());
  j["units"]["adder"] = j["units"]["state"];
  EXPECT_THROW(area_coefficients_from_json(j), std::invalid_argument);
}

TEST(LeastSquares, SolvesAnOverdeterminedSystemExactly) {
  // y = 3 - 2 x1 + 0.5 x2, features of very different scales.
  std::vector<std::vector<double>> rows;
  std::vector<double> y;
  for (double x1 : {1.0, 2.0, 7.0}) {
    for (double x2 : {100.0, 5000.0, 20000.0}) {
      rows.push_back({1.0, x1, x2});
      y.push_back(3 - 2 * x1 + 0.5 * x2);
    }
  }
  const std::vector<double> b = least_squares(rows, y);
  ASSERT_EQ(b.size(), 3u);
  EXPECT_NEAR(b[0], 3, 1e-9);
  EXPECT_NEAR(b[1], -2, 1e-9);
  EXPECT_NEAR(b[2], 0.5, 1e-12);
}

TEST(LeastSquares, RefusesTooFewRowsAndDependentFeatures) {
  EXPECT_THROW(least_squares({{1, 2}}, {3}), std::invalid_argument);
  EXPECT_THROW(least_squares({{1, 2}, {1, 2}, {1, 2}}, {1, 2, 3}), std::invalid_argument);
  EXPECT_THROW(least_squares({{1, 2}, {1}}, {1, 2}), std::invalid_argument);
}

TEST(AreaFit, ReproducesKnownCoefficientsFromSyntheticSamples) {
  // Samples of the padded stage made from known coefficients: the fit must
  // give them back, and its error on further such samples is 0.
  const std::vector<double> cells = {50, 3, 2.5, 1.5, 7, 4};
  const std::vector<double> ffs = {10, 1, 1, 1, 2, 2};
  const std::vector<double> levels = {4, 1.5};
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> width(4, 300), depth(1, 64), pad(0, 9), ii(1, 4);
  const auto sample = [&] {
    AreaSample s;
    s.unit = "padded_stage";
    const int unit_latency = 2;
    s.parameters = {{"Width", width(rng)},
                    {"Depth", depth(rng)},
                    {"UnitLatency", unit_latency},
                    {"Latency", unit_latency + pad(rng)},
                    {"Ii", ii(rng)}};
    const UnitFeatures f = unit_features(s.unit, s.parameters);
    for (std::size_t i = 0; i < f.size.size(); ++i) {
      s.measured.cells += cells[i] * f.size[i];
      s.measured.ffs += ffs[i] * f.size[i];
    }
    for (std::size_t i = 0; i < f.levels.size(); ++i) s.measured.levels += levels[i] * f.levels[i];
    return s;
  };
  std::vector<AreaSample> train, heldout;
  for (int k = 0; k < 20; ++k) train.push_back(sample());
  for (int k = 0; k < 5; ++k) heldout.push_back(sample());
  const AreaCoefficients c = fit_area_model(train);
  const UnitCoefficients& u = c.units.at("padded_stage");
  for (std::size_t i = 0; i < cells.size(); ++i) {
    EXPECT_NEAR(u.cells[i], cells[i], 1e-6 * (1 + std::abs(cells[i]))) << i;
    EXPECT_NEAR(u.ffs[i], ffs[i], 1e-6 * (1 + std::abs(ffs[i]))) << i;
  }
  EXPECT_NEAR(u.levels[0], levels[0], 1e-6);
  EXPECT_NEAR(u.levels[1], levels[1], 1e-6);
  const std::vector<AreaError> e = area_errors(c, heldout);
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].samples, 5u);
  EXPECT_LT(e[0].max_percent.cells, 1e-6);
  EXPECT_LT(e[0].max_percent.levels, 1e-6);
}

TEST(AreaFit, NamesTheUnitItCannotFit) {
  AreaSample s;
  s.unit = "state";
  s.parameters = instance(area_units(Params{}), "state").parameters;
  s.measured = {100, 10, 5};
  try {
    fit_area_model({s, s, s, s, s, s});
    FAIL() << "fitted six equal samples";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("unit state"), std::string::npos) << e.what();
  }
}

TEST(AreaFit, ErrorsArePercentOfTheMeasurement) {
  AreaCoefficients c = hand_coefficients();
  AreaSample s;
  s.unit = "state";
  s.parameters = instance(area_units(Params{}), "state").parameters;
  const AreaFigures model = unit_area(c, "state", s.parameters);
  s.measured = {model.cells * 2, model.ffs / 2, model.levels};
  const std::vector<AreaError> e = area_errors(c, {s});
  ASSERT_EQ(e.size(), 1u);
  EXPECT_NEAR(e[0].mean_percent.cells, 50, 1e-9);
  EXPECT_NEAR(e[0].max_percent.ffs, 100, 1e-9);
  EXPECT_NEAR(e[0].mean_percent.levels, 0, 1e-9);
}

}  // namespace
}  // namespace bm::model
