#include "bm/tlm/stage_module.hpp"

#include <stdexcept>

namespace bm::tlm {

TokenExtension& tokens_of(::tlm::tlm_generic_payload& payload) {
  TokenExtension* e = nullptr;
  payload.get_extension(e);
  if (e == nullptr) throw std::logic_error("transaction without fragment tokens");
  return *e;
}

StageModule::StageModule(sc_core::sc_module_name name, PipeContext& context)
    : sc_core::sc_module(name), in("in"), out("out"), context_(context) {
  in.register_b_transport(this, &StageModule::b_transport);
}

void StageModule::b_transport(::tlm::tlm_generic_payload& payload, sc_core::sc_time& delay) {
  TokenExtension& batch = tokens_of(payload);
  for (std::size_t k = 0; k < batch.count; ++k) process(batch.tokens[k]);
  send(out, payload, delay, name());
  for (std::size_t k = 0; k < batch.count; ++k) returned(batch.tokens[k]);
  payload.set_response_status(::tlm::TLM_OK_RESPONSE);
}

void check_response(const ::tlm::tlm_generic_payload& payload, const char* who) {
  if (payload.is_response_error()) {
    throw std::runtime_error(std::string(who) + ": downstream answered " +
                             payload.get_response_string());
  }
}

}  // namespace bm::tlm
