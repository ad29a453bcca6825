#include "bm/cli/params_file.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "bm/cli/image_io.hpp"
#include "bm/model/params_json.hpp"

namespace bm::cli {

nlohmann::json load_json_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw FileError("'" + path + "': cannot open: " + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  try {
    return nlohmann::json::parse(text.str());
  } catch (const nlohmann::json::parse_error& e) {
    // nlohmann's message names the byte offset and the token.
    throw FileError("'" + path + "': not valid JSON: " + e.what());
  }
}

model::Params load_params(const std::string& path) {
  if (path.empty()) return model::Params{};
  const nlohmann::json j = load_json_file(path);
  try {
    return model::params_from_json(j);
  } catch (const model::ParamError& e) {
    throw model::ParamError("'" + path + "': " + e.what());
  }
}

}  // namespace bm::cli
