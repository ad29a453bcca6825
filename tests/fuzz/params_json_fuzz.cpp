// params_from_json on whatever JSON the input parses to (input that is not
// JSON is skipped), and the parameter set it accepts written back and read
// again: to_json and params_from_json must agree. ParamError is the failure.
#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>

#include "bm/model/params.hpp"
#include "bm/model/params_json.hpp"
#include "fuzz_files.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const nlohmann::json j = nlohmann::json::parse(bm::fuzz::as_text(data, size), nullptr,
                                                 /*allow_exceptions=*/false);
  if (j.is_discarded()) return 0;
  try {
    const bm::model::Params p = bm::model::params_from_json(j);
    const nlohmann::json written = bm::model::to_json(p);
    if (bm::model::to_json(bm::model::params_from_json(written)) != written) {
      bm::fuzz::broken("an accepted parameter set reads back as itself");
    }
  } catch (const bm::model::ParamError&) {
  }
  return 0;
}
