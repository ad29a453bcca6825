#include "bm/tb/texture_port.hpp"

#include <stdexcept>

#include "bm/tlm/memory_system_config.hpp"
#include "bm/tlm/texture_memory_module.hpp"

namespace bm::tb {

namespace {

std::vector<unsigned char> memory_image(const model::HostStream& host, const model::Params& p) {
  return host.mips != nullptr ? tlm::texture_bytes(*host.mips, p)
                              : tlm::texture_bytes(*host.texture, p);
}

}  // namespace

tlm::MemorySystemConfig texture_memory_config(const model::Params& p) {
  return tlm::memory_system_config(p);
}

std::vector<std::uint64_t> mip_level_addresses(const model::HostStream& host,
                                               const model::Params& p) {
  if (host.mips == nullptr) return {};
  return tlm::mip_level_bases(*host.mips, model::texel_bytes(p));
}

TextureMemory::TextureMemory(const model::HostStream& host, const model::Params& p)
    : texel_bytes_(model::texel_bytes(p)),
      bytes_(memory_image(host, p)),
      map_(tlm::texel_address_map(host, p)),
      system_(texture_memory_config(p)),
      pipes_(static_cast<std::size_t>(p.microarchitecture.pipes)) {}

std::uint64_t TextureMemory::word_at(std::uint64_t address) const {
  std::uint64_t word = 0;
  for (int b = 0; b < texel_bytes_; ++b) {
    word |= static_cast<std::uint64_t>(bytes_[address + static_cast<std::uint64_t>(b)]) << (8 * b);
  }
  return word;
}

void TextureMemory::offer(tlm::Cycle cycle, int pipe, std::uint64_t address) {
  Pipe& s = pipes_.at(static_cast<std::size_t>(pipe));
  if (s.waiting || s.offered) return;
  if (address + static_cast<std::uint64_t>(texel_bytes_) > bytes_.size()) {
    throw std::out_of_range("texture request at byte " + std::to_string(address) + " on cycle " +
                            std::to_string(cycle) + " is outside the " +
                            std::to_string(bytes_.size()) + "-byte texture");
  }
  s.offered = true;
  s.address = address;
}

void TextureMemory::present(tlm::Cycle cycle) {
  std::vector<tlm::MemoryRequest> requests;
  std::vector<std::size_t> from;
  for (std::size_t i = 0; i < pipes_.size(); ++i) {
    if (!pipes_[i].offered) continue;
    requests.push_back({static_cast<int>(i), map_.map(pipes_[i].address), texel_bytes_});
    from.push_back(i);
  }
  if (requests.empty()) return;
  const std::vector<tlm::MemoryResponse> answers = system_.arbitrate(cycle, requests);
  for (std::size_t k = 0; k < answers.size(); ++k) {
    Pipe& s = pipes_[from[k]];
    s.offered = false;
    s.waiting = true;
    s.accepted = answers[k].accepted;
    s.pending.push_back({answers[k].ready - 1, word_at(s.address)});
    ++requests_;
  }
}

bool TextureMemory::ready(tlm::Cycle cycle, int pipe) const {
  const Pipe& s = pipes_.at(static_cast<std::size_t>(pipe));
  return !s.waiting || s.accepted <= cycle;
}

bool TextureMemory::response(tlm::Cycle cycle, int pipe, std::uint64_t& word) const {
  const Pipe& s = pipes_.at(static_cast<std::size_t>(pipe));
  if (s.pending.empty() || s.pending.front().drive != cycle) return false;
  word = s.pending.front().word;
  return true;
}

void TextureMemory::retire(tlm::Cycle cycle) {
  for (Pipe& s : pipes_) {
    if (s.waiting && s.accepted <= cycle) s.waiting = false;
    if (!s.pending.empty() && s.pending.front().drive == cycle) s.pending.pop_front();
  }
}

bool TextureMemory::idle() const {
  for (const Pipe& s : pipes_) {
    if (s.waiting || s.offered || !s.pending.empty()) return false;
  }
  return true;
}

}  // namespace bm::tb
