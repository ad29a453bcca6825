// Fixed-point throughput: one multiply-accumulate plus a requantization per
// item, the shape of an interpolator or a dot product. The same loop runs on
// bm::model raw int64 operations, on the checked Fixed functions, and on
// SystemC's sc_fix and sc_fix_fast, so the ratio between rows is the cost of
// using SystemC in the datapath. Quote ratios between rows of one run;
// absolute rates drift on shared machines.
//
// Formats: samples and coefficients s1.15, accumulator s10.30 saturating,
// output s4.12 convergent and saturating.
#define SC_INCLUDE_FX
#include <benchmark/benchmark.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <systemc>
#include <vector>

#include "bm/model/fixed.hpp"

// libsystemc.so refers to sc_main from its own main(); BENCHMARK_MAIN below
// is linked into the executable and is the one that runs.
int sc_main(int, char*[]) { return 0; }

namespace {

using bm::model::Fixed;
using bm::model::Format;
using bm::model::Overflow;
using bm::model::Rounding;

constexpr int kItems = 4096;
const Format kSample = bm::model::signed_format(16, 1);
const Format kAccumulator = bm::model::signed_format(40, 10);
const Format kOutput = bm::model::signed_format(16, 4);

struct Inputs {
  std::vector<std::int64_t> samples, coefficients;
};

const Inputs& inputs() {
  static const Inputs in = [] {
    Inputs r;
    std::mt19937_64 rng(42);
    std::uniform_int_distribution<std::int64_t> raw(kSample.min_raw(), kSample.max_raw());
    for (int i = 0; i < kItems; ++i) {
      r.samples.push_back(raw(rng));
      r.coefficients.push_back(raw(rng));
    }
    return r;
  }();
  return in;
}

std::vector<std::int64_t> run_raw(const Inputs& in) {
  std::vector<std::int64_t> out(kItems);
  std::int64_t acc = 0;
  const int acc_frac = kAccumulator.frac();
  for (int i = 0; i < kItems; ++i) {
    // The product of two s1.15 values has 30 fraction bits, the accumulator's.
    acc =
        bm::model::fit(acc + in.samples[i] * in.coefficients[i], kAccumulator, Overflow::kSaturate);
    out[i] =
        bm::model::quantize_raw(acc, acc_frac, kOutput, Rounding::kConvergent, Overflow::kSaturate);
  }
  return out;
}

std::vector<std::int64_t> run_fixed_api(const Inputs& in) {
  std::vector<std::int64_t> out(kItems);
  Fixed acc{0, kAccumulator};
  for (int i = 0; i < kItems; ++i) {
    const Fixed product = mul(Fixed{in.samples[i], kSample}, Fixed{in.coefficients[i], kSample});
    acc = quantize(add(acc, product), kAccumulator, Rounding::kTruncate, Overflow::kSaturate);
    out[i] = quantize(acc, kOutput, Rounding::kConvergent, Overflow::kSaturate).raw;
  }
  return out;
}

template <typename Fx>
std::vector<Fx> sc_values(const std::vector<std::int64_t>& raw) {
  std::vector<Fx> v;
  v.reserve(raw.size());
  for (std::int64_t r : raw) {
    v.emplace_back(sc_dt::sc_fxval(static_cast<sc_dt::int64>(r)) >> kSample.frac(), kSample.width,
                   kSample.int_bits, sc_dt::SC_TRN, sc_dt::SC_SAT);
  }
  return v;
}

template <typename Fx>
std::vector<Fx> run_sc(const std::vector<Fx>& samples, const std::vector<Fx>& coefficients) {
  Fx acc(kAccumulator.width, kAccumulator.int_bits, sc_dt::SC_TRN, sc_dt::SC_SAT);
  acc = 0;
  std::vector<Fx> out(kItems,
                      Fx(kOutput.width, kOutput.int_bits, sc_dt::SC_RND_CONV, sc_dt::SC_SAT));
  for (int i = 0; i < kItems; ++i) {
    acc = acc + samples[i] * coefficients[i];
    out[i] = acc;
  }
  return out;
}

// The rows only compare if they compute the same thing.
template <typename Fx>
void require_same(const std::vector<std::int64_t>& want, const std::vector<Fx>& got,
                  const char* what) {
  for (int i = 0; i < kItems; ++i) {
    const sc_dt::sc_fxval exact =
        sc_dt::sc_fxval(static_cast<sc_dt::int64>(want[i])) >> kOutput.frac();
    if (!(sc_dt::sc_fxval(got[i]) == exact)) {
      std::fprintf(stderr, "fixed_bench: %s differs from the raw loop at item %d\n", what, i);
      std::abort();
    }
  }
}

void BM_FixedRawOps(benchmark::State& state) {
  const Inputs& in = inputs();
  for (auto _ : state) {
    std::vector<std::int64_t> out = run_raw(in);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations() * kItems);
  state.SetLabel("MACs/s = items_per_second");
}

void BM_FixedCheckedApi(benchmark::State& state) {
  const Inputs& in = inputs();
  if (run_fixed_api(in) != run_raw(in)) {
    state.SkipWithError("the checked API differs from the raw loop");
    return;
  }
  for (auto _ : state) {
    std::vector<std::int64_t> out = run_fixed_api(in);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations() * kItems);
  state.SetLabel("MACs/s = items_per_second");
}

template <typename Fx>
void run_systemc(benchmark::State& state, const char* what) {
  const Inputs& in = inputs();
  const std::vector<Fx> samples = sc_values<Fx>(in.samples);
  const std::vector<Fx> coefficients = sc_values<Fx>(in.coefficients);
  require_same(run_raw(in), run_sc(samples, coefficients), what);
  for (auto _ : state) {
    std::vector<Fx> out = run_sc(samples, coefficients);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations() * kItems);
  state.SetLabel("MACs/s = items_per_second");
}

void BM_ScFix(benchmark::State& state) { run_systemc<sc_dt::sc_fix>(state, "sc_fix"); }
// sc_fix_fast keeps values in a double: exact here (40 bits), not beyond 53.
void BM_ScFixFast(benchmark::State& state) {
  run_systemc<sc_dt::sc_fix_fast>(state, "sc_fix_fast");
}

BENCHMARK(BM_FixedRawOps);
BENCHMARK(BM_FixedCheckedApi);
BENCHMARK(BM_ScFix);
BENCHMARK(BM_ScFixFast);

}  // namespace

BENCHMARK_MAIN();
