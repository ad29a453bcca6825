// Renormalization (bm_renormalize, verilated for table and for newton)
// against bm::model::renormalize, bit for bit: l', h' and the saturation flag
// for zero vectors, every normalization shift, full scale, rounding ties of
// the final narrowing, random vectors, and random stalls. The test sets leave
// light_unit.renormalize off, so the reference runs each set with it switched
// to table or newton, as the table file was built (bm_rtl_build).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>
#include <sstream>
#include <vector>

#include "Vbm_renormalize.h"
#include "Vbm_renormalize_newton.h"
#include "bm/model/light_unit.hpp"
#include "bm/tb/stream_harness.hpp"
#include "rtl_test_support.hpp"

namespace bm::rtl_test {
namespace {

using model::FxVec3;
using model::Renormalize;

// The test set with renormalization switched on, and its tables.
struct RenormSet {
  model::Params params;
  model::Tables tables;
};

const RenormSet& renorm_set(Renormalize mode) {
  const auto make = [](Renormalize m) {
    RenormSet s;
    s.params = config().params;
    s.params.light_unit.renormalize = m;
    s.tables = model::make_tables(s.params, config().shininess);
    return s;
  };
  static const RenormSet table = make(Renormalize::kTable);
  static const RenormSet newton = make(Renormalize::kNewton);
  return mode == Renormalize::kTable ? table : newton;
}

struct LightPair {
  FxVec3 l;  // s2.(I - 2)
  FxVec3 h;
};

struct RenormOutput {
  FxVec3 l;
  FxVec3 h;
  bool saturated = false;

  bool operator==(const RenormOutput& o) const {
    return l == o.l && h == o.h && saturated == o.saturated;
  }
};

std::ostream& operator<<(std::ostream& os, const RenormOutput& o) {
  return os << "l " << o.l << " h " << o.h << (o.saturated ? " sat" : "");
}

template <class M, int kLatency>
struct RenormUnit {
  using Model = M;
  using Input = LightPair;
  using Output = RenormOutput;
  int interp_bits;

  void drive(Model& m, const Input& v) const {
    for (const auto& [port, vec] : {std::pair{&m.light_i, v.l}, std::pair{&m.half_i, v.h}}) {
      tb::put_field(*port, 0, interp_bits, vec.x);
      tb::put_field(*port, 1, interp_bits, vec.y);
      tb::put_field(*port, 2, interp_bits, vec.z);
    }
  }
  Output sample(const Model& m) const {
    Output o;
    o.l = {tb::signed_field(m.light_o, 0, interp_bits), tb::signed_field(m.light_o, 1, interp_bits),
           tb::signed_field(m.light_o, 2, interp_bits)};
    o.h = {tb::signed_field(m.half_o, 0, interp_bits), tb::signed_field(m.half_o, 1, interp_bits),
           tb::signed_field(m.half_o, 2, interp_bits)};
    o.saturated = m.saturated_o != 0;
    return o;
  }
  // bm_renormalize's Latency: 4, and 3 more for the Newton step.
  int latency() const { return kLatency; }
};

using TableUnit = RenormUnit<Vbm_renormalize, 4>;
using NewtonUnit = RenormUnit<Vbm_renormalize_newton, 7>;

template <class Unit>
Unit unit() {
  return Unit{config().params.light_unit.interp_bits};
}

RenormOutput reference(const LightPair& v, Renormalize mode) {
  const RenormSet& s = renorm_set(mode);
  RenormOutput o;
  o.l = model::renormalize(v.l, s.params, s.tables, &o.saturated);
  o.h = model::renormalize(v.h, s.params, s.tables, &o.saturated);
  return o;
}

void expect_bit_exact(const std::vector<LightPair>& inputs,
                      const tb::StreamResult<RenormOutput>& result, Renormalize mode) {
  EXPECT_TRUE(result.errors.empty()) << join(result.errors);
  EXPECT_EQ(result.outputs.size(), inputs.size());
  if (result.outputs.size() != inputs.size()) return;
  Mismatches bad;
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const RenormOutput want = reference(inputs[i], mode);
    if (!(want == result.outputs[i])) {
      std::ostringstream s;
      s << "l " << inputs[i].l << " h " << inputs[i].h << ": rtl " << result.outputs[i]
        << ", model " << want;
      bad.add(s.str());
    }
  }
  EXPECT_EQ(bad.count(), 0) << bad.text();
}

std::int64_t max_raw(int bits) { return (std::int64_t{1} << (bits - 1)) - 1; }
std::int64_t min_raw(int bits) { return -(std::int64_t{1} << (bits - 1)); }

int bit_length(std::uint64_t v) {
  int n = 0;
  for (; v != 0; v >>= 1) ++n;
  return n;
}

// Whether some component of v is a rounding tie of the table mode's final
// narrowing (DATAPATH section 2 steps 1-3 and 5 for that one question), so
// that the directed set can be shown to contain ties.
bool has_table_tie(FxVec3 v) {
  const RenormSet& s = renorm_set(Renormalize::kTable);
  const model::LightUnitParams& l = s.params.light_unit;
  const int f = l.interp_bits - 2;
  const int e = l.renorm_entry_bits - 2;
  const int a = l.renorm_addr_bits;
  const std::int64_t q = v.x * v.x + v.y * v.y + v.z * v.z;
  if (q == 0) return false;
  const int d = 2 * f - bit_length(static_cast<std::uint64_t>(q));
  const int sh = d >= 0 ? d / 2 : -((1 - d) / 2);
  const std::int64_t m = sh >= 0 ? q << (2 * sh) : q >> (-2 * sh);
  const std::int64_t y =
      s.tables.rsqrt[static_cast<std::size_t>((m >> (2 * f - a)) - (std::int64_t{1} << (a - 2)))];
  const int shift = e - sh;
  if (shift <= 0) return false;
  const std::int64_t mask = (std::int64_t{1} << shift) - 1;
  for (std::int64_t c : {v.x, v.y, v.z}) {
    if (((c * y) & mask) == (std::int64_t{1} << (shift - 1))) return true;
  }
  return false;
}

std::vector<LightPair> directed_pairs() {
  const int ib = config().params.light_unit.interp_bits;
  const std::int64_t u = std::int64_t{1} << (ib - 2);
  const std::int64_t lo = min_raw(ib);
  const std::int64_t hi = max_raw(ib);
  std::vector<FxVec3> vs{{0, 0, 0},    {u, 0, 0},
                         {0, -u, 0},   {0, 0, u},
                         {lo, 0, 0},   {lo, lo, lo},
                         {hi, hi, hi}, {hi, lo, hi},
                         {1, 0, 0},    {0, 0, -1},
                         {1, 1, 1},    {-1, 1, -1},
                         {u, u, 0},    {u / 2, u / 2, u / 2}};
  // Every normalization shift: lengths 2^k and 2^k + 1 LSB along each axis.
  for (int k = 0; k < ib - 1; ++k) {
    const std::int64_t p = std::int64_t{1} << k;
    vs.push_back({p, 0, 0});
    vs.push_back({0, -p, 0});
    vs.push_back({0, 0, std::min(p + 1, hi)});
    vs.push_back({-p, p, std::min(p + 1, hi)});
  }
  // Rounding ties, found by search: short vectors, where the final shift is
  // small, tie most often.
  std::mt19937_64 rng(seed(61));
  std::uniform_int_distribution<std::int64_t> small(-64, 64);
  std::uniform_int_distribution<std::int64_t> any(lo, hi);
  int ties = 0;
  for (int i = 0; i < 2000000 && ties < 300; ++i) {
    const FxVec3 v = (i % 2) ? FxVec3{small(rng), small(rng), small(rng)}
                             : FxVec3{any(rng), any(rng) / 16, small(rng)};
    if (has_table_tie(v)) {
      vs.push_back(v);
      ++ties;
    }
  }
  std::vector<LightPair> out;
  for (std::size_t i = 0; i < vs.size(); ++i) out.push_back({vs[i], vs[(i * 7 + 3) % vs.size()]});
  return out;
}

std::vector<LightPair> random_pairs(std::size_t n, std::uint32_t s) {
  const int ib = config().params.light_unit.interp_bits;
  const std::int64_t lo = min_raw(ib);
  const std::int64_t hi = max_raw(ib);
  std::mt19937_64 rng(s);
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> length(0.3, 1.1);  // what interpolation leaves
  std::uniform_int_distribution<std::int64_t> any(lo, hi);
  std::uniform_int_distribution<int> kind(0, 9);
  std::uniform_int_distribution<int> octave(0, ib - 2);
  const auto vector = [&]() -> FxVec3 {
    switch (kind(rng)) {
      case 0:
        return {any(rng), any(rng), any(rng)};
      case 1: {
        // Any length down to 1 LSB: each normalization shift.
        const std::int64_t r = std::int64_t{1} << octave(rng);
        std::uniform_int_distribution<std::int64_t> c(-r, r);
        return {c(rng), c(rng), c(rng)};
      }
      case 2:
        if (kind(rng) == 0) return {0, 0, 0};
        [[fallthrough]];
      default: {
        const double x = g(rng), y = g(rng), z = g(rng);
        const double scale = length(rng) / std::sqrt(x * x + y * y + z * z);
        const auto q = [&](double c) {
          return std::clamp(static_cast<std::int64_t>(std::llround(std::ldexp(c * scale, ib - 2))),
                            lo, hi);
        };
        return {q(x), q(y), q(z)};
      }
    }
  };
  std::vector<LightPair> out;
  out.reserve(n);
  while (out.size() < n) out.push_back({vector(), vector()});
  return out;
}

template <class Unit>
void run_bit_exact(const std::vector<LightPair>& inputs, Renormalize mode, std::uint32_t s,
                   bool stalls) {
  const Unit u = unit<Unit>();
  tb::StreamHarness<Unit> h(u, stalls ? stream_options(s, 0.6, 0.5, true) : stream_options(s));
  const auto result = h.run(inputs);
  expect_bit_exact(inputs, result, mode);
  const auto latency = static_cast<std::uint64_t>(u.latency());
  if (stalls) {
    for (std::uint64_t l : result.latencies) ASSERT_GE(l, latency);
  } else {
    for (std::uint64_t l : result.latencies) ASSERT_EQ(l, latency);
    EXPECT_EQ(result.cycles, inputs.size() + latency);
  }
  const auto errors = h.finish();
  EXPECT_TRUE(errors.empty()) << join(errors);
}

std::string entries_of(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << path;
  std::string line, out;
  while (std::getline(in, line)) {
    if (line.rfind("//", 0) != 0) out += line + "\n";
  }
  return out;
}

TEST(RtlRenormalize, TableFileMatchesTheGenerator) {
  const RenormSet& s = renorm_set(Renormalize::kTable);
  const std::string generated =
      model::readmemh(s.tables.rsqrt, s.params.light_unit.renorm_entry_bits, "");
  std::istringstream in(generated);
  std::string line, want;
  while (std::getline(in, line)) {
    if (line.rfind("//", 0) != 0) want += line + "\n";
  }
  EXPECT_EQ(entries_of(config().table_dir + "/bm_rsqrt.memh"), want);
  EXPECT_EQ(renorm_set(Renormalize::kNewton).tables.rsqrt, s.tables.rsqrt);
}

TEST(RtlRenormalize, DirectedTableBitExact) {
  const std::vector<LightPair> inputs = directed_pairs();
  int ties = 0;
  for (const LightPair& p : inputs) ties += has_table_tie(p.l) ? 1 : 0;
  EXPECT_GE(ties, 50) << "too few rounding ties";
  run_bit_exact<TableUnit>(inputs, Renormalize::kTable, seed(62), false);
}

TEST(RtlRenormalize, DirectedNewtonBitExact) {
  run_bit_exact<NewtonUnit>(directed_pairs(), Renormalize::kNewton, seed(63), false);
}

TEST(RtlRenormalize, RandomTableBitExact) {
  run_bit_exact<TableUnit>(random_pairs(100000, seed(64)), Renormalize::kTable, seed(65), false);
}

TEST(RtlRenormalize, RandomNewtonBitExact) {
  run_bit_exact<NewtonUnit>(random_pairs(100000, seed(66)), Renormalize::kNewton, seed(67), false);
}

TEST(RtlRenormalize, RandomStallsKeepEveryFragmentInOrder) {
  run_bit_exact<TableUnit>(random_pairs(20000, seed(68)), Renormalize::kTable, seed(69), true);
  run_bit_exact<NewtonUnit>(random_pairs(20000, seed(70)), Renormalize::kNewton, seed(71), true);
}

TEST(RtlRenormalize, UnitLengthAfterRenormalization) {
  // Independent of the model: vectors of any length in the usual range come
  // out within a few table steps of unit length.
  const int ib = config().params.light_unit.interp_bits;
  const int a = config().params.light_unit.renorm_addr_bits;
  const int e = config().params.light_unit.renorm_entry_bits - 2;
  const std::vector<LightPair> inputs = random_pairs(2000, seed(72));
  const TableUnit u = unit<TableUnit>();
  tb::StreamHarness<TableUnit> h(u, stream_options(seed(73)));
  const auto result = h.run(inputs);
  ASSERT_EQ(result.outputs.size(), inputs.size());
  // The table samples 1/sqrt(m) at bucket midpoints 2^-a apart on [1/4, 1):
  // a relative error up to about 2^-a (the slope of 1/sqrt at 1/4 times half a
  // bucket), plus the entry's and the output's rounding.
  const double tolerance = std::ldexp(1.0, -a) + std::ldexp(2.0, -e) + std::ldexp(4.0, -(ib - 2));
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const FxVec3 in = inputs[i].l;
    const FxVec3 out = result.outputs[i].l;
    const double in_len = std::hypot(in.x, in.y, in.z);
    if (in_len < 64) continue;  // short inputs carry too few bits of direction
    const double len = std::ldexp(std::hypot(out.x, out.y, out.z), -(ib - 2));
    EXPECT_NEAR(len, 1.0, tolerance) << "l (" << in.x << ", " << in.y << ", " << in.z << ")";
  }
}

TEST(RtlRenormalize, AssertionCatchesInputChangedWhileStalled) {
  const TableUnit u = unit<TableUnit>();
  const tb::StalledChange r = tb::change_input_while_stalled<Vbm_renormalize>(
      seed(74), [&](Vbm_renormalize& io) { u.drive(io, LightPair{}); },
      [&](Vbm_renormalize& io) { tb::put_field(io.half_i, 2, u.interp_bits, 1); });
  ASSERT_TRUE(r.stalled);
  EXPECT_TRUE(r.quiet_while_held);
  EXPECT_TRUE(r.caught);
}

}  // namespace
}  // namespace bm::rtl_test
