#include "bm/tlm/texture_memory_module.hpp"

#include <algorithm>
#include <cstring>

namespace bm::tlm {

std::vector<unsigned char> texture_bytes(const model::AngularTexture& texture,
                                         const model::Params& p) {
  const model::TexelWordFormat format = model::texel_word_format(p);
  if (texture.format() == format) {
    return std::vector<unsigned char>(texture.bytes(), texture.bytes() + texture.byte_count());
  }
  const auto bytes = static_cast<std::size_t>(format.bytes);
  std::vector<unsigned char> out(texture.texels() * bytes);
  std::size_t k = 0;
  for (int j = 0; j < texture.height; ++j) {
    for (int i = 0; i < texture.width; ++i, ++k) {
      const std::uint64_t word = model::pack_texel(texture.at(i, j), format);
      for (std::size_t b = 0; b < bytes; ++b) {
        out[k * bytes + b] = static_cast<unsigned char>(word >> (8 * b));
      }
    }
  }
  return out;
}

std::vector<std::uint64_t> mip_level_bases(const model::VectorMipChain& chain, int texel_bytes) {
  std::vector<std::uint64_t> bases;
  std::uint64_t next = 0;
  for (const model::VectorTexture& level : chain.levels) {
    bases.push_back(next);
    next += level.data.size() * static_cast<std::uint64_t>(texel_bytes);
  }
  return bases;
}

std::vector<unsigned char> texture_bytes(const model::VectorMipChain& chain,
                                         const model::Params& p) {
  const int bytes = model::texel_bytes(p);
  std::vector<unsigned char> out;
  for (const model::VectorTexture& level : chain.levels) {
    for (const model::VectorTexel& t : level.data) {
      const std::uint64_t word = model::pack_vector_texel(t, p.host.texel_vector_bits);
      for (int b = 0; b < bytes; ++b) out.push_back(static_cast<unsigned char>(word >> (8 * b)));
    }
  }
  return out;
}

TextureMemoryModule::TextureMemoryModule(sc_core::sc_module_name name, const PipeContext& context)
    : sc_core::sc_module(name),
      socket("socket"),
      context_(context),
      port_(context.params->microarchitecture.memory_latency,
            context.params->microarchitecture.memory_bytes_per_cycle) {
  const model::HostStream& host = *context.host;
  const model::Params& p = *context.params;
  if (host.mips == nullptr && host.texture->format() == model::texel_word_format(p)) {
    bytes_ = host.texture->bytes();
    size_ = host.texture->byte_count();
  } else {
    own_ = host.mips != nullptr ? texture_bytes(*host.mips, p) : texture_bytes(*host.texture, p);
    bytes_ = own_.data();
    size_ = own_.size();
  }
  socket.register_b_transport(this, &TextureMemoryModule::b_transport);
  port_.record_busy(context.memory_busy);
}

void TextureMemoryModule::b_transport(::tlm::tlm_generic_payload& payload,
                                      sc_core::sc_time& delay) {
  if (payload.get_command() != ::tlm::TLM_READ_COMMAND) {
    payload.set_response_status(::tlm::TLM_COMMAND_ERROR_RESPONSE);
    return;
  }
  if (payload.get_byte_enable_ptr() != nullptr ||
      payload.get_streaming_width() != payload.get_data_length()) {
    payload.set_response_status(::tlm::TLM_BYTE_ENABLE_ERROR_RESPONSE);
    return;
  }
  const std::uint64_t address = payload.get_address();
  const unsigned length = payload.get_data_length();
  if (length == 0) {
    payload.set_response_status(::tlm::TLM_GENERIC_ERROR_RESPONSE);
    return;
  }
  // A cache line read may run past the last texel: those bytes read as zero.
  if (address >= size_) {
    payload.set_response_status(::tlm::TLM_ADDRESS_ERROR_RESPONSE);
    return;
  }
  const std::size_t available = std::min<std::size_t>(length, size_ - address);
  unsigned char* data = payload.get_data_ptr();
  const unsigned char* from = bytes_ + address;
  if (length <= 8) {
    // A texel (the nearest A2's every request): bytes by hand, no library
    // calls for two of them.
    for (std::size_t b = 0; b < length; ++b) data[b] = b < available ? from[b] : 0;
  } else {
    std::memcpy(data, from, available);
    std::memset(data + available, 0, length - available);
  }

  const sc_core::sc_time now = sc_core::sc_time_stamp();
  const Cycle issue = context_.clock.cycle_of(now + delay);
  delay = context_.clock.at(port_.serve(issue, static_cast<int>(length))) - now;
  payload.set_response_status(::tlm::TLM_OK_RESPONSE);
}

}  // namespace bm::tlm
