#pragma once
// Cycle-stamp harness for the stage timing shell (bm_delay_stage: bm_credit_stage
// around a delay line; TIMING.md section 3) and its output FIFO bm_fifo.
//
// Cycles are counted from the first cycle after reset (cycle 0). "Accepted on
// cycle c" means valid_i and ready_o were both high while the inputs of cycle
// c were applied, so the transfer happens at the clock edge that ends cycle c;
// "popped on cycle c" likewise for valid_o and ready_i. These are the a[k] and
// p[k] of TIMING.md.
//
// The upstream offers item k from the cycle it becomes available, in[k]
// (nondecreasing, drawn by the test), or from the cycle after item k - 1 was
// accepted if that is later, and then holds valid_i and the data until the
// accept; while it has nothing to offer it drives junk data. The downstream's
// ready_i on cycle c is a function of c alone (a seeded pattern), so the
// reference can replay it. Every cycle the harness also flips valid_i and
// then ready_i, settles, and requires ready_o and valid_o/data_o to stay: no
// combinational path from valid to ready or from ready to valid, and none
// through the unit from ready_i to ready_o (a pop frees its credit, or its
// FIFO entry, only from the next cycle).
//
// Phases: the constructor builds and resets the model (setup); run() streams
// one batch and records a[k], p[k], the output data and valid_o on every
// cycle; finish() checks that the unit is empty and no assertion fired.
#include <cstdint>
#include <cstdlib>
#include <functional>
#include <memory>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "bm/tb/clocked_model.hpp"

namespace bm::rtl_timing {

using Cycle = std::int64_t;

// The stream ports of a Verilated bm_delay_stage or bm_fifo, whatever its
// parameters (each set is its own Verilated class).
class StreamPorts {
 public:
  virtual ~StreamPorts() = default;
  virtual void drive(bool valid, std::uint32_t data, bool ready) = 0;
  virtual void settle() = 0;
  virtual void tick() = 0;
  virtual void reset() = 0;
  virtual bool ready_o() const = 0;
  virtual bool valid_o() const = 0;
  virtual std::uint32_t data_o() const = 0;
  // bm_fifo's count_o; -1 for a unit without one.
  virtual int count_o() const = 0;
  virtual bool assertion_failed() const = 0;
};

template <class Model>
class VerilatedStream final : public StreamPorts {
 public:
  // x_seed seeds the random initial values of registers without a reset
  // (--x-initial unique; the same as +verilator+seed+N +verilator+rand+reset+2).
  explicit VerilatedStream(std::uint32_t x_seed) : model_(x_seed) {
    drive(false, 0, false);
    model_.reset();
  }
  void drive(bool valid, std::uint32_t data, bool ready) override {
    Model& io = model_.io();
    io.valid_i = valid ? 1 : 0;
    io.data_i = static_cast<std::remove_reference_t<decltype(io.data_i)>>(data);
    io.ready_i = ready ? 1 : 0;
  }
  void settle() override { model_.settle(); }
  void tick() override { model_.tick(); }
  void reset() override { model_.reset(); }
  bool ready_o() const override { return model_.io().ready_o != 0; }
  bool valid_o() const override { return model_.io().valid_o != 0; }
  std::uint32_t data_o() const override { return static_cast<std::uint32_t>(model_.io().data_o); }
  int count_o() const override {
    if constexpr (has_count<Model>(0)) {
      return static_cast<int>(model_.io().count_o);
    } else {
      return -1;
    }
  }
  bool assertion_failed() const override { return model_.failed(); }

 private:
  template <class M>
  static constexpr auto has_count(int) -> decltype(std::declval<M&>().count_o, bool()) {
    return true;
  }
  template <class M>
  static constexpr bool has_count(long) {
    return false;
  }

  tb::ClockedModel<Model> model_;
};

struct Stimulus {
  std::vector<Cycle> available;  // in[k], nondecreasing
  std::function<bool(Cycle)> ready;
  std::uint32_t tag_base = 0;             // item k carries tag_base + k
  std::uint32_t data_mask = 0xffffffffu;  // the unit's data width
  std::uint32_t tag(std::size_t k) const {
    return (tag_base + static_cast<std::uint32_t>(k)) & data_mask;
  }
};

struct StreamRecord {
  std::vector<Cycle> accept;        // a[k]
  std::vector<Cycle> pop;           // p[k]
  std::vector<std::uint32_t> data;  // data_o at each pop, in pop order
  std::vector<bool> valid;          // valid_o on every cycle
  std::vector<int> count;           // count_o on every cycle (bm_fifo only)
  std::vector<std::string> errors;  // protocol violations, first few
  Cycle cycles = 0;
  bool operator==(const StreamRecord& o) const {
    return accept == o.accept && pop == o.pop && data == o.data && valid == o.valid &&
           count == o.count && errors == o.errors && cycles == o.cycles;
  }
};

class StreamHarness {
 public:
  explicit StreamHarness(std::unique_ptr<StreamPorts> dut) : dut_(std::move(dut)) {}

  // Streams every item of `s`, cycle 0 being the first cycle of this call,
  // or stops before cycle c when stop(record so far, c) says so (to reset in
  // the middle of a stream).
  using StopRule = std::function<bool(const StreamRecord&, Cycle)>;
  StreamRecord run(const Stimulus& s, const StopRule& stop = nullptr) {
    StreamRecord r;
    const std::size_t n = s.available.size();
    std::size_t next = 0;
    bool offering = false;
    Cycle quiet = 0;
    for (Cycle c = 0; r.pop.size() < n; ++c) {
      if (stop && stop(r, c)) break;
      if (!offering && next < n && s.available[next] <= c) offering = true;
      // Junk while idle: a unit that took data without valid would show it.
      const std::uint32_t data =
          (offering ? s.tag(next) : 0xdead0000u ^ static_cast<std::uint32_t>(c)) & s.data_mask;
      const bool ready = s.ready(c);
      dut_->drive(offering, data, ready);
      dut_->settle();
      const bool ready_o = dut_->ready_o();
      const bool valid_o = dut_->valid_o();
      const std::uint32_t data_o = dut_->data_o();
      const int count_o = dut_->count_o();

      dut_->drive(!offering, data, ready);
      dut_->settle();
      if (dut_->ready_o() != ready_o) error(r, c, "ready_o follows valid_i combinationally");
      dut_->drive(offering, data, !ready);
      dut_->settle();
      if (dut_->valid_o() != valid_o || (valid_o && dut_->data_o() != data_o)) {
        error(r, c, "valid_o or data_o follows ready_i combinationally");
      }
      if (dut_->ready_o() != ready_o) error(r, c, "ready_o follows ready_i combinationally");
      dut_->drive(offering, data, ready);
      dut_->settle();

      r.valid.push_back(valid_o);
      if (count_o >= 0) r.count.push_back(count_o);
      const bool in_fire = offering && ready_o;
      const bool out_fire = valid_o && ready;
      if (in_fire) {
        r.accept.push_back(c);
        ++next;
        offering = false;
      }
      if (out_fire) {
        r.pop.push_back(c);
        r.data.push_back(data_o);
      }
      dut_->tick();
      r.cycles = c + 1;
      quiet = (in_fire || out_fire) ? 0 : quiet + 1;
      if (quiet > kStallLimit) {
        error(r, c, "no transfer for " + std::to_string(quiet) + " cycles");
        break;
      }
    }
    dut_->drive(false, 0, false);
    if (dut_->assertion_failed()) error(r, r.cycles, "an RTL assertion failed (see the log)");
    return r;
  }
  StreamRecord run_for(const Stimulus& s, Cycle cycles) {
    return run(s, [cycles](const StreamRecord&, Cycle c) { return c >= cycles; });
  }

  // Asynchronous reset in the middle of whatever is in flight.
  void reset() {
    dut_->drive(false, 0, false);
    dut_->reset();
  }

  // The unit must be empty: with the sink ready and no input, nothing comes
  // out for `cycles` cycles.
  std::vector<std::string> finish(int cycles) {
    StreamRecord r;
    for (int c = 0; c < cycles; ++c) {
      dut_->drive(false, 0, true);
      dut_->settle();
      if (dut_->valid_o()) error(r, c, "an extra output after the batch");
      dut_->tick();
    }
    if (dut_->assertion_failed()) error(r, cycles, "an RTL assertion failed (see the log)");
    return r.errors;
  }

 private:
  static constexpr Cycle kStallLimit = 10000;

  static void error(StreamRecord& r, Cycle c, const std::string& what) {
    if (r.errors.size() < 10) r.errors.push_back("cycle " + std::to_string(c) + ": " + what);
  }

  std::unique_ptr<StreamPorts> dut_;
};

// BM_RTL_SEED in the environment replaces the fixed stimulus seeds, to explore.
inline std::uint64_t seed(std::uint64_t fixed) {
  if (const char* s = std::getenv("BM_RTL_SEED")) return std::strtoull(s, nullptr, 0) ^ fixed;
  return fixed;
}

// Counts mismatches and keeps the first few descriptions.
class Mismatches {
 public:
  void add(const std::string& what) {
    if (++count_ <= 10) text_ << what << "\n";
  }
  int count() const { return count_; }
  std::string text() const { return text_.str(); }

 private:
  int count_ = 0;
  std::ostringstream text_;
};

inline std::string join(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& l : lines) out += l + "\n";
  return out;
}

}  // namespace bm::rtl_timing
