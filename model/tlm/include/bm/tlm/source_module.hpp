#pragma once
// The fragment source of one pipe: the rasterizer's output (the host stream)
// offered at the configured rate with seeded bubbles (TIMING.md section 2),
// sent down the pipe as generic payloads carrying fragment tokens: one per
// transaction in the exact mode, batches under a quantum keeper in the
// loosely-timed mode.
#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/tlm_quantumkeeper.h>

#include <cstdint>
#include <functional>
#include <systemc>
#include <tlm>
#include <vector>

#include "bm/tlm/pipe_context.hpp"

namespace bm::tlm {

class SourceModule : public sc_core::sc_module {
 public:
  tlm_utils::simple_initiator_socket<SourceModule> out;

  // fragments: this pipe's fragment indices into the host stream, in order.
  // batch: tokens per transaction (1 in the exact mode). progress is called
  // with the number of fragments sent so far, now and then.
  SourceModule(sc_core::sc_module_name name, PipeContext& context,
               std::vector<std::int64_t> fragments, std::size_t batch,
               std::function<void(std::int64_t)> progress);

 private:
  void run();
  void transport(std::vector<FragmentToken>& batch);

  PipeContext& context_;
  std::vector<std::int64_t> fragments_;
  std::size_t batch_size_;
  std::function<void(std::int64_t)> progress_;
  // Where run() resumes after a synchronization.
  bool started_ = false;
  std::vector<Cycle> offers_;
  std::vector<FragmentToken> batch_;
  std::size_t next_ = 0;
  int last_triangle_ = -1;
  tlm_utils::tlm_quantumkeeper keeper_;
  // One payload for every transaction: constructing one allocates its
  // extension array, which in the exact mode (a transaction per fragment)
  // cost more than some stages.
  ::tlm::tlm_generic_payload payload_;
  TokenExtension extension_;
};

// Offer cycles of a pipe's first n fragments (TIMING.md section 2).
std::vector<Cycle> offer_cycles(const model::MicroArchParams& m, int pipe, std::size_t n);

}  // namespace bm::tlm
