#pragma once
// A Verilated bumpsim unit with its clock and asynchronous active-low reset
// (clk_i, rst_ni, first in every port list). No --timing: the harness owns the
// clock and evaluates the model around each edge.
//
// Tracing is opt-in at run time and bounded by a cycle window:
//   BM_RTL_TRACE=waves.fst BM_RTL_TRACE_CYCLES=1000:2000 ./bm_rtl_default_tests
// (default window 0:10000). A second model in the same process writes
// waves.fst.1, and so on.
#include <verilated.h>
#include <verilated_cov.h>
#include <verilated_fst_c.h>

#include <atomic>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <string>

namespace bm::tb {

// A waveform of cycles [first, last] written to path (FST); no path, none.
struct TraceWindow {
  std::string path;
  std::uint64_t first = 0;
  std::uint64_t last = 10000;
};

template <class Model>
class ClockedModel {
 public:
  // Registers without a reset start from seeded random values (verilated with
  // --x-initial unique, randReset(2)), so a result that depended on one would
  // change with the seed instead of passing by luck. Assertion failures are
  // recorded (failed()) rather than aborting, so a test can report them.
  // A waveform is written when `trace` names a path, or else when
  // BM_RTL_TRACE does (with the window of BM_RTL_TRACE_CYCLES).
  explicit ClockedModel(std::uint32_t seed, const TraceWindow& trace = {})
      : context_(std::make_unique<VerilatedContext>()) {
    context_->randReset(2);
    context_->randSeed(static_cast<int>(seed & 0x7fffffffu));
    context_->fatalOnError(false);
    const char* env_path = std::getenv("BM_RTL_TRACE");
    const bool tracing = !trace.path.empty() || env_path != nullptr;
    if (tracing) context_->traceEverOn(true);
    model_ = std::make_unique<Model>(context_.get(), "dut");
    if (!trace.path.empty()) {
      trace_first_ = trace.first;
      trace_last_ = trace.last;
      open_trace(trace.path, false);
    } else if (env_path != nullptr) {
      open_trace(env_path, true);
    }
    // The first eval runs the initial blocks ($readmemh) and must see the
    // clock low, or the first rising edge would go unnoticed.
    model_->clk_i = 0;
    model_->eval();
  }
  ClockedModel(const ClockedModel&) = delete;
  ClockedModel& operator=(const ClockedModel&) = delete;
  ~ClockedModel() {
    model_->final();
    if (trace_) trace_->close();
  }

  Model& io() { return *model_; }
  const Model& io() const { return *model_; }

  // rst_ni low across `edges` rising edges, released between two edges.
  void reset(int edges = 2) {
    model_->clk_i = 0;
    model_->rst_ni = 1;
    model_->eval();
    model_->rst_ni = 0;
    model_->eval();
    for (int i = 0; i < edges; ++i) tick();
    model_->rst_ni = 1;
    model_->eval();
  }

  // Settles the combinational logic after inputs changed.
  void settle() { model_->eval(); }

  // One clock cycle: the rising edge samples the inputs set before the call.
  void tick() {
    dump();
    model_->clk_i = 1;
    model_->eval();
    context_->timeInc(1);
    dump();
    model_->clk_i = 0;
    model_->eval();
    context_->timeInc(1);
    ++cycle_;
  }

  std::uint64_t cycle() const { return cycle_; }
  // The coverage points so far (a model verilated with --coverage; the
  // program must link verilated_cov.cpp, which verilate(... COVERAGE) adds).
  void write_coverage(const std::string& path) { context_->coveragep()->write(path.c_str()); }
  // An SVA assertion or $error fired.
  bool failed() const { return context_->gotError(); }

 private:
  void open_trace(const std::string& path, bool from_environment) {
    static std::atomic<int> instances{0};
    const int n = from_environment ? instances++ : 0;
    const char* window = from_environment ? std::getenv("BM_RTL_TRACE_CYCLES") : nullptr;
    if (window != nullptr) {
      const std::string w = window;
      const std::size_t colon = w.find(':');
      if (colon != std::string::npos) {
        trace_first_ = std::strtoull(w.substr(0, colon).c_str(), nullptr, 10);
        trace_last_ = std::strtoull(w.substr(colon + 1).c_str(), nullptr, 10);
      }
    }
    trace_ = std::make_unique<VerilatedFstC>();
    model_->trace(trace_.get(), 99);
    trace_->open((n == 0 ? path : path + "." + std::to_string(n)).c_str());
  }
  void dump() {
    if (trace_ && cycle_ >= trace_first_ && cycle_ <= trace_last_) {
      trace_->dump(context_->time());
    }
  }

  std::unique_ptr<VerilatedContext> context_;
  std::unique_ptr<Model> model_;
  std::unique_ptr<VerilatedFstC> trace_;
  std::uint64_t trace_first_ = 0;
  std::uint64_t trace_last_ = 10000;
  std::uint64_t cycle_ = 0;
};

}  // namespace bm::tb
