#pragma once
// The shape shared by the pipeline stages L1/L2, A1, A2 and A3: a target
// socket that receives a batch of fragment tokens, the stage's work on each,
// and an initiator socket that passes the batch on. Stages are loosely-timed
// targets: they never wait(); the cycle stamps travel in the tokens and the
// annotated delay is left to the source.
#include <tlm_utils/simple_initiator_socket.h>

#include <string>
#include <systemc>
#include <tlm>

#include "bm/tlm/pipe_context.hpp"

namespace bm::tlm {

// The module is its target socket's forward interface (as in Accellera's
// lt_target examples), not a simple_target_socket: a transaction reaches
// b_transport through one virtual call instead of the socket's adaptor and a
// member-function pointer, which the exact mode pays per fragment and stage.
class StageModule : public sc_core::sc_module, public ::tlm::tlm_fw_transport_if<> {
 public:
  ::tlm::tlm_target_socket<> in;
  tlm_utils::simple_initiator_socket<StageModule> out;

  StageModule(sc_core::sc_module_name name, PipeContext& context);

  void b_transport(::tlm::tlm_generic_payload& payload, sc_core::sc_time& delay) override;
  // Stages are blocking targets only: no non-blocking path, no DMI, no
  // debug access (what a simple_target_socket with only b_transport
  // registered answers to the last two).
  ::tlm::tlm_sync_enum nb_transport_fw(::tlm::tlm_generic_payload& payload, ::tlm::tlm_phase& phase,
                                       sc_core::sc_time& delay) override;
  bool get_direct_mem_ptr(::tlm::tlm_generic_payload& payload, ::tlm::tlm_dmi& dmi) override;
  unsigned int transport_dbg(::tlm::tlm_generic_payload& payload) override;

 protected:
  // Called for each token before the batch goes downstream, and after it
  // returned (when the next stage's accept cycles are known). process_batch
  // is the whole batch's work before it goes downstream: process on each
  // token, in order, unless a stage does it differently.
  virtual void process_batch(FragmentToken* tokens, std::size_t count);
  virtual void process(FragmentToken& token) = 0;
  // returned_batch: returned on each token, in order (one virtual call a
  // batch, not a token, where a stage overrides it with the loop).
  virtual void returned_batch(const FragmentToken* tokens, std::size_t count);
  virtual void returned(const FragmentToken& token) = 0;

  PipeContext& context_;
};

// Sends the payload and checks the response status; throws naming `who`.
void check_response(const ::tlm::tlm_generic_payload& payload, const char* who);

template <typename Socket>
void send(Socket& socket, ::tlm::tlm_generic_payload& payload, sc_core::sc_time& delay,
          const char* who) {
  payload.set_response_status(::tlm::TLM_INCOMPLETE_RESPONSE);
  socket->b_transport(payload, delay);
  check_response(payload, who);
}

}  // namespace bm::tlm
