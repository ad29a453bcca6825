#pragma once
// Parameter files: JSON read from disk, checked key by key. An empty path
// means the defaults.
#include <nlohmann/json.hpp>
#include <string>

#include "bm/model/params.hpp"

namespace bm::cli {

// FileError for unreadable or malformed JSON, "'<path>': <key>: <problem>" for
// a parameter error.
model::Params load_params(const std::string& path);
nlohmann::json load_json_file(const std::string& path);

}  // namespace bm::cli
