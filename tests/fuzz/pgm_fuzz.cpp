// The PGM reader (P2 plain and P5 raw) behind load_height_map, which picks it
// by the magic bytes; the seeds are PGM files. FileError is its failure.
#include <cstddef>
#include <cstdint>

#include "bm/cli/image_io.hpp"
#include "fuzz_files.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = bm::fuzz::write_input("input.pgm", bm::fuzz::as_text(data, size));
  try {
    bm::cli::load_height_map(path);
  } catch (const bm::cli::FileError&) {
  }
  return 0;
}
