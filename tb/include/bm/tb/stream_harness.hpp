#pragma once
// Drives a fixed-latency bumpsim unit through its valid/ready streams
// (valid_i, ready_o, <data>_i, user_i / valid_o, ready_i, <data>_o, user_o)
// and collects what comes out.
//
// The upstream side obeys the handshake rule the units assert: once it raises
// valid_i it holds valid_i and the data until the unit takes them. While
// valid_i is low it drives another item's data, so a unit that sampled data
// without valid would be caught. Every accepted item carries its index in
// user_i; the outputs must come back with the indices in order, each once.
// The downstream side draws ready_i afresh every cycle.
//
// A Unit describes one DUT:
//   using Model = V...;   struct Input; struct Output;
//   void drive(Model&, const Input&) const;   Output sample(const Model&) const;
//   int latency() const;
// Phases: the constructor builds and resets the model (setup), run() streams
// a batch, finish() checks that the unit is empty and no assertion fired.
#include <cstdint>
#include <deque>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "bm/tb/clocked_model.hpp"
#include "bm/tb/ports.hpp"

namespace bm::tb {

struct StreamOptions {
  double valid_probability = 1.0;  // a new item is offered on a cycle
  double ready_probability = 1.0;  // the sink accepts on a cycle
  // Also evaluate every cycle with ready_i flipped and require valid_o to
  // stay: valid must not depend combinationally on ready.
  bool check_valid_independent_of_ready = false;
  std::uint32_t seed = 1;
  int user_bits = 16;  // width of user_i / user_o (the -GUserWidth of the build)
  // A batch fails when nothing moves for this many cycles.
  std::uint64_t stall_limit = 10000;
};

template <class Output>
struct StreamResult {
  std::vector<Output> outputs;           // in arrival order
  std::vector<std::uint64_t> latencies;  // output cycle - accept cycle, per output
  std::vector<std::string> errors;       // protocol violations, first few
  std::uint64_t cycles = 0;
};

template <class Unit>
class StreamHarness {
 public:
  using Model = typename Unit::Model;
  using Input = typename Unit::Input;
  using Output = typename Unit::Output;

  StreamHarness(Unit unit, StreamOptions options)
      : unit_(std::move(unit)), options_(options), model_(options.seed), rng_(options.seed) {
    Model& io = model_.io();
    io.valid_i = 0;
    io.ready_i = 0;
    io.user_i = 0;
    model_.reset();
  }

  StreamResult<Output> run(const std::vector<Input>& inputs) {
    StreamResult<Output> result;
    Model& io = model_.io();
    std::bernoulli_distribution offer(options_.valid_probability);
    std::bernoulli_distribution accept(options_.ready_probability);
    std::uniform_int_distribution<std::size_t> any_input(0, inputs.empty() ? 0 : inputs.size() - 1);
    const std::uint64_t tag_mask = low_bits_mask(options_.user_bits);
    std::deque<std::uint64_t> accept_cycles;
    std::size_t next_in = 0;
    std::size_t received = 0;
    bool offering = false;
    std::uint64_t quiet = 0;
    const std::uint64_t start = model_.cycle();

    while (received < inputs.size()) {
      if (!offering && next_in < inputs.size() && offer(rng_)) {
        offering = true;
        unit_.drive(io, inputs[next_in]);
        put_port(io.user_i, static_cast<std::int64_t>(next_in & tag_mask), options_.user_bits);
      } else if (!offering && !inputs.empty()) {
        // Idle input: data that must be ignored.
        unit_.drive(io, inputs[any_input(rng_)]);
        put_port(io.user_i, static_cast<std::int64_t>(rng_() & tag_mask), options_.user_bits);
      }
      io.valid_i = offering ? 1 : 0;
      io.ready_i = accept(rng_) ? 1 : 0;
      model_.settle();

      if (options_.check_valid_independent_of_ready) {
        const auto valid = io.valid_o;
        io.ready_i ^= 1;
        model_.settle();
        if (io.valid_o != valid) error(result, "valid_o changed with ready_i in the same cycle");
        io.ready_i ^= 1;
        model_.settle();
      }

      const bool in_fire = io.valid_i && io.ready_o;
      const bool out_fire = io.valid_o && io.ready_i;
      if (out_fire) {
        const std::uint64_t tag = static_cast<std::uint64_t>(io.user_o) & tag_mask;
        if (accept_cycles.empty()) {
          error(result, "output " + std::to_string(received) + " before any input was taken");
        } else {
          if (tag != (received & tag_mask)) {
            error(result, "output " + std::to_string(received) + " carries tag " +
                              std::to_string(tag) + ": lost, duplicated or reordered");
          }
          result.latencies.push_back(model_.cycle() - accept_cycles.front());
          accept_cycles.pop_front();
        }
        result.outputs.push_back(unit_.sample(io));
        ++received;
      }
      if (in_fire) {
        accept_cycles.push_back(model_.cycle());
        ++next_in;
        offering = false;
      }
      model_.tick();

      quiet = (in_fire || out_fire) ? 0 : quiet + 1;
      if (quiet > options_.stall_limit) {
        error(result, "no transfer for " + std::to_string(quiet) + " cycles after " +
                          std::to_string(received) + " outputs");
        break;
      }
    }
    io.valid_i = 0;
    result.cycles = model_.cycle() - start;
    if (model_.failed()) error(result, "an RTL assertion failed (see the log above)");
    return result;
  }

  // The unit must be empty: with the sink ready and no input, nothing more
  // may come out within twice the latency.
  std::vector<std::string> finish() {
    StreamResult<Output> result;
    Model& io = model_.io();
    io.valid_i = 0;
    io.ready_i = 1;
    for (int i = 0; i < 2 * unit_.latency() + 2; ++i) {
      model_.settle();
      if (io.valid_o) error(result, "an extra output after the batch");
      model_.tick();
    }
    if (model_.failed()) error(result, "an RTL assertion failed (see the log above)");
    return result.errors;
  }

  ClockedModel<Model>& model() { return model_; }

 private:
  static void error(StreamResult<Output>& result, std::string message) {
    if (result.errors.size() < 10) result.errors.push_back(std::move(message));
  }

  Unit unit_;
  StreamOptions options_;
  ClockedModel<Model> model_;
  std::mt19937_64 rng_;
};

// An upstream that breaks the handshake rule, for checking that the unit's
// assertions catch it: the unit is built and reset, `offer(io)` drives an
// item's data with valid_i high while the sink never takes, until the unit
// stops taking (ready_o low); one edge passes in that state, which is legal,
// then `change(io)` alters the held data and two more edges pass.
struct StalledChange {
  bool stalled = false;           // ready_o fell within max_cycles
  bool quiet_while_held = false;  // no assertion fired while the data was held
  bool caught = false;            // an assertion fired after the change
};

template <class Model, class Offer, class Change>
StalledChange change_input_while_stalled(std::uint32_t seed, Offer offer, Change change,
                                         int max_cycles = 100) {
  StalledChange r;
  ClockedModel<Model> m(seed);
  Model& io = m.io();
  io.valid_i = 0;
  io.ready_i = 0;
  m.reset();
  offer(io);
  io.valid_i = 1;
  int cycles = 0;
  for (m.settle(); io.ready_o && cycles < max_cycles; m.settle(), ++cycles) m.tick();
  r.stalled = !io.ready_o;
  if (!r.stalled) return r;
  m.tick();
  r.quiet_while_held = !m.failed();
  change(io);
  m.settle();
  m.tick();
  m.tick();
  r.caught = m.failed();
  return r;
}

}  // namespace bm::tb
