#pragma once
// A fragment on its way down a pipe, and the TLM extension that carries a
// batch of them on a generic payload (one per transaction in the exact mode).
#include <systemc>
#include <tlm>

#include "bm/model/host_stream.hpp"
#include "bm/model/pipeline.hpp"
#include "bm/tlm/stage_timer.hpp"

namespace bm::tlm {

// The accept cycle of every stage boundary (TIMING.md), -1 where absent.
struct StageStamps {
  Cycle offer = -1;
  Cycle l1 = -1;  // the triangle's L1 accept, on its first fragment in the pipe
  Cycle l2 = -1;
  Cycle a1 = -1;
  Cycle a2 = -1;
  Cycle a2_last_request = -1;  // the memory took A2's last request for it
  Cycle a2_response = -1;
  Cycle a3 = -1;
  Cycle sink = -1;
};

struct FragmentToken {
  std::int64_t index = 0;  // in frame (drawing) order
  int pipe = 0;
  const model::HostFragment* fragment = nullptr;
  bool first_of_triangle = false;  // in this pipe
  std::size_t draw = 0;            // 0, or 1 + the host stream's change it follows
  Cycle ready = 0;                 // available to the stage it is sent to
  StageStamps stamps;
  model::LightVectors vectors;
  model::LightAngles angles;
  model::Texel texel;
  // A filtering sampler's texel: A2's blend turned into angles (and then
  // `texel` is unused).
  bool filtered = false;
  model::FxAngles texel_angles;
  std::int64_t code = 0;
};

class TokenExtension : public ::tlm::tlm_extension<TokenExtension> {
 public:
  FragmentToken* tokens = nullptr;
  std::size_t count = 0;

  ::tlm::tlm_extension_base* clone() const override {
    auto* e = new TokenExtension;
    e->tokens = tokens;
    e->count = count;
    return e;
  }
  void copy_from(const ::tlm::tlm_extension_base& other) override {
    const auto& e = static_cast<const TokenExtension&>(other);
    tokens = e.tokens;
    count = e.count;
  }
};

// Cycles and SystemC time: cycle c is c clock periods after time zero.
struct Clock {
  Clock() = default;
  explicit Clock(sc_core::sc_time clock_period)
      : period(clock_period), inverse(1.0 / static_cast<double>(clock_period.value())) {}

  sc_core::sc_time period;
  double inverse = 0.0;  // 1 / the period's value, for cycle_of

  sc_core::sc_time at(Cycle c) const { return period * static_cast<double>(c); }
  // The cycle nearest t, halves up: floor(t / period + 1/2). A2 and the
  // memory ask per fragment, so the quotient is guessed by a multiply with
  // the inverse, not a division, and then corrected in integers (the guess
  // is off by at most one), which leaves the result exact.
  Cycle cycle_of(const sc_core::sc_time& t) const {
    const auto v = static_cast<std::int64_t>(t.value());
    const auto p = static_cast<std::int64_t>(period.value());
    auto q = static_cast<std::int64_t>(static_cast<double>(v) * inverse);
    std::int64_t r = v - q * p;
    while (r < 0) {
      --q;
      r += p;
    }
    while (r >= p) {
      ++q;
      r -= p;
    }
    return q + (2 * r >= p ? 1 : 0);
  }
};

// The tokens of a transaction; throws if the payload carries none.
TokenExtension& tokens_of(::tlm::tlm_generic_payload& payload);

}  // namespace bm::tlm
