#include "bm/tlm/texture_memory_module.hpp"

#include <algorithm>
#include <cstring>

namespace bm::tlm {

std::vector<unsigned char> texture_bytes(const model::AngularTexture& texture,
                                         const model::Params& p) {
  const int bytes = model::texel_bytes(p);
  const int pb = p.host.texel_phi_bits;
  std::vector<unsigned char> out(texture.data.size() * static_cast<std::size_t>(bytes));
  for (std::size_t k = 0; k < texture.data.size(); ++k) {
    const model::Texel& t = texture.data[k];
    const std::uint64_t word = (static_cast<std::uint64_t>(t.theta) << pb) |
                               (static_cast<std::uint64_t>(t.phi) & ((std::uint64_t{1} << pb) - 1));
    for (int b = 0; b < bytes; ++b) {
      out[k * static_cast<std::size_t>(bytes) + static_cast<std::size_t>(b)] =
          static_cast<unsigned char>(word >> (8 * b));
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

namespace {

std::vector<unsigned char> memory_image(const model::HostStream& host, const model::Params& p) {
  return host.mips != nullptr ? texture_bytes(*host.mips, p) : texture_bytes(*host.texture, p);
}

}  // namespace

TextureMemoryModule::TextureMemoryModule(sc_core::sc_module_name name, const PipeContext& context)
    : sc_core::sc_module(name),
      socket("socket"),
      context_(context),
      bytes_(memory_image(*context.host, *context.params)),
      port_(context.params->microarchitecture.memory_latency,
            context.params->microarchitecture.memory_bytes_per_cycle) {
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
  if (address >= bytes_.size()) {
    payload.set_response_status(::tlm::TLM_ADDRESS_ERROR_RESPONSE);
    return;
  }
  const std::size_t available = std::min<std::size_t>(length, bytes_.size() - address);
  unsigned char* data = payload.get_data_ptr();
  const unsigned char* from = bytes_.data() + address;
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
