#include "bm/tlm/texel_fetch_module.hpp"

#include <algorithm>

#include "bm/model/angle.hpp"
#include "bm/model/cordic.hpp"
#include "bm/tlm/sink_module.hpp"
#include "bm/tlm/texture_memory_module.hpp"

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
      timer_({1, 1, context.params->microarchitecture.a2_fifo_depth}, context.credits,
             context.batch),
      texel_bytes_(model::texel_bytes(*context.params)) {
  const model::MicroArchParams& m = context.params->microarchitecture;
  if (m.memory_system.kind == model::MemorySystemKind::kShared) {
    const model::MemorySystemParams& ms = m.memory_system;
    unloaded_latency_ = ms.l1.bytes > 0   ? ms.l1.hit_latency
                        : ms.l2.bytes > 0 ? ms.l2.hit_latency
                                          : ms.dram.row_hit_latency;
  } else {
    unloaded_latency_ = m.cache_bytes > 0 ? m.cache_hit_latency : m.memory_latency;
  }
  request_.set_extension(&accept_);
  if (!context.credits) {
    // Loosely timed, A2's pops (A3's accepts) come back only with the
    // batch. A3 and the sink depend on nothing but A2's output and the
    // sink's ready pattern, so their recurrence, run here on A2's arrivals
    // (a shadow of A3's timer, credits and all), gives the pops exactly.
    struct Tail {
      StageTimer a3;
      Cycle last_sink = -1;
    };
    auto tail = std::make_shared<Tail>(Tail{StageTimer(m.a3, true)});
    const int pipe = context.pipe;
    const model::MicroArchParams* mp = &m;
    timer_.bound_pops_by([tail, pipe, mp](Cycle earliest) {
      const Cycle a3 = tail->a3.accept(earliest);
      const Cycle done = tail->a3.done(a3);
      tail->a3.arrived(done);
      tail->last_sink = sink_ready_cycle(*mp, pipe, std::max(done, tail->last_sink + 1));
      tail->a3.popped(tail->last_sink);
      return a3;
    });
  }
  if (context.host->mips != nullptr) {
    level_bases_ = mip_level_bases(*context.host->mips, model::texel_bytes(*context.params));
  }
}

TexelFetchModule::~TexelFetchModule() { request_.clear_extension(&accept_); }

Cycle TexelFetchModule::read(Cycle issue, std::uint64_t address, int bytes, unsigned char* data) {
  issue = std::max(issue, last_accepted_ + 1);
  accept_.accepted = -1;
  request_.set_command(::tlm::TLM_READ_COMMAND);
  request_.set_address(address);
  request_.set_data_ptr(data);
  request_.set_data_length(static_cast<unsigned>(bytes));
  request_.set_streaming_width(static_cast<unsigned>(bytes));
  request_.set_byte_enable_ptr(nullptr);
  request_.set_dmi_allowed(false);
  // The annotated delay says when the request is issued; the memory adds the
  // time until the data arrive.
  const sc_core::sc_time now = sc_core::sc_time_stamp();
  sc_core::sc_time delay = context_.clock.at(issue) - now;
  send(memory, request_, delay, name());
  last_accepted_ = accept_.accepted >= 0 ? accept_.accepted : issue;
  // TIMING.md section 4: the port hands A2 one texel a cycle, in order.
  last_response_ = std::max(context_.clock.cycle_of(now + delay), last_response_ + 1);
  return last_response_;
}

void TexelFetchModule::process_batch(FragmentToken* tokens, std::size_t count) {
  for (std::size_t k = 0; k < count; ++k) TexelFetchModule::process(tokens[k]);
}

void TexelFetchModule::process(FragmentToken& t) {
  const model::Params& p = *context_.params;
  const model::HostStream& host = *context_.host;
  const int bytes = texel_bytes_;
  const Cycle a = timer_.accept(t.ready);
  t.stamps.a2 = a;

  Cycle data_cycle = 0;
  Cycle last_issue = a;
  if (host.mips == nullptr) {
    unsigned char data[8] = {};
    data_cycle = read(a, texel_address(host, t.fragment->word, bytes), bytes, data);
    t.texel = decode_texel_word(data, bytes, p);
    last_issue = last_accepted_;
    timer_.next_not_before(last_accepted_ + 1);
    // TIMING.md section 4: the nearest A2 takes its fragment on the cycle the
    // memory takes its request (the same cycle with a private port).
    t.stamps.a2 = last_accepted_;
  } else {
    // TIMING.md section 4: the footprint's requests on consecutive cycles,
    // in its order; the fragment's data are there when the last arrives.
    const model::FixedFootprint taps =
        model::fixed_footprint(*host.mips, t.fragment->word.filter, host.edge,
                               p.angular_unit.sampler, model::filter_format(p));
    std::array<model::VectorTexel, 8> texels{};
    for (int k = 0; k < taps.count; ++k) {
      const model::FixedTap& tap = taps.taps[static_cast<std::size_t>(k)];
      const model::VectorTexture& level = host.mips->levels[static_cast<std::size_t>(tap.level)];
      const std::uint64_t address =
          level_bases_[static_cast<std::size_t>(tap.level)] +
          (static_cast<std::uint64_t>(tap.j) * static_cast<std::uint64_t>(level.width) +
           static_cast<std::uint64_t>(tap.i)) *
              static_cast<std::uint64_t>(bytes);
      unsigned char data[8] = {};
      data_cycle = std::max(data_cycle, read(a + k, address, bytes, data));
      last_issue = last_accepted_;
      std::uint64_t word = 0;
      for (int b = 0; b < bytes; ++b) word |= static_cast<std::uint64_t>(data[b]) << (8 * b);
      texels[static_cast<std::size_t>(k)] =
          model::unpack_vector_texel(word, p.host.texel_vector_bits);
    }
    timer_.next_not_before(std::max(a + taps.count, last_accepted_ + 1));
    t.filtered = true;
    t.texel_angles =
        model::vector_to_angles(model::blend_texels(taps, texels),
                                model::blend_frac_bits(model::filter_format(p)), p, host.tables);
  }

  const Cycle r = data_cycle;  // the last request's response
  memory_stall_ += r - (last_issue + unloaded_latency_);
  timer_.arrived(r);
  t.stamps.a2_last_request = last_issue;
  t.stamps.a2_response = r;
  t.ready = r;
}

void TexelFetchModule::returned_batch(const FragmentToken* tokens, std::size_t count) {
  for (std::size_t k = 0; k < count; ++k) timer_.popped(tokens[k].stamps.a3);
}

void TexelFetchModule::returned(const FragmentToken& t) { timer_.popped(t.stamps.a3); }

}  // namespace bm::tlm
