#include "bm/tb/texture_port.hpp"

#include <algorithm>
#include <stdexcept>

#include "bm/tlm/texture_memory_module.hpp"

namespace bm::tb {

TexturePort::TexturePort(const model::HostStream& host, const model::Params& p)
    : texel_bytes_(model::texel_bytes(p)),
      bytes_(tlm::texture_bytes(*host.texture, p)),
      timing_(p.microarchitecture) {}

void TexturePort::request(tlm::Cycle cycle, std::uint64_t address) {
  if (address + static_cast<std::uint64_t>(texel_bytes_) > bytes_.size()) {
    throw std::out_of_range("texture request at byte " + std::to_string(address) +
                            " is outside the " + std::to_string(bytes_.size()) + "-byte texture");
  }
  const tlm::Cycle data = timing_.data_cycle(cycle, address, texel_bytes_);
  const tlm::Cycle r = std::max(data, last_response_ + 1);
  last_response_ = r;
  std::uint64_t word = 0;
  for (int b = 0; b < texel_bytes_; ++b) {
    word |= static_cast<std::uint64_t>(bytes_[address + static_cast<std::uint64_t>(b)]) << (8 * b);
  }
  pending_.push_back({r - 1, word});
}

bool TexturePort::response(tlm::Cycle cycle, std::uint64_t& word) const {
  if (pending_.empty() || pending_.front().drive != cycle) return false;
  word = pending_.front().word;
  return true;
}

void TexturePort::retire(tlm::Cycle cycle) {
  if (!pending_.empty() && pending_.front().drive == cycle) pending_.pop_front();
}

}  // namespace bm::tb
