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

#include "bm/tlm/fragment_window.hpp"
#include "bm/tlm/pipe_context.hpp"
#include "bm/tlm/state_port_timer.hpp"

namespace bm::tlm {

class SourceModule : public sc_core::sc_module {
 public:
  tlm_utils::simple_initiator_socket<SourceModule> out;

  // The pipe's fragments are frame indices pipe, pipe + pipes, ... of the
  // window, which it tells when they are done. batch: tokens per
  // transaction (1 in the exact mode). progress is called with the number of
  // fragments sent so far, now and then.
  // threaded: run as an SC_THREAD, so that a memory downstream may wait()
  // in b_transport (the shared memory system); `done` is then called once
  // the last fragment came back.
  SourceModule(sc_core::sc_module_name name, PipeContext& context,
               FragmentWindow& window, int pipes, std::size_t batch,
               std::function<void(std::int64_t)> progress, bool threaded = false,
               std::function<void()> done = {});

  // The configuration port's figures (state changes ahead of this pipe's
  // fragments), and the cycles the first fragment of each draw was held past
  // its offer waiting for the draw's COMMIT.
  const StatePortStats& state_port() const { return state_port_.stats(); }
  std::int64_t state_held_cycles() const { return state_held_; }

 private:
  // The SC_METHOD: sends until a synchronization is due, then returns with
  // next_trigger(). The SC_THREAD: sends, wait()s for each synchronization.
  void run();
  void run_thread();
  // Sends fragments until the quantum keeper asks for a synchronization
  // (true, with the local time to wait in `sync`) or the last is sent.
  bool send_until_sync(sc_core::sc_time& sync);
  void transport(FragmentToken* tokens, std::size_t count);
  // Sends the batch, then tells the state port when its fragments entered
  // L2 and A3.
  void flush();
  // The host stream's state changes ahead of fragment `index`.
  void state_changes_before(std::int64_t index);

  // The offer of the pipe's next fragment (TIMING.md section 2).
  Cycle next_offer();

  PipeContext& context_;
  FragmentWindow& window_;
  std::int64_t pipes_;
  std::size_t batch_size_;
  std::function<void(std::int64_t)> progress_;
  std::function<void()> done_;
  // Where run() resumes after a synchronization.
  bool started_ = false;
  Cycle last_offer_ = 0;
  std::vector<FragmentToken> batch_;  // batch_size_ tokens, the first batch_count_ in use
  std::size_t batch_count_ = 0;
  std::int64_t next_ = 0;  // of this pipe's fragments
  std::int64_t next_index_ = 0;  // its frame index
  const model::HostFragment* next_fragment_ = nullptr;
  int last_triangle_ = -1;
  std::size_t next_change_ = 0;  // the host stream's next state change
  Cycle not_before_ = 0;         // the current draw's COMMIT + 1
  bool held_ = false;            // the next fragment is its draw's first
  StatePortTimer state_port_;
  std::int64_t state_held_ = 0;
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
