// The grayscale PFM reader. FileError is its failure.
#include <cstddef>
#include <cstdint>

#include "bm/cli/image_io.hpp"
#include "fuzz_files.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = bm::fuzz::write_input("input.pfm", bm::fuzz::as_text(data, size));
  try {
    bm::cli::read_pfm(path);
  } catch (const bm::cli::FileError&) {
  }
  return 0;
}
