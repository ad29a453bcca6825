#pragma once
// A short stable name for a text: 64-bit FNV-1a in 16 hex digits, the same
// on every run and machine (for a study's identity and the area cache's
// file names; not a defence against a crafted collision).
#include <string>

namespace bm::cli {

std::string text_hash(const std::string& text);

}  // namespace bm::cli
