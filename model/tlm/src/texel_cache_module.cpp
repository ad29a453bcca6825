#include "bm/tlm/texel_cache_module.hpp"

#include <cstring>

#include "bm/tlm/stage_module.hpp"

namespace bm::tlm {

TexelCacheModule::TexelCacheModule(sc_core::sc_module_name name, const PipeContext& context)
    : sc_core::sc_module(name),
      in("in"),
      memory("memory"),
      context_(context),
      line_bytes_(context.params->microarchitecture.cache_line_bytes),
      ways_(context.params->microarchitecture.cache_ways),
      tags_(context.params->microarchitecture.cache_bytes, line_bytes_, ways_),
      lines_(static_cast<std::size_t>(context.params->microarchitecture.cache_bytes)) {
  in.register_b_transport(this, &TexelCacheModule::b_transport);
}

void TexelCacheModule::b_transport(::tlm::tlm_generic_payload& payload, sc_core::sc_time& delay) {
  const std::uint64_t address = payload.get_address();
  const unsigned length = payload.get_data_length();
  const std::uint64_t line = address / static_cast<std::uint64_t>(line_bytes_);
  const std::uint64_t offset = address % static_cast<std::uint64_t>(line_bytes_);
  if (payload.get_command() != ::tlm::TLM_READ_COMMAND ||
      offset + length > static_cast<std::uint64_t>(line_bytes_)) {
    payload.set_response_status(::tlm::TLM_COMMAND_ERROR_RESPONSE);
    return;
  }
  const sc_core::sc_time now = sc_core::sc_time_stamp();
  const Cycle issue = context_.clock.cycle_of(now + delay);
  const CacheTags::Lookup where = tags_.lookup(address);
  unsigned char* data = &lines_[(where.set * static_cast<std::uint64_t>(ways_) +
                                 static_cast<std::uint64_t>(where.way)) *
                                static_cast<std::uint64_t>(line_bytes_)];
  Cycle ready = issue;
  if (!where.hit) {
    fill_.set_command(::tlm::TLM_READ_COMMAND);
    fill_.set_address(line * static_cast<std::uint64_t>(line_bytes_));
    fill_.set_data_ptr(data);
    fill_.set_data_length(static_cast<unsigned>(line_bytes_));
    fill_.set_streaming_width(static_cast<unsigned>(line_bytes_));
    fill_.set_byte_enable_ptr(nullptr);
    sc_core::sc_time fill_delay = delay;
    send(memory, fill_, fill_delay, name());
    ready = context_.clock.cycle_of(now + fill_delay);
  }
  std::memcpy(payload.get_data_ptr(), data + offset, length);
  delay = context_.clock.at(ready + context_.params->microarchitecture.cache_hit_latency) - now;
  payload.set_response_status(::tlm::TLM_OK_RESPONSE);
}

}  // namespace bm::tlm
