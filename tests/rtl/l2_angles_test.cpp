// L2 in the angle domain (bm_l2_angles) against bm::model::first_weight and
// interpolate_angles, bit for bit: hand-computed cases (the phi wrap across
// +-pi both ways, an arc of exactly half a turn, the corner weights, w1 + w2
// = 1 and > 1 with theta beyond the A-bit range, rounding ties in each
// mode), random triangles and weights, back-to-back fragments with and
// without back-pressure, and the latency.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <random>
#include <sstream>
#include <vector>

#include "Vbm_l2_angles.h"
#include "bm/model/fixed.hpp"
#include "bm/model/light_unit.hpp"
#include "bm/tb/stream_harness.hpp"
#include "l2_cases.hpp"
#include "rtl_test_support.hpp"

namespace bm::rtl_test {
namespace {

using model::FxAngles;

constexpr int kLatency = 3;  // bm_l2_angles' Latency (bm_pkg::L2Latency)

using Fragment = L2Fragment<FxAngles>;  // angles of l'_k, h'_k from A1

struct AnglesOutput {
  FxAngles l;
  FxAngles h;

  bool operator==(const AnglesOutput& o) const { return l == o.l && h == o.h; }
};

std::ostream& operator<<(std::ostream& os, const AnglesOutput& o) {
  return os << "l' " << o.l << " h' " << o.h;
}

int angle_bits() { return config().params.angular_unit.angle_bits; }
int bary_bits() { return config().params.host.bary_frac_bits; }

struct L2AnglesUnit {
  using Model = Vbm_l2_angles;
  using Input = Fragment;
  using Output = AnglesOutput;
  int angle_bits;
  int weight_bits;

  void drive(Model& m, const Input& f) const {
    for (int k = 0; k < 3; ++k) {
      const auto kk = static_cast<std::size_t>(k);
      tb::put_field(m.light_theta_i, k, angle_bits, f.l[kk].theta);
      tb::put_field(m.light_phi_i, k, angle_bits, f.l[kk].phi);
      tb::put_field(m.half_theta_i, k, angle_bits, f.h[kk].theta);
      tb::put_field(m.half_phi_i, k, angle_bits, f.h[kk].phi);
    }
    tb::put_port(m.w1_i, f.w1, weight_bits);
    tb::put_port(m.w2_i, f.w2, weight_bits);
  }
  Output sample(const Model& m) const {
    // theta_o is A + 2 bits unsigned (the model's value, never wrapped).
    return {{tb::unsigned_port(m.light_theta_o, angle_bits + 2),
             tb::signed_port(m.light_phi_o, angle_bits)},
            {tb::unsigned_port(m.half_theta_o, angle_bits + 2),
             tb::signed_port(m.half_phi_o, angle_bits)}};
  }
  int latency() const { return kLatency; }
};

L2AnglesUnit unit() { return {angle_bits(), bary_bits() + 1}; }

AnglesOutput reference(const Fragment& f) {
  const model::Params& p = config().params;
  const std::array<std::int64_t, 3> w = weights_of(f);
  return {model::interpolate_angles(f.l, w, p), model::interpolate_angles(f.h, w, p)};
}

// v modulo 2^A as a signed A-bit angle, written out here so that the
// hand-computed expectations do not lean on the model.
std::int64_t wrap(std::int64_t v) {
  const std::int64_t turn = std::int64_t{1} << angle_bits();
  const std::int64_t m = ((v % turn) + turn) % turn;
  return m >= turn / 2 ? m - turn : m;
}

struct Coverage {
  int w0_clamped = 0;
  int arc_wrapped = 0;   // some phi_k - phi_0 left [-pi, pi) before its wrap
  int phi_wrapped = 0;   // phi_0 + the rounded arc left [-pi, pi) before the final wrap
  int theta_beyond = 0;  // theta >= 2^A: needs the two extra output bits
  int theta_ties = 0;    // the exact theta sum halfway between two results
  int phi_ties = 0;
};

void count(const Fragment& f, Coverage& cov) {
  const int W = bary_bits();
  const std::int64_t one = std::int64_t{1} << W;
  const std::int64_t half_turn = std::int64_t{1} << (angle_bits() - 1);
  const std::int64_t mask = one - 1;
  const std::int64_t tie = one / 2;
  const std::array<std::int64_t, 3> w = weights_of(f);
  cov.w0_clamped += f.w1 + f.w2 > one ? 1 : 0;
  const AnglesOutput want = reference(f);
  for (const auto* v : {&f.l, &f.h}) {
    const auto& a = *v;
    std::int64_t theta_acc = 0;
    for (std::size_t k = 0; k < 3; ++k) theta_acc += w[k] * a[k].theta;
    cov.theta_ties += (theta_acc & mask) == tie ? 1 : 0;
    const std::int64_t raw1 = a[1].phi - a[0].phi;
    const std::int64_t raw2 = a[2].phi - a[0].phi;
    cov.arc_wrapped += (raw1 != wrap(raw1) || raw2 != wrap(raw2)) ? 1 : 0;
    const std::int64_t arc_acc = f.w1 * wrap(raw1) + f.w2 * wrap(raw2);
    cov.phi_ties += (arc_acc & mask) == tie ? 1 : 0;
    const std::int64_t sum = a[0].phi + model::shift_right_rounded(
                                            arc_acc, W, config().params.light_unit.interp_rounding);
    cov.phi_wrapped += (sum < -half_turn || sum >= half_turn) ? 1 : 0;
  }
  cov.theta_beyond += want.l.theta >= 2 * half_turn || want.h.theta >= 2 * half_turn ? 1 : 0;
}

Coverage expect_bit_exact(const std::vector<Fragment>& inputs,
                          const tb::StreamResult<AnglesOutput>& result) {
  Coverage cov;
  const auto counted_reference = [&](const Fragment& f) {
    count(f, cov);
    return reference(f);
  };
  expect_each_output(inputs, result, counted_reference,
                     [&](std::size_t i, const AnglesOutput& want) {
                       return describe_mismatch("fragment", i, inputs[i], result.outputs[i], want);
                     });
  return cov;
}

// One vector's hand-computed case: the weights, the angles at the vertices
// and the interpolated angles (theta and phi) worked out on paper.
struct HandCase {
  const char* what;
  std::int64_t w1, w2;
  std::array<FxAngles, 3> v;
  FxAngles want;
};

// theta and phi in units of the circle: pi = 2^(A-1), pi/2 = q, pi/4 = e,
// pi/8 = s; one = 2^W. Every case holds for A >= 10, W >= A + 2 (all three
// test sets) except where a condition is given.
std::vector<HandCase> hand_cases() {
  const int A = angle_bits();
  const int W = bary_bits();
  const std::int64_t pi = std::int64_t{1} << (A - 1);
  const std::int64_t q = pi / 2, e = pi / 4, s = pi / 8;
  const std::int64_t one = std::int64_t{1} << W;
  const std::int64_t wmax = 2 * one - 1;
  const auto r = config().params.light_unit.interp_rounding;
  // A value x + 1/2 rounded: floor for truncate, up for round_half_up, to
  // the even neighbour for convergent.
  const auto tie = [&](std::int64_t floor_value) {
    switch (r) {
      case model::Rounding::kTruncate:
        return floor_value;
      case model::Rounding::kRoundHalfUp:
        return floor_value + 1;
      default:
        return (floor_value & 1) == 0 ? floor_value : floor_value + 1;
    }
  };
  std::vector<HandCase> c{
      // Halfway from pi - pi/8 to -pi + pi/8 is the short way, through pi:
      // the arc is +pi/4 and the result pi wraps to -pi. (Interpolating the
      // raw values would give 0, the opposite direction.)
      {"wrap up through pi",
       one / 2,
       0,
       {{{q, pi - s}, {q / 2, -pi + s}, {0, pi - s}}},
       {3 * q / 4, -pi}},
      // From -pi + pi/8 three quarters of the way to pi - pi/8, downwards:
      // -pi + pi/8 - 3 pi/16 = -pi - pi/16 wraps to pi - pi/16.
      {"wrap down through -pi",
       3 * one / 4,
       0,
       {{{0, -pi + s}, {4 * s, pi - s}, {7, 0}}},
       {3 * s, pi - s / 2}},
      // The largest and the smallest angle are one LSB apart: the arc is -1,
      // and the corner weight returns vertex 1 exactly.
      {"arc of one LSB across -pi", one, 0, {{{1, -pi}, {pi, pi - 1}, {0, 0}}}, {pi, pi - 1}},
      // An arc of exactly half a turn is taken as -pi (the binary angles'
      // range is [-pi, pi)): from pi/2 halfway to -pi/2 passes through 0.
      {"half-turn arc is negative", one / 2, 0, {{{e, q}, {3 * e, -q}, {0, 0}}}, {2 * e, 0}},
      // Three vertices: from phi_0 = pi - pi/4 both arcs cross pi (+pi/2
      // each); w0 = 1/2, w1 = w2 = 1/4 add pi/4, and pi wraps to -pi.
      {"three vertices across pi",
       one / 4,
       one / 4,
       {{{pi, pi - e}, {0, -pi + e}, {pi / 2, -pi + e}}},
       {5 * pi / 8, -pi}},
      // Corners: w1 = w2 = 0 is vertex 0, (1, 0) vertex 1, (0, 1) vertex 2.
      {"corner vertex 0", 0, 0, {{{pi, -pi}, {1, 5}, {q, -q}}}, {pi, -pi}},
      {"corner vertex 1", one, 0, {{{pi, -pi}, {1, q + 3}, {q, -q}}}, {1, q + 3}},
      {"corner vertex 2", 0, one, {{{pi, pi - 1}, {1, 5}, {q, -pi}}}, {q, -pi}},
      // w1 + w2 = 1 exactly, w0 = 0: the midpoint of vertices 1 and 2. From
      // phi_0 = pi - 1 the arcs are -pi/2 + 1 and 3 pi/4 + 1 (the short way
      // to -pi/4 crosses pi); half their sum is pi/8 + 1, so phi = pi + pi/8
      // wraps to -pi + pi/8.
      {"w1 + w2 = 1 midpoint",
       one / 2,
       one / 2,
       {{{pi, pi - 1}, {q, q}, {e + 2, -e}}},
       {e + s + 1, -pi + s}},
      // w1 + w2 = 1 with ties: theta 5/2 and 7/2, phi 5/2 and -7/2.
      {"w1 + w2 = 1 ties", one / 2, one / 2, {{{0, 0}, {5, 5}, {0, 0}}}, {tie(2), tie(2)}},
      {"tie at 7/2, -7/2", one / 2, one / 2, {{{pi, 0}, {7, -7}, {0, 0}}}, {tie(3), tie(-4)}},
      {"tie at -5/2", one / 2, 0, {{{4, 0}, {1, -5}, {0, 0}}}, {tie(2), tie(-3)}},
      // w1 + w2 = 1 + 1 LSB: w0 = max(0, -1) = 0 (an unclamped w0 = -1 on
      // theta_0 = pi would pull theta below pi/2).
      {"w1 + w2 = 1 + 1 LSB", one, 1, {{{pi, q}, {q, 0}, {0, q}}}, {q, 0}},
      // w1 = w2 = 1, w0 = 0: theta = theta_1 + theta_2 = 2 pi, beyond the A
      // bits; phi = 0 + pi/2 + pi/2 wraps to -pi.
      {"w1 = w2 = 1", one, one, {{{0, 0}, {pi, q}, {pi, q}}}, {2 * pi, -pi}},
      // w1 = 1, w2 = 1/2 on arcs of -pi/2 and -pi (a half turn is
      // negative): phi = pi/8 - pi/2 - pi/2.
      {"w1 + w2 = 3/2", one, one / 2, {{{0, s}, {q, s - q}, {e, s - pi}}}, {q + e / 2, s - pi}},
  };
  // Both weights at the u1.W maximum on the largest A-bit theta:
  // theta_acc = 2 (2^(W+1) - 1)(2^A - 1) = 2^W 4 (2^A - 1) - 2 (2^A - 1),
  // which rounds to 4 (2^A - 1) when 2 (2^A - 1) < 2^(W-1), or to one less
  // when truncating. Both arcs are -pi: their weighted sum is
  // -2^(A+1) + 2^(A-W) (both whole turns once rounded), so phi = phi_0.
  if (2 * (2 * pi - 1) < one / 2) {
    const std::int64_t top = 4 * (2 * pi - 1);
    c.push_back({"w1 = w2 = maximum",
                 wmax,
                 wmax,
                 {{{2 * pi - 1, s}, {2 * pi - 1, s - pi}, {2 * pi - 1, s - pi}}},
                 {r == model::Rounding::kTruncate ? top - 1 : top, s}});
  }
  return c;
}

// Fragment i carries hand case i as l' and, as h', the same case turned by
// half a circle (every phi_k + pi): the arcs are the same, so h' = l' + pi.
std::vector<Fragment> hand_fragments(const std::vector<HandCase>& cases) {
  const std::int64_t pi = std::int64_t{1} << (angle_bits() - 1);
  std::vector<Fragment> out;
  for (const HandCase& c : cases) {
    Fragment f;
    f.w1 = c.w1;
    f.w2 = c.w2;
    f.l = c.v;
    for (std::size_t k = 0; k < 3; ++k) f.h[k] = {c.v[k].theta, wrap(c.v[k].phi + pi)};
    out.push_back(f);
  }
  return out;
}

TEST(RtlL2Angles, HandComputedWrapCornersAndTies) {
  const std::vector<HandCase> cases = hand_cases();
  const std::vector<Fragment> inputs = hand_fragments(cases);
  tb::StreamHarness<L2AnglesUnit> h(unit(), stream_options(seed(81)));
  const auto result = h.run(inputs);
  const Coverage cov = expect_bit_exact(inputs, result);
  ASSERT_EQ(result.outputs.size(), cases.size());
  const std::int64_t pi = std::int64_t{1} << (angle_bits() - 1);
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const FxAngles want_h{cases[i].want.theta, wrap(cases[i].want.phi + pi)};
    EXPECT_EQ(result.outputs[i].l, cases[i].want) << cases[i].what;
    EXPECT_EQ(result.outputs[i].h, want_h) << cases[i].what << " (h', turned by pi)";
  }
  EXPECT_GT(cov.w0_clamped, 0);
  EXPECT_GT(cov.arc_wrapped, 0);
  EXPECT_GT(cov.phi_wrapped, 0);
  EXPECT_GT(cov.theta_beyond, 0);
  EXPECT_GT(cov.theta_ties, 0);
  EXPECT_GT(cov.phi_ties, 0);
  expect_steady_rate(result, inputs.size(), kLatency);
  expect_clean_finish(h);
}

std::vector<Fragment> random_fragments(std::size_t n, std::uint32_t s) {
  const int A = angle_bits();
  const int W = bary_bits();
  const std::int64_t pi = std::int64_t{1} << (A - 1);
  std::mt19937_64 rng(s);
  std::uniform_int_distribution<std::int64_t> a1_theta(0, pi);  // what A1 sends
  std::uniform_int_distribution<std::int64_t> any_theta(0, 2 * pi - 1);
  std::uniform_int_distribution<std::int64_t> any_phi(-pi, pi - 1);
  std::uniform_int_distribution<std::int64_t> near(-pi / 8, pi / 8);
  std::uniform_int_distribution<int> kind(0, 9);
  std::vector<Fragment> out;
  out.reserve(n);
  while (out.size() < n) {
    Fragment f;
    for (auto* v : {&f.l, &f.h}) {
      const int k = kind(rng);
      // Phi anywhere; or the vertices close together around a random
      // direction (a small triangle, what a mesh mostly gives), which is
      // also around +-pi often enough to wrap.
      const std::int64_t centre = any_phi(rng);
      for (FxAngles& a : *v) {
        a.theta = k <= 7 ? a1_theta(rng) : any_theta(rng);
        a.phi = k <= 4 ? any_phi(rng) : wrap(centre + near(rng));
      }
    }
    random_weights(rng, W, f);
    out.push_back(f);
  }
  return out;
}

TEST(RtlL2Angles, RandomTrianglesAndWeightsBackToBackBitExact) {
  const std::vector<Fragment> inputs = random_fragments(150000, seed(82));
  tb::StreamHarness<L2AnglesUnit> h(unit(), stream_options(seed(83)));
  const auto result = h.run(inputs);
  const Coverage cov = expect_bit_exact(inputs, result);
  EXPECT_GT(cov.w0_clamped, 1000);
  EXPECT_GT(cov.arc_wrapped, 1000);
  EXPECT_GT(cov.phi_wrapped, 1000);
  EXPECT_GT(cov.theta_beyond, 100);
  expect_steady_rate(result, inputs.size(), kLatency);
  expect_clean_finish(h);
}

TEST(RtlL2Angles, BackToBackUnderBackPressureKeepsEveryFragmentInOrder) {
  // An input offered every cycle, the sink ready half the time: the unit
  // stops as a whole, loses nothing and reorders nothing.
  const std::vector<Fragment> inputs = random_fragments(30000, seed(84));
  tb::StreamHarness<L2AnglesUnit> h(unit(), stream_options(seed(85), 1.0, 0.5, true));
  const auto result = h.run(inputs);
  expect_bit_exact(inputs, result);
  std::size_t delayed = 0;
  for (std::uint64_t l : result.latencies) {
    ASSERT_GE(l, static_cast<std::uint64_t>(kLatency));
    delayed += l > kLatency ? 1 : 0;
  }
  EXPECT_GT(delayed, inputs.size() / 4) << "the back-pressure hardly stalled the unit";
  expect_clean_finish(h);
}

TEST(RtlL2Angles, RandomBubblesAndStallsBitExact) {
  const std::vector<Fragment> inputs = random_fragments(30000, seed(86));
  tb::StreamHarness<L2AnglesUnit> h(unit(), stream_options(seed(87), 0.6, 0.5, true));
  const auto result = h.run(inputs);
  expect_bit_exact(inputs, result);
  expect_latency_at_least(result, kLatency);
  expect_clean_finish(h);
}

TEST(RtlL2Angles, LatencyIsThreeCycles) {
  // Alone, and with random gaps between fragments: without back-pressure a
  // fragment always leaves three cycles after it was taken.
  const std::vector<Fragment> inputs = random_fragments(2000, seed(88));
  {
    tb::StreamHarness<L2AnglesUnit> single(unit(), stream_options(seed(89)));
    const auto one = single.run({inputs.front()});
    ASSERT_EQ(one.latencies.size(), 1u);
    expect_steady_rate(one, 1, kLatency);
    expect_clean_finish(single);
  }
  tb::StreamHarness<L2AnglesUnit> sparse(unit(), stream_options(seed(90), 0.3, 1.0));
  const auto gaps = sparse.run(inputs);
  expect_bit_exact(inputs, gaps);
  for (std::uint64_t l : gaps.latencies) ASSERT_EQ(l, static_cast<std::uint64_t>(kLatency));
  expect_clean_finish(sparse);
}

TEST(RtlL2Angles, AssertionCatchesInputChangedWhileStalled) {
  const L2AnglesUnit u = unit();
  const tb::StalledChange r = tb::change_input_while_stalled<Vbm_l2_angles>(
      seed(91), [&](Vbm_l2_angles& io) { u.drive(io, Fragment{}); },
      [](Vbm_l2_angles& io) { io.light_phi_i ^= 1; });
  expect_stalled_change_caught(r);
}

}  // namespace
}  // namespace bm::rtl_test
