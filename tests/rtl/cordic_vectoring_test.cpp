// bm_cordic_vectoring (verilated with A1's theta configuration) against
// bm::model::cordic_vectoring, bit for bit, with and without stalls.
#include <gtest/gtest.h>

#include <random>
#include <sstream>
#include <vector>

#include "Vbm_cordic_vectoring.h"
#include "bm/model/angle.hpp"
#include "bm/model/cordic.hpp"
#include "bm/tb/stream_harness.hpp"
#include "rtl_test_support.hpp"

namespace bm::rtl_test {
namespace {

struct CordicInput {
  std::int64_t x = 0;
  std::int64_t y = 0;
  std::int64_t angle = 0;  // the accumulator's start (a pre-rotation)
};

struct CordicOutput {
  std::int64_t magnitude = 0;
  std::int64_t angle = 0;
  bool operator==(const CordicOutput& o) const {
    return magnitude == o.magnitude && angle == o.angle;
  }
};

// The widths the unit was verilated with: A1's theta CORDIC (C + 5 bits,
// A + G + 1 accumulator bits), or the module defaults (the accumulator then
// has A + G bits) when the build passed no -G.
struct CordicUnit {
  using Model = Vbm_cordic_vectoring;
  using Input = CordicInput;
  using Output = CordicOutput;
  int width;
  int angle_width;
  int iterations;

  void drive(Model& m, const Input& v) const {
    tb::put_port(m.x_i, v.x, width);
    tb::put_port(m.y_i, v.y, width);
    tb::put_port(m.angle_i, v.angle, angle_width);
  }
  Output sample(const Model& m) const {
    return {tb::signed_port(m.magnitude_o, width), tb::signed_port(m.angle_o, angle_width)};
  }
  int latency() const { return iterations; }
};

CordicUnit unit() {
  const Config& c = config();
  const model::AngularUnitParams& a = c.params.angular_unit;
  const int atan_bits = a.angle_bits + a.cordic_guard_bits;
  return {a.cordic_frac_bits + 5, c.rtl_defaults ? atan_bits : atan_bits + 1, a.cordic_iterations};
}

std::vector<CordicInput> inputs(std::size_t n, std::uint32_t s) {
  const Config& c = config();
  const CordicUnit u = unit();
  // Both CORDICs of A1 see |x|, |y| below 6 (K |v| < 5.7); the last few
  // vectors are the extremes of that range.
  const std::int64_t limit = std::int64_t{6} << c.params.angular_unit.cordic_frac_bits;
  const std::int64_t base_half = std::int64_t{1} << (u.angle_width - 2);
  std::mt19937_64 rng(s);
  std::uniform_int_distribution<std::int64_t> x(0, limit);
  std::uniform_int_distribution<std::int64_t> y(-limit, limit);
  std::uniform_int_distribution<std::int64_t> base(-base_half, base_half);
  std::uniform_int_distribution<std::int64_t> tiny(-4, 4);
  std::vector<CordicInput> v;
  for (std::size_t i = 0; i < n; ++i) {
    if (i % 4 == 3) {
      v.push_back({tiny(rng) + 4, tiny(rng), base(rng)});  // near the origin
    } else {
      v.push_back({x(rng), y(rng), base(rng)});
    }
  }
  for (std::int64_t yy : {-limit, -1L, 0L, 1L, limit}) {
    for (std::int64_t xx : {0L, 1L, limit}) v.push_back({xx, yy, 0});
  }
  return v;
}

void expect_bit_exact(const std::vector<CordicInput>& in,
                      const tb::StreamResult<CordicOutput>& result) {
  ASSERT_TRUE(result.errors.empty()) << join(result.errors);
  ASSERT_EQ(result.outputs.size(), in.size());
  const Config& c = config();
  const CordicUnit u = unit();
  Mismatches bad;
  for (std::size_t i = 0; i < in.size(); ++i) {
    const model::CordicResult r = model::cordic_vectoring(in[i].x, in[i].y, c.tables,
                                                          c.params.angular_unit.cordic_iterations);
    // The RTL accumulator is angle_width bits and wraps; compare modulo that.
    const CordicOutput want{r.magnitude, model::wrap_angle(in[i].angle + r.angle, u.angle_width)};
    if (!(want == result.outputs[i])) {
      std::ostringstream s;
      s << "(" << in[i].x << ", " << in[i].y << ") from " << in[i].angle << ": rtl ("
        << result.outputs[i].magnitude << ", " << result.outputs[i].angle << "), model ("
        << want.magnitude << ", " << want.angle << ")";
      bad.add(s.str());
    }
  }
  EXPECT_EQ(bad.count(), 0) << bad.text();
}

TEST(RtlCordicVectoring, RandomVectorsBitExact) {
  const std::vector<CordicInput> in = inputs(50000, seed(41));
  tb::StreamHarness<CordicUnit> h(unit(), stream_options(seed(42)));
  const auto result = h.run(in);
  expect_bit_exact(in, result);
  for (std::uint64_t l : result.latencies) {
    ASSERT_EQ(l, static_cast<std::uint64_t>(unit().latency()));
  }
  EXPECT_TRUE(h.finish().empty());
}

TEST(RtlCordicVectoring, RandomStallsKeepEveryVectorInOrder) {
  const std::vector<CordicInput> in = inputs(20000, seed(43));
  tb::StreamHarness<CordicUnit> h(unit(), stream_options(seed(44), 0.5, 0.6, true));
  const auto result = h.run(in);
  expect_bit_exact(in, result);
  const auto errors = h.finish();
  EXPECT_TRUE(errors.empty()) << join(errors);
}

}  // namespace
}  // namespace bm::rtl_test
