#pragma once
// A short stable name for a text: 64-bit FNV-1a in 16 hex digits, the same
// on every run and machine (for a study's identity and the area cache's
// file names; not a defence against a crafted collision).
#include <string>

#include "bm/model/params.hpp"

namespace bm::cli {

std::string text_hash(const std::string& text);

// text_hash of model::hardware_json(p): the name of p's hardware, the key of
// its verilated build (regress --verilate) and of its synthesis (the area
// cache).
std::string hardware_hash(const model::Params& p);

}  // namespace bm::cli
