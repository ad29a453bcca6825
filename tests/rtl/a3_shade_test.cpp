// A3 (bm_a3_shade, verilated with ExposeTerms) against bm::model::shade,
// angular_dot and specular_power, bit for bit: the output code, both flags,
// n'.l, n'.h and the power, for directed extremes, random angles and
// coefficients, and random stalls on both streams.
#include <gtest/gtest.h>

#include <random>
#include <sstream>
#include <vector>

#include "Vbm_a3_shade.h"
#include "bm/model/angular_unit.hpp"
#include "bm/tb/stream_harness.hpp"
#include "rtl_test_support.hpp"

namespace bm::rtl_test {
namespace {

using model::FxAngles;
using model::ShadeCoefficients;

struct ShadeInput {
  FxAngles n;
  FxAngles l;
  FxAngles h;
  ShadeCoefficients k;
};

struct ShadeOutput {
  std::int64_t code = 0;
  bool dot_saturated = false;
  bool clipped = false;
  std::int64_t dot_l = 0;
  std::int64_t dot_h = 0;
  std::int64_t power = 0;

  bool operator==(const ShadeOutput& o) const {
    return code == o.code && dot_saturated == o.dot_saturated && clipped == o.clipped &&
           dot_l == o.dot_l && dot_h == o.dot_h && power == o.power;
  }
};

std::ostream& operator<<(std::ostream& os, const ShadeOutput& o) {
  return os << "(code " << o.code << ", dot_saturated " << o.dot_saturated << ", clipped "
            << o.clipped << ", n.l " << o.dot_l << ", n.h " << o.dot_h << ", power " << o.power
            << ")";
}

constexpr int kLatency = 5;  // bm_pkg::A3Latency

struct A3Unit {
  using Model = Vbm_a3_shade;
  using Input = ShadeInput;
  using Output = ShadeOutput;
  int angle_bits;
  int coef_bits;
  int dot_bits;
  int power_bits;
  int output_bits;

  void drive(Model& m, const Input& v) const {
    tb::put_port(m.normal_theta_i, v.n.theta, angle_bits);
    tb::put_port(m.normal_phi_i, v.n.phi, angle_bits);
    tb::put_port(m.light_theta_i, v.l.theta, angle_bits);
    tb::put_port(m.light_phi_i, v.l.phi, angle_bits);
    tb::put_port(m.half_theta_i, v.h.theta, angle_bits);
    tb::put_port(m.half_phi_i, v.h.phi, angle_bits);
    tb::put_port(m.ambient_i, v.k.ambient, coef_bits);
    tb::put_port(m.specular_i, v.k.specular, coef_bits);
  }
  Output sample(const Model& m) const {
    Output o;
    o.code = tb::unsigned_port(m.code_o, output_bits);
    o.dot_saturated = m.dot_saturated_o != 0;
    o.clipped = m.clipped_o != 0;
    o.dot_l = tb::signed_port(m.dot_l_o, dot_bits);
    o.dot_h = tb::signed_port(m.dot_h_o, dot_bits);
    o.power = tb::unsigned_port(m.power_o, power_bits);
    return o;
  }
  int latency() const { return kLatency; }
};

A3Unit unit() {
  const model::Params& p = config().params;
  const model::AngularUnitParams& a = p.angular_unit;
  return {a.angle_bits, p.host.coef_frac_bits + 1, a.shade_frac_bits + 2, a.spec_entry_bits,
          a.output_bits};
}

ShadeOutput reference(const ShadeInput& v) {
  const Config& c = config();
  ShadeOutput o;
  o.code = model::shade(v.n, v.l, v.h, v.k, c.params, c.tables, &o.dot_saturated, &o.clipped);
  bool ignored = false;
  o.dot_l = model::angular_dot(v.n, v.l, c.params, c.tables, &ignored);
  o.dot_h = model::angular_dot(v.n, v.h, c.params, c.tables, &ignored);
  o.power = model::specular_power(o.dot_h, c.params, c.tables);
  return o;
}

struct Coverage {
  int clipped = 0;
  int dark = 0;  // code 0
};

Coverage expect_bit_exact(const std::vector<ShadeInput>& inputs,
                          const tb::StreamResult<ShadeOutput>& result) {
  Coverage cov;
  const auto counted_reference = [&](const ShadeInput& v) {
    const ShadeOutput want = reference(v);
    cov.clipped += want.clipped ? 1 : 0;
    cov.dark += want.code == 0 ? 1 : 0;
    return want;
  };
  expect_each_output(
      inputs, result, counted_reference, [&](std::size_t i, const ShadeOutput& want) {
        const ShadeInput& v = inputs[i];
        std::ostringstream s;
        s << "n (" << v.n.theta << ", " << v.n.phi << ") l (" << v.l.theta << ", " << v.l.phi
          << ") h (" << v.h.theta << ", " << v.h.phi << ") ambient " << v.k.ambient << " specular "
          << v.k.specular << ": rtl " << result.outputs[i] << ", model " << want;
        return s.str();
      });
  return cov;
}

std::vector<ShadeInput> directed_inputs() {
  const model::Params& p = config().params;
  const int a = p.angular_unit.angle_bits;
  const std::int64_t quarter = std::int64_t{1} << (a - 2);
  const std::int64_t half = 2 * quarter;
  const std::int64_t coef_max = (std::int64_t{1} << (p.host.coef_frac_bits + 1)) - 1;
  const std::int64_t coef_one = std::int64_t{1} << p.host.coef_frac_bits;
  // theta: the poles, the equator and their neighbours; phi: both sides of
  // the wrap at +-pi and of zero.
  const std::vector<std::int64_t> thetas{0, 1, quarter - 1, quarter, quarter + 1, half - 1, half};
  const std::vector<std::int64_t> phis{-half, -half + 1, -1, 0, 1, half - 1};
  const std::vector<std::int64_t> coefs{0, 1, coef_one, coef_max};
  std::vector<FxAngles> angles;
  for (std::int64_t t : thetas) {
    for (std::int64_t f : phis) angles.push_back({t, f});
  }
  std::vector<ShadeInput> v;
  for (const FxAngles& n : angles) {
    for (const FxAngles& l : angles) {
      // h = n gives n'.h = 1 (the last power knot), h = l an arbitrary one,
      // h opposite to n the clamp at 0.
      const FxAngles opposite{half - n.theta, n.phi - half};
      for (const FxAngles& h : {n, l, opposite}) {
        for (std::int64_t ambient : coefs) {
          for (std::int64_t specular : coefs) v.push_back({n, l, h, {ambient, specular}});
        }
      }
    }
  }
  return v;
}

std::vector<ShadeInput> random_inputs(std::size_t n, std::uint32_t s) {
  const model::Params& p = config().params;
  const int a = p.angular_unit.angle_bits;
  const std::int64_t half = std::int64_t{1} << (a - 1);
  const std::int64_t coef_max = (std::int64_t{1} << (p.host.coef_frac_bits + 1)) - 1;
  const std::int64_t coef_one = std::int64_t{1} << p.host.coef_frac_bits;
  std::mt19937_64 rng(s);
  std::uniform_int_distribution<std::int64_t> theta(0, half);                // A1's range
  std::uniform_int_distribution<std::int64_t> texel_theta(0, half / 2 - 1);  // A2's range
  std::uniform_int_distribution<std::int64_t> phi(-half, half - 1);
  std::uniform_int_distribution<std::int64_t> coef(0, coef_max);
  std::uniform_int_distribution<std::int64_t> small(-3, 3);
  std::uniform_int_distribution<int> pick(0, 9);
  const auto coefficient = [&]() {
    switch (pick(rng)) {
      case 0:
        return std::int64_t{0};
      case 1:
        return coef_max;
      case 2:
        return coef_one;
      default:
        return coef(rng);
    }
  };
  std::vector<ShadeInput> v;
  v.reserve(n);
  while (v.size() < n) {
    ShadeInput x;
    x.n = {pick(rng) < 5 ? texel_theta(rng) : theta(rng), phi(rng)};
    x.l = {theta(rng), phi(rng)};
    x.h = {theta(rng), phi(rng)};
    switch (pick(rng)) {
      case 0:  // light opposite to the normal
        x.l = {half - x.n.theta, x.n.phi - half};
        break;
      case 1: {  // grazing: l a little off the normal's equator
        const std::int64_t t = half / 2 - x.n.theta + small(rng);
        x.l = {t < 0 ? -t : t, x.n.phi + (t < 0 ? half : 0) + small(rng)};
        break;
      }
      case 2:  // h close to n: the top of the power table
        x.h = {x.n.theta, x.n.phi + small(rng)};
        break;
      default:
        break;
    }
    // Binary angles wrap: keep phi in the signed range the RTL ports carry.
    const auto wrap = [&](std::int64_t f) { return ((f + half) & (2 * half - 1)) - half; };
    x.l.phi = wrap(x.l.phi);
    x.h.phi = wrap(x.h.phi);
    x.k = {coefficient(), coefficient()};
    v.push_back(x);
  }
  return v;
}

TEST(RtlA3Shade, DirectedExtremesBitExact) {
  const std::vector<ShadeInput> inputs = directed_inputs();
  tb::StreamHarness<A3Unit> h(unit(), stream_options(seed(21)));
  const auto result = h.run(inputs);
  const Coverage cov = expect_bit_exact(inputs, result);
  EXPECT_GT(cov.clipped, 0) << "no directed case clips";
  EXPECT_GT(cov.dark, 0) << "no directed case is black";
  expect_steady_rate(result, inputs.size(), kLatency);
  expect_clean_finish(h);
}

TEST(RtlA3Shade, RandomAnglesAndCoefficientsBitExact) {
  const std::vector<ShadeInput> inputs = random_inputs(200000, seed(22));
  tb::StreamHarness<A3Unit> h(unit(), stream_options(seed(23)));
  const auto result = h.run(inputs);
  const Coverage cov = expect_bit_exact(inputs, result);
  EXPECT_GT(cov.clipped, 0);
  expect_steady_rate(result, inputs.size(), kLatency);
  expect_clean_finish(h);
}

TEST(RtlA3Shade, RandomStallsKeepEveryFragmentInOrder) {
  const std::vector<ShadeInput> inputs = random_inputs(40000, seed(24));
  tb::StreamHarness<A3Unit> h(unit(), stream_options(seed(25), 0.6, 0.5, true));
  const auto result = h.run(inputs);
  expect_bit_exact(inputs, result);
  expect_latency_at_least(result, kLatency);
  expect_clean_finish(h);
}

TEST(RtlA3Shade, AssertionCatchesInputChangedWhileStalled) {
  // The handshake assertions are live (--assert): a coefficient that changes
  // while the unit is stalled is reported.
  const A3Unit u = unit();
  const tb::StalledChange r = tb::change_input_while_stalled<Vbm_a3_shade>(
      seed(26), [&](Vbm_a3_shade& io) { u.drive(io, ShadeInput{}); },
      [](Vbm_a3_shade& io) { io.ambient_i ^= 1; });
  expect_stalled_change_caught(r);
}

}  // namespace
}  // namespace bm::rtl_test
