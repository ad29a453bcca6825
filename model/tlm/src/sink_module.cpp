#include "bm/tlm/sink_module.hpp"

#include <algorithm>

#include "bm/tlm/patterns.hpp"

namespace bm::tlm {

Cycle sink_ready_cycle(const model::MicroArchParams& m, int pipe, Cycle earliest) {
  // Always ready (the default) needs no hash: pattern_event answers true.
  if (m.sink_ready_probability >= 1.0) return earliest;
  Cycle c = earliest;
  while (!pattern_event(static_cast<std::uint64_t>(m.seed), sink_stream(pipe),
                        static_cast<std::uint64_t>(c), m.sink_ready_probability)) {
    ++c;
  }
  return c;
}

SinkModule::SinkModule(sc_core::sc_module_name name, const PipeContext& context,
                       Accepted accepted)
    : sc_core::sc_module(name),
      in("in"),
      context_(context),
      accepted_fragment_(std::move(accepted)) {
  in.register_b_transport(this, &SinkModule::b_transport);
}

void SinkModule::b_transport(::tlm::tlm_generic_payload& payload, sc_core::sc_time& /*delay*/) {
  TokenExtension& batch = tokens_of(payload);
  const model::MicroArchParams& m = context_.params->microarchitecture;
  for (std::size_t k = 0; k < batch.count; ++k) {
    FragmentToken& t = batch.tokens[k];
    const Cycle c = sink_ready_cycle(m, context_.pipe, std::max(t.ready, last_ + 1));
    backpressure_stall_ += c - t.ready;  // TIMING.md section 6
    t.stamps.sink = c;
    last_ = c;
    ++accepted_;
    accepted_fragment_(t);
  }
  payload.set_response_status(::tlm::TLM_OK_RESPONSE);
}

}  // namespace bm::tlm
