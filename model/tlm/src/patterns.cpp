#include "bm/tlm/patterns.hpp"

#include <cmath>

namespace bm::tlm {

std::uint64_t pattern_hash(std::uint64_t seed, std::uint64_t stream, std::uint64_t index) {
  // splitmix64's finalizer: every input bit affects every output bit.
  std::uint64_t z = (seed << 40) + (stream << 32) + index + 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

bool pattern_event(std::uint64_t seed, std::uint64_t stream, std::uint64_t index,
                   double probability) {
  if (probability >= 1.0) return true;
  if (probability <= 0.0) return false;
  // q 2^64 as an integer threshold; 2^64 itself is excluded above.
  const auto threshold = static_cast<std::uint64_t>(std::ldexp(probability, 64));
  return pattern_hash(seed, stream, index) < threshold;
}

}  // namespace bm::tlm
