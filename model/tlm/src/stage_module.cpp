#include "bm/tlm/stage_module.hpp"

#include <stdexcept>
#include <string>

namespace bm::tlm {

TokenExtension& tokens_of(::tlm::tlm_generic_payload& payload) {
  TokenExtension* e = nullptr;
  payload.get_extension(e);
  if (e == nullptr) throw std::logic_error("transaction without fragment tokens");
  return *e;
}

StageModule::StageModule(sc_core::sc_module_name name, PipeContext& context)
    : sc_core::sc_module(name), in("in"), out("out"), context_(context) {
  in.bind(*this);
}

::tlm::tlm_sync_enum StageModule::nb_transport_fw(::tlm::tlm_generic_payload& /*payload*/,
                                                  ::tlm::tlm_phase& /*phase*/,
                                                  sc_core::sc_time& /*delay*/) {
  throw std::logic_error(std::string(name()) + ": a stage takes blocking transactions only");
}

bool StageModule::get_direct_mem_ptr(::tlm::tlm_generic_payload& /*payload*/, ::tlm::tlm_dmi& dmi) {
  dmi.set_start_address(0);
  dmi.set_end_address(~sc_dt::uint64{0});
  return false;
}

unsigned int StageModule::transport_dbg(::tlm::tlm_generic_payload& /*payload*/) { return 0; }

void StageModule::b_transport(::tlm::tlm_generic_payload& payload, sc_core::sc_time& delay) {
  TokenExtension& batch = tokens_of(payload);
  process_batch(batch.tokens, batch.count);
  send(out, payload, delay, name());
  returned_batch(batch.tokens, batch.count);
  payload.set_response_status(::tlm::TLM_OK_RESPONSE);
}

void StageModule::process_batch(FragmentToken* tokens, std::size_t count) {
  for (std::size_t k = 0; k < count; ++k) process(tokens[k]);
}

void StageModule::returned_batch(const FragmentToken* tokens, std::size_t count) {
  for (std::size_t k = 0; k < count; ++k) returned(tokens[k]);
}

void check_response(const ::tlm::tlm_generic_payload& payload, const char* who) {
  if (payload.is_response_error()) {
    throw std::runtime_error(std::string(who) + ": downstream answered " +
                             payload.get_response_string());
  }
}

}  // namespace bm::tlm
