#include "bm/tlm/texel_fetch_module.hpp"

#include <algorithm>

#include "bm/model/angle.hpp"

namespace bm::tlm {

std::uint64_t texel_address(const model::HostStream& host, const model::FragmentWord& f,
                            int texel_bytes) {
  return (static_cast<std::uint64_t>(f.texel_j) * static_cast<std::uint64_t>(host.texture->width) +
          static_cast<std::uint64_t>(f.texel_i)) *
         static_cast<std::uint64_t>(texel_bytes);
}

model::Texel decode_texel_word(const unsigned char* bytes, int texel_bytes,
                               const model::Params& p) {
  std::uint64_t word = 0;
  for (int b = 0; b < texel_bytes; ++b) word |= static_cast<std::uint64_t>(bytes[b]) << (8 * b);
  const int pb = p.host.texel_phi_bits;
  const std::uint64_t phi_mask = (std::uint64_t{1} << pb) - 1;
  const std::uint64_t theta_mask = (std::uint64_t{1} << p.host.texel_theta_bits) - 1;
  return {static_cast<std::int64_t>((word >> pb) & theta_mask),
          model::wrap_angle(static_cast<std::int64_t>(word & phi_mask), pb)};
}

TexelFetchModule::TexelFetchModule(sc_core::sc_module_name name, PipeContext& context)
    : StageModule(name, context),
      memory("memory"),
      timer_({1, 1, context.params->microarchitecture.a2_fifo_depth}, context.credits) {
  const model::MicroArchParams& m = context.params->microarchitecture;
  unloaded_latency_ = m.cache_bytes > 0 ? m.cache_hit_latency : m.memory_latency;
}

void TexelFetchModule::process(FragmentToken& t) {
  const model::Params& p = *context_.params;
  const int bytes = model::texel_bytes(p);
  const Cycle a = timer_.accept(t.ready);
  t.stamps.a2 = a;

  unsigned char data[8] = {};
  request_.set_command(::tlm::TLM_READ_COMMAND);
  request_.set_address(texel_address(*context_.host, t.fragment->word, bytes));
  request_.set_data_ptr(data);
  request_.set_data_length(static_cast<unsigned>(bytes));
  request_.set_streaming_width(static_cast<unsigned>(bytes));
  request_.set_byte_enable_ptr(nullptr);
  request_.set_dmi_allowed(false);
  // The annotated delay says when the request is issued; the memory adds the
  // time until the data arrive.
  const sc_core::sc_time now = sc_core::sc_time_stamp();
  sc_core::sc_time delay = context_.clock.at(a) - now;
  send(memory, request_, delay, name());
  const Cycle data_cycle = context_.clock.cycle_of(now + delay);

  const Cycle r = std::max(data_cycle, last_response_ + 1);
  memory_stall_ += r - (a + unloaded_latency_);
  last_response_ = r;
  timer_.arrived(r);
  t.stamps.a2_response = r;
  t.texel = decode_texel_word(data, bytes, p);
  t.ready = r;
}

void TexelFetchModule::returned(const FragmentToken& t) { timer_.popped(t.stamps.a3); }

}  // namespace bm::tlm
