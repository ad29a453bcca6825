#pragma once
// Sweeps over a parameter set: "--sweep key=values" options name a dotted
// parameter and the values it takes; the points of the sweep are the
// Cartesian product of the axes applied to a base parameter set. Every
// mistake a user can make on the command line is a UsageError that names the
// option text, so the command can report it in one line before any work runs.
#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace bm::cli {

struct SweepAxis {
  std::string key;  // dotted path into the parameter set: "angular_unit.angle_bits"
  std::vector<nlohmann::json> values;
};

// Most values one axis may take, and most points a sweep may expand to; both
// catch a typo (8:14000) before it turns into hours of work.
inline constexpr std::size_t kMaxSweepValues = 10000;
inline constexpr std::size_t kMaxSweepPoints = 100000;

// Parses "key=values", where values is one of
//   "8:14"        every integer from 8 to 14 inclusive,
//   "8:14:2"      the same with a step (8, 10, 12, 14),
//   "off,table"   a list; each item is a bool ("true"/"false"), an integer
//                 ("3", "-2"), another number ("0.5", "1e3") or else a string.
// A single item ("key=3") is a one-element list. A value without commas that
// contains ':' is always a range, so "key=a:b" is a bad range rather than a
// string. Whitespace around the key and items is ignored. An item repeated in a
// list is an error: it would only produce duplicate points.
SweepAxis parse_sweep(const std::string& spec);

// The points of the sweep in axis order, the last axis varying fastest; each
// is a copy of base with the axes' keys set. Each key must name an existing
// number, string or bool in base, and each value must have the same kind
// (integers and other numbers are both numbers). No axes gives one point, the
// base itself.
std::vector<nlohmann::json> expand_points(const nlohmann::json& base,
                                          const std::vector<SweepAxis>& axes);

// A short name for a point, for progress lines, CSV rows and plot legends:
// "angle_bits=10 renormalize=table". Each axis is named by the last component
// of its key, or by as many trailing components as it takes to tell two axes
// apart ("a.bits=8 b.bits=10"). Throws std::invalid_argument if point lacks a
// key.
std::string point_label(const std::vector<SweepAxis>& axes, const nlohmann::json& point);

}  // namespace bm::cli
