#include "bm/tlm/shared_memory_module.hpp"

#include <algorithm>
#include <cstring>
#include <limits>

#include "bm/tlm/memory_system_config.hpp"
#include "bm/tlm/texture_memory_module.hpp"

namespace bm::tlm {

namespace {

std::vector<unsigned char> linear_image(const model::HostStream& host, const model::Params& p) {
  return host.mips != nullptr ? texture_bytes(*host.mips, p) : texture_bytes(*host.texture, p);
}

}  // namespace

SharedMemoryModule::SharedMemoryModule(sc_core::sc_module_name name, const model::Params& p,
                                       const model::HostStream& host, Clock clock)
    : sc_core::sc_module(name),
      socket("socket"),
      clock_(clock),
      system_(memory_system_config(p)),
      map_(texel_address_map(host, p)),
      bytes_(map_.lay_out(linear_image(host, p))),
      slots_(static_cast<std::size_t>(p.microarchitecture.pipes)) {
  socket.register_b_transport(this, &SharedMemoryModule::b_transport);
}

void SharedMemoryModule::finished(int pipe) {
  slots_[static_cast<std::size_t>(pipe)].finished = true;
  serve_ready();
}

void SharedMemoryModule::serve_ready() {
  for (;;) {
    Cycle earliest = std::numeric_limits<Cycle>::max();
    for (const PipeSlot& s : slots_) {
      if (s.finished) continue;
      if (!s.waiting) return;  // that pipe may still present an earlier request
      earliest = std::min(earliest, s.cycle);
    }
    if (earliest == std::numeric_limits<Cycle>::max()) return;  // all finished
    std::vector<MemoryRequest> group;
    std::vector<std::size_t> who;
    for (std::size_t i = 0; i < slots_.size(); ++i) {
      if (!slots_[i].finished && slots_[i].waiting && slots_[i].cycle == earliest) {
        group.push_back(slots_[i].request);
        who.push_back(i);
      }
    }
    const std::vector<MemoryResponse> answers = system_.arbitrate(earliest, group);
    for (std::size_t k = 0; k < who.size(); ++k) {
      slots_[who[k]].response = answers[k];
      slots_[who[k]].waiting = false;
    }
    served_.notify(sc_core::SC_ZERO_TIME);
    // The pipes just served are running again: nothing more is safe yet.
    return;
  }
}

void SharedMemoryModule::b_transport(int pipe, ::tlm::tlm_generic_payload& payload,
                                     sc_core::sc_time& delay) {
  if (payload.get_command() != ::tlm::TLM_READ_COMMAND ||
      payload.get_byte_enable_ptr() != nullptr ||
      payload.get_streaming_width() != payload.get_data_length()) {
    payload.set_response_status(::tlm::TLM_COMMAND_ERROR_RESPONSE);
    return;
  }
  const std::uint64_t linear = payload.get_address();
  const unsigned length = payload.get_data_length();
  if (linear >= map_.linear_bytes() || length == 0 || length > 8) {
    payload.set_response_status(::tlm::TLM_ADDRESS_ERROR_RESPONSE);
    return;
  }
  const std::uint64_t address = map_.map(linear);
  // Times relative to the caller's view of now: SystemC time moves on while
  // this pipe waits for the others, but the pipe's cycles do not.
  const sc_core::sc_time now = sc_core::sc_time_stamp();
  PipeSlot& slot = slots_[static_cast<std::size_t>(pipe)];
  slot.cycle = clock_.cycle_of(now + delay);
  slot.request = {pipe, address, static_cast<int>(length)};
  slot.waiting = true;
  serve_ready();
  while (slot.waiting) sc_core::wait(served_);

  std::memcpy(payload.get_data_ptr(), bytes_.data() + address, length);
  MemoryAcceptExtension* accept = nullptr;
  payload.get_extension(accept);
  if (accept != nullptr) accept->accepted = slot.response.accepted;
  delay = clock_.at(slot.response.ready) - now;
  payload.set_response_status(::tlm::TLM_OK_RESPONSE);
}

}  // namespace bm::tlm
