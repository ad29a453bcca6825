#pragma once
// Random hardware configurations for `bumpsim regress --random-hardware`:
// every key of the hardware part of the parameter set (model::hardware_json:
// widths, roundings, table sizes, renormalization, domain, sampler, pipes,
// each stage's latency, initiation interval and FIFO depth, state buffers,
// table write rate) drawn over ranges the RTL can be built with, and an
// environment to run it in (sink backpressure, source bubbles, pattern
// seed, the texture memory). A draw that model::validate or
// model::rtl_pipe_latency_error refuses is drawn again, and counted.
#include <cstdint>
#include <string>
#include <vector>

#include "bm/cli/text_hash.hpp"

#include "bm/model/params.hpp"

namespace bm::cli {

struct RandomHardware {
  int index = 0;  // 0 .. count - 1
  model::Params params;
  int redraws = 0;                    // draws refused before this one
  std::vector<std::string> refusals;  // why each was refused (the validation's message)
};

// Configuration `index` of `seed`: the same (seed, index) always gives the
// same configuration, and configuration k of N is configuration k of N + 1.
RandomHardware draw_random_hardware(std::uint64_t seed, int index);
std::vector<RandomHardware> draw_random_hardware_set(std::uint64_t seed, int count);

// The key of a configuration's verilated build: hardware_hash (text_hash.hpp).

}  // namespace bm::cli
