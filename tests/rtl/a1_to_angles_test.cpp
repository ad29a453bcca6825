// A1 (bm_a1_to_angles) against bm::model::vector_to_angles, bit for bit:
// directed corners, random vectors, and random stalls on both streams.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>
#include <vector>

#include "Vbm_a1_to_angles.h"
#include "bm/model/cordic.hpp"
#include "bm/tb/stream_harness.hpp"
#include "rtl_test_support.hpp"

namespace bm::rtl_test {
namespace {

using model::FxAngles;
using model::FxVec3;

struct A1Unit {
  using Model = Vbm_a1_to_angles;
  using Input = FxVec3;
  using Output = FxAngles;
  int in_bits;
  int angle_bits;
  int iterations;

  void drive(Model& m, const Input& v) const {
    tb::put_port(m.x_i, v.x, in_bits);
    tb::put_port(m.y_i, v.y, in_bits);
    tb::put_port(m.z_i, v.z, in_bits);
  }
  Output sample(const Model& m) const {
    return {tb::unsigned_port(m.theta_o, angle_bits), tb::signed_port(m.phi_o, angle_bits)};
  }
  // bm_a1_to_angles: 2 n + 3 (see its header comment and bm_pkg).
  int latency() const { return 2 * iterations + 3; }
};

A1Unit unit() {
  const model::Params& p = config().params;
  return {p.light_unit.interp_bits, p.angular_unit.angle_bits, p.angular_unit.cordic_iterations};
}

int in_frac() { return config().params.light_unit.interp_bits - 2; }

void expect_bit_exact(const std::vector<FxVec3>& inputs, const tb::StreamResult<FxAngles>& result) {
  const Config& c = config();
  const auto reference = [&](const FxVec3& v) {
    return model::vector_to_angles(v, in_frac(), c.params, c.tables);
  };
  expect_each_output(inputs, result, reference, [&](std::size_t i, const FxAngles& want) {
    const FxAngles got = result.outputs[i];
    std::ostringstream s;
    s << "v = (" << inputs[i].x << ", " << inputs[i].y << ", " << inputs[i].z << "): rtl (theta "
      << got.theta << ", phi " << got.phi << "), model (theta " << want.theta << ", phi "
      << want.phi << ")";
    return s.str();
  });
}

std::vector<FxVec3> corner_vectors() {
  const int bits = config().params.light_unit.interp_bits;
  const std::int64_t one = std::int64_t{1} << (bits - 2);
  const std::int64_t max = (std::int64_t{1} << (bits - 1)) - 1;
  const std::int64_t min = -max - 1;
  // Full scale, unit length, its neighbours, a half and the smallest steps:
  // their products cover the axes, the poles theta = 0 and pi, the zero
  // vector and zero (x, y), and phi next to the wrap at +-pi (x < 0, y = 0 or
  // +-1 LSB).
  const std::vector<std::int64_t> values{min, min + 1, -one - 1, -one, -one + 1, -one / 2, -1, 0,
                                         1,   one / 2, one - 1,  one,  one + 1,  max - 1,  max};
  std::vector<FxVec3> v;
  for (std::int64_t x : values) {
    for (std::int64_t y : values) {
      for (std::int64_t z : values) v.push_back({x, y, z});
    }
  }
  // Short vectors at the poles: there the CORDICs' flooring shifts drive the
  // theta accumulator below 0 and beyond pi (e.g. (0, 0, -8 LSB) rounds to
  // 190 degrees before the clamp), so both clamps are exercised.
  for (std::int64_t x = -2; x <= 2; ++x) {
    for (std::int64_t y = -2; y <= 2; ++y) {
      for (std::int64_t z = -1024; z <= 1024; ++z) v.push_back({x, y, z});
    }
  }
  return v;
}

std::vector<FxVec3> random_vectors(std::size_t n, std::uint32_t s) {
  const int bits = config().params.light_unit.interp_bits;
  const std::int64_t one = std::int64_t{1} << (bits - 2);
  const std::int64_t max = (std::int64_t{1} << (bits - 1)) - 1;
  const std::int64_t min = -max - 1;
  std::mt19937_64 rng(s);
  std::uniform_int_distribution<std::int64_t> full(min, max);
  std::uniform_int_distribution<std::int64_t> tiny(-8, 8);
  std::uniform_int_distribution<int> kind(0, 3);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> length(0.5, 1.05);
  const auto clamp = [&](double r) {
    const auto q = static_cast<std::int64_t>(std::llround(r));
    return q < min ? min : (q > max ? max : q);
  };
  std::vector<FxVec3> v;
  v.reserve(n);
  while (v.size() < n) {
    switch (kind(rng)) {
      case 0:  // anywhere in the input format
        v.push_back({full(rng), full(rng), full(rng)});
        break;
      case 1: {  // directions with the lengths interpolation leaves
        const double x = gauss(rng), y = gauss(rng), z = gauss(rng);
        const double norm = std::sqrt(x * x + y * y + z * z);
        if (norm == 0.0) break;
        const double scale = length(rng) * static_cast<double>(one) / norm;
        v.push_back({clamp(x * scale), clamp(y * scale), clamp(z * scale)});
        break;
      }
      case 2:  // near the origin, where rounding decides everything
        v.push_back({tiny(rng), tiny(rng), tiny(rng)});
        break;
      default: {  // near an axis or a pole
        FxVec3 a{tiny(rng), tiny(rng), tiny(rng)};
        const std::int64_t big = full(rng);
        switch (kind(rng) % 3) {
          case 0:
            a.x = big;
            break;
          case 1:
            a.y = big;
            break;
          default:
            a.z = big;
            break;
        }
        v.push_back(a);
        break;
      }
    }
  }
  return v;
}

TEST(RtlA1ToAngles, DirectedCornersBitExact) {
  const std::vector<FxVec3> inputs = corner_vectors();
  tb::StreamHarness<A1Unit> h(unit(), stream_options(seed(11)));
  const auto result = h.run(inputs);
  expect_bit_exact(inputs, result);
  expect_steady_rate(result, inputs.size(), unit().latency());
  expect_clean_finish(h);
}

TEST(RtlA1ToAngles, RandomVectorsBitExact) {
  const std::vector<FxVec3> inputs = random_vectors(200000, seed(12));
  tb::StreamHarness<A1Unit> h(unit(), stream_options(seed(13)));
  const auto result = h.run(inputs);
  expect_bit_exact(inputs, result);
  expect_steady_rate(result, inputs.size(), unit().latency());
  expect_clean_finish(h);
}

TEST(RtlA1ToAngles, RandomStallsKeepEveryVectorInOrder) {
  const std::vector<FxVec3> inputs = random_vectors(40000, seed(14));
  tb::StreamHarness<A1Unit> h(unit(), stream_options(seed(15), 0.7, 0.5, true));
  const auto result = h.run(inputs);
  expect_bit_exact(inputs, result);
  expect_latency_at_least(result, unit().latency());
  expect_clean_finish(h);
}

TEST(RtlA1ToAngles, SinkStallsDoNotCostThroughputOnceReleased) {
  // The sink stops for a while, then takes every cycle: the unit must resume
  // at one vector per cycle with nothing lost.
  const std::vector<FxVec3> inputs = random_vectors(2000, seed(16));
  tb::StreamHarness<A1Unit> stalled(unit(), stream_options(seed(17), 1.0, 0.1));
  const auto a = stalled.run(std::vector<FxVec3>(inputs.begin(), inputs.begin() + 1000));
  ASSERT_TRUE(a.errors.empty()) << join(a.errors);
  expect_clean_finish(stalled);
  const auto b = stalled.run(std::vector<FxVec3>(inputs.begin() + 1000, inputs.end()));
  ASSERT_TRUE(b.errors.empty()) << join(b.errors);
}

TEST(RtlA1ToAngles, AssertionCatchesInputChangedWhileStalled) {
  // The handshake assertions are live in the verilated model (--assert): an
  // upstream that changes its data while the unit is not ready is reported.
  const A1Unit u = unit();
  const auto offer = [&](Vbm_a1_to_angles& io) { u.drive(io, {1, 2, 3}); };
  const auto change = [&](Vbm_a1_to_angles& io) { u.drive(io, {4, 5, 6}); };
  // The whole pipeline fills before the unit stops taking.
  const tb::StalledChange r =
      tb::change_input_while_stalled<Vbm_a1_to_angles>(seed(18), offer, change, 1000);
  expect_stalled_change_caught(r);
}

}  // namespace
}  // namespace bm::rtl_test
