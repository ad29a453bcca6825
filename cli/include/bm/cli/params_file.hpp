#pragma once
// Parameter files: JSON read from disk, checked key by key. An empty path
// means the defaults.
#include <nlohmann/json.hpp>
#include <string>

#include "bm/model/params.hpp"

namespace bm::cli {

// FileError for a file that cannot be read (missing, a directory);
// model::ParamError "'<path>': ..." for everything wrong with its content:
// JSON syntax, numbers beyond a double (1e400), duplicate keys, and then
// "'<path>': <key>: <problem>" for a parameter error. Values quoted in the
// messages are shortened (quoted_text.hpp).
model::Params load_params(const std::string& path);
nlohmann::json load_json_file(const std::string& path);

}  // namespace bm::cli
