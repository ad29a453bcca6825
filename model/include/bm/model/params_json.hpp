#pragma once
// The parameter set as JSON: {"host": {...}, "light_unit": {...},
// "angular_unit": {...}}. Reading starts from the defaults, so a file names
// only what it changes; unknown keys and wrong types are errors naming the
// key, and the result is validated.
#include <nlohmann/json.hpp>
#include <string>

#include "bm/model/params.hpp"

namespace bm::model {

nlohmann::json to_json(const Params& p);
Params params_from_json(const nlohmann::json& j);

// The hardware part of the parameter set (every key but the environment's,
// EnvironmentParams): what a verilated RTL build fixes. Two sets describe the
// same hardware exactly when these are equal.
nlohmann::json hardware_json(const Params& p);
bool same_hardware(const Params& a, const Params& b);
// `hardware` run in another environment.
Params with_environment(const Params& hardware, const EnvironmentParams& environment);

// Derived figures for reports: the tables and their bytes.
nlohmann::json derived_json(const Params& p);

}  // namespace bm::model
