// load_params on a file holding the input: JSON syntax, duplicate keys,
// hostile values and every parameter check. ParamError is the failure for
// content, FileError for a file that cannot be read.
#include <cstddef>
#include <cstdint>

#include "bm/cli/image_io.hpp"
#include "bm/cli/params_file.hpp"
#include "bm/model/params.hpp"
#include "fuzz_files.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = bm::fuzz::write_input("params.json", bm::fuzz::as_text(data, size));
  try {
    bm::cli::load_params(path);
  } catch (const bm::model::ParamError&) {
  } catch (const bm::cli::FileError&) {
  }
  return 0;
}
