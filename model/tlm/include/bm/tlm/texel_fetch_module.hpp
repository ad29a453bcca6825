#pragma once
// A2 of one pipe: issues one texture read per fragment (or, for a filtering
// sampler, the 4 or 8 reads of its footprint on consecutive cycles) (a TLM-2.0 generic
// payload through `memory`, to the texel cache or the texture memory), and
// passes fragments on in order, one per cycle, as their texels arrive.
#include <tlm_utils/simple_initiator_socket.h>

#include <cstdint>
#include <vector>

#include "bm/tlm/shared_memory_module.hpp"
#include "bm/tlm/stage_module.hpp"

namespace bm::tlm {

class TexelFetchModule : public StageModule {
 public:
  tlm_utils::simple_initiator_socket<TexelFetchModule> memory;

  TexelFetchModule(sc_core::sc_module_name name, PipeContext& context);
  ~TexelFetchModule() override;
  const StageTimer& timer() const { return timer_; }
  Cycle memory_stall() const { return memory_stall_; }

 private:
  void process_batch(FragmentToken* tokens, std::size_t count) override;
  void process(FragmentToken& token) override;
  void returned_batch(const FragmentToken* tokens, std::size_t count) override;
  void returned(const FragmentToken& token) override;
  // One texel read presented on cycle `issue`, no earlier than the cycle
  // after the previous one was accepted (the port takes one request a
  // cycle); returns the cycle A2 receives it (in order, one a cycle) and
  // sets last_accepted_.
  Cycle read(Cycle issue, std::uint64_t address, int bytes, unsigned char* data);

  StageTimer timer_;
  int texel_bytes_;  // model::texel_bytes, once and not per fragment
  ::tlm::tlm_generic_payload request_;
  Cycle last_response_ = -1;
  Cycle last_accepted_ = -1;
  MemoryAcceptExtension accept_;
  Cycle unloaded_latency_ = 0;
  Cycle memory_stall_ = 0;
  std::vector<std::uint64_t> level_bases_;  // a filtering sampler's mip levels
};

// The texel's address in texture memory: (j width + i) texel bytes.
std::uint64_t texel_address(const model::HostStream& host, const model::FragmentWord& f,
                            int texel_bytes);
// The texel word's fields from its little-endian bytes.
model::Texel decode_texel_word(const unsigned char* bytes, int texel_bytes, const model::Params& p);

}  // namespace bm::tlm
