#pragma once
// The RTL units a parameter set's pipe is made of, for the area model: every
// unit instance of bm_pipe (rtl/bm_pipe.sv) with the values of its
// SystemVerilog parameters, as bm_pipe passes them, times the pipes of
// bm_top. The area model (area_model.hpp) sizes each from these values, and
// scripts/area-fit synthesizes each with them, so that what is fitted and
// what is evaluated are the same instances.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "bm/model/params.hpp"

namespace bm::model {

struct AreaUnitInstance {
  std::string instance;  // where it sits in bm_pipe: "l1_stage", "a1_light", ...
  std::string unit;      // the area model's unit: "padded_stage", "a1_to_angles", ...
  std::string module;    // the RTL module: "bm_padded_stage", ...
  int count = 1;         // copies in the whole pipe (pipes included)
  // Every parameter of the module that the pipe sets but its table files
  // (those the synthesis names itself), by SystemVerilog name.
  std::map<std::string, std::int64_t> parameters;
};

// The instances in pipe order (L1, L2, A1, A2, A3, state). The table-read
// delay of the state (one bit, StateReadOffset cycles) and bm_top's wiring
// are below the model's resolution and left out.
std::vector<AreaUnitInstance> area_units(const Params& p);

}  // namespace bm::model
