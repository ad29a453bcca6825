#pragma once
// What the L1 rotation units (bm_l1_rotate and bm_l1_rotate_shared: the
// same ports, bit-exact alike, other schedules) are tested with: the port
// packing, the C++ reference (bm::model::rotate_into_frame), the vector
// generators (identity and axis-permuting frames, full-scale and saturating
// inputs, rounding ties, random frames and vectors), the bit-exact check and
// the tests both units pass, written once over the unit's verilated class,
// latency and initiation interval. l1_rotate_test.cpp and
// l1_rotate_shared_test.cpp give each test its name and seeds.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <ostream>
#include <random>
#include <sstream>
#include <vector>

#include "bm/model/host_interface.hpp"
#include "bm/model/light_unit.hpp"
#include "bm/tb/stream_harness.hpp"
#include "rtl_test_support.hpp"

namespace bm::rtl_test {

using model::FxFrame;
using model::FxVec3;
using model::VertexWord;

template <class Port>
void put_vector(Port& port, int vertex, int bits, FxVec3 v) {
  tb::put_field(port, 3 * vertex, bits, v.x);
  tb::put_field(port, 3 * vertex + 1, bits, v.y);
  tb::put_field(port, 3 * vertex + 2, bits, v.z);
}

template <class Port>
FxVec3 vector_field(const Port& port, int vertex, int bits) {
  return {tb::signed_field(port, 3 * vertex, bits), tb::signed_field(port, 3 * vertex + 1, bits),
          tb::signed_field(port, 3 * vertex + 2, bits)};
}

using Triangle = std::array<VertexWord, 3>;

struct RotateOutput {
  std::array<FxVec3, 3> l{};
  std::array<FxVec3, 3> h{};
  std::array<bool, 3> saturated{};

  bool operator==(const RotateOutput& o) const {
    return l == o.l && h == o.h && saturated == o.saturated;
  }
};

inline std::ostream& operator<<(std::ostream& os, const RotateOutput& o) {
  for (int k = 0; k < 3; ++k) {
    os << (k ? "; " : "") << "l'" << k << " " << o.l[k] << " h'" << k << " " << o.h[k]
       << (o.saturated[k] ? " sat" : "");
  }
  return os;
}

inline std::ostream& operator<<(std::ostream& os, const Triangle& t) {
  for (int k = 0; k < 3; ++k) {
    os << (k ? "; " : "") << "t " << t[k].frame.t << " b " << t[k].frame.b << " n " << t[k].frame.n
       << " l " << t[k].l << " h " << t[k].h;
  }
  return os;
}

// The harness's view of an L1 unit: Latency and Interval are the module's
// (its header): a triangle leaves Latency cycles after its accept, and the
// unit takes one every Interval cycles at the most.
template <class Verilated, int Latency, int Interval>
struct L1RotateUnit {
  using Model = Verilated;
  using Input = Triangle;
  using Output = RotateOutput;
  static constexpr int kLatency = Latency;
  static constexpr int kInterval = Interval;
  int frame_bits;
  int vector_bits;
  int vertex_bits;

  static L1RotateUnit from_config() {
    const model::Params& p = config().params;
    return {p.host.frame_bits, p.host.vector_bits, p.light_unit.vertex_bits};
  }

  void drive(Model& m, const Input& tri) const {
    for (int k = 0; k < 3; ++k) {
      put_vector(m.tangent_i, k, frame_bits, tri[k].frame.t);
      put_vector(m.bitangent_i, k, frame_bits, tri[k].frame.b);
      put_vector(m.normal_i, k, frame_bits, tri[k].frame.n);
      put_vector(m.light_i, k, vector_bits, tri[k].l);
      put_vector(m.half_i, k, vector_bits, tri[k].h);
    }
  }
  Output sample(const Model& m) const {
    Output o;
    for (int k = 0; k < 3; ++k) {
      o.l[k] = vector_field(m.light_o, k, vertex_bits);
      o.h[k] = vector_field(m.half_o, k, vertex_bits);
      o.saturated[k] = ((m.saturated_o >> k) & 1) != 0;
    }
    return o;
  }
  int latency() const { return kLatency; }
};

inline RotateOutput reference(const Triangle& tri) {
  const model::Params& p = config().params;
  RotateOutput o;
  for (int k = 0; k < 3; ++k) {
    bool sat = false;
    o.l[k] = model::rotate_into_frame(tri[k].frame, tri[k].l, p, &sat);
    o.h[k] = model::rotate_into_frame(tri[k].frame, tri[k].h, p, &sat);
    o.saturated[k] = sat;
  }
  return o;
}

struct Coverage {
  int saturated_vertices = 0;
  int ties = 0;  // exact p_r halfway between two results of the narrowing
};

// Counts the rows of a triangle whose exact dot product is a rounding tie.
inline int ties_of(const Triangle& tri) {
  const model::Params& p = config().params;
  const int shift =
      (p.host.frame_bits - 2) + (p.host.vector_bits - 2) - (p.light_unit.vertex_bits - 2);
  if (shift <= 0) return 0;
  const std::int64_t mask = (std::int64_t{1} << shift) - 1;
  const std::int64_t half = std::int64_t{1} << (shift - 1);
  int n = 0;
  for (const VertexWord& v : tri) {
    for (const FxVec3& row : {v.frame.t, v.frame.b, v.frame.n}) {
      for (const FxVec3& x : {v.l, v.h}) {
        n += ((row.x * x.x + row.y * x.y + row.z * x.z) & mask) == half ? 1 : 0;
      }
    }
  }
  return n;
}

// Checks every triangle against the reference and counts what the inputs
// covered.
inline Coverage expect_bit_exact(const std::vector<Triangle>& inputs,
                                 const tb::StreamResult<RotateOutput>& result) {
  Coverage cov;
  const auto counted_reference = [&](const Triangle& t) {
    const RotateOutput want = reference(t);
    for (bool s : want.saturated) cov.saturated_vertices += s ? 1 : 0;
    cov.ties += ties_of(t);
    return want;
  };
  expect_each_output(inputs, result, counted_reference,
                     [&](std::size_t i, const RotateOutput& want) {
                       std::ostringstream s;
                       s << "triangle " << i << " [" << inputs[i] << "]: rtl [" << result.outputs[i]
                         << "], model [" << want << "]";
                       return s.str();
                     });
  return cov;
}

inline std::int64_t one(int bits) { return std::int64_t{1} << (bits - 2); }
inline std::int64_t max_raw(int bits) { return (std::int64_t{1} << (bits - 1)) - 1; }
inline std::int64_t min_raw(int bits) { return -(std::int64_t{1} << (bits - 1)); }

// The 48 signed permutation matrices: the identity, every rotation by
// multiples of 90 degrees about the axes, and their mirror images (a host
// frame may be left-handed).
inline std::vector<FxFrame> axis_frames() {
  const std::int64_t u = one(config().params.host.frame_bits);
  const std::array<std::array<int, 3>, 6> perms{
      {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};
  std::vector<FxFrame> frames;
  for (const auto& perm : perms) {
    for (int signs = 0; signs < 8; ++signs) {
      std::array<FxVec3, 3> rows{};
      for (int r = 0; r < 3; ++r) {
        const std::int64_t s = ((signs >> r) & 1) ? -u : u;
        rows[static_cast<std::size_t>(r)] = {perm[static_cast<std::size_t>(r)] == 0 ? s : 0,
                                             perm[static_cast<std::size_t>(r)] == 1 ? s : 0,
                                             perm[static_cast<std::size_t>(r)] == 2 ? s : 0};
      }
      frames.push_back({rows[0], rows[1], rows[2]});
    }
  }
  return frames;
}

// Vectors for the axis frames: unit axes, the extremes of the format (with
// 90-degree rotations these only move and negate components, and -min
// saturates), small and odd values.
inline std::vector<FxVec3> probe_vectors() {
  const int vb = config().params.host.vector_bits;
  const std::int64_t u = one(vb);
  const std::int64_t lo = min_raw(vb);
  const std::int64_t hi = max_raw(vb);
  return {{u, 0, 0},    {0, u, 0},
          {0, 0, u},    {-u, 0, 0},
          {lo, 0, 0},   {hi, lo, 1},
          {lo, lo, lo}, {hi, hi, hi},
          {1, -1, 3},   {u / 2 + 1, -u / 3, 7},
          {0, 0, 0},    {u - 1, 1 - u, u + 1}};
}

inline std::vector<Triangle> directed_triangles() {
  const model::Params& p = config().params;
  const int fb = p.host.frame_bits;
  const int vb = p.host.vector_bits;
  const std::vector<FxFrame> frames = axis_frames();
  const std::vector<FxVec3> probes = probe_vectors();
  std::vector<Triangle> out;
  // Identity and 90-degree frames: every frame at vertex 0 with every probe
  // as l and its successor as h; the other vertices keep other frames, so
  // the per-vertex flags are told apart.
  for (std::size_t f = 0; f < frames.size(); ++f) {
    for (std::size_t v = 0; v < probes.size(); ++v) {
      Triangle t;
      for (std::size_t k = 0; k < 3; ++k) {
        t[k].frame = frames[(f + 7 * k) % frames.size()];
        t[k].l = probes[(v + 5 * k) % probes.size()];
        t[k].h = probes[(v + 5 * k + 1) % probes.size()];
      }
      out.push_back(t);
    }
  }
  // Full scale: every frame entry and vector component at the format's
  // minimum or maximum; (-2)(-2) summed three times is the largest p_r.
  const std::int64_t flo = min_raw(fb), fhi = max_raw(fb);
  const std::int64_t vlo = min_raw(vb), vhi = max_raw(vb);
  for (int pattern = 0; pattern < 16; ++pattern) {
    const std::int64_t fa = (pattern & 1) ? fhi : flo;
    const std::int64_t fc = (pattern & 2) ? fhi : flo;
    const std::int64_t va = (pattern & 4) ? vhi : vlo;
    const std::int64_t vc = (pattern & 8) ? vhi : vlo;
    Triangle t;
    t[0] = {{{fa, fa, fa}, {fc, fc, fc}, {fa, fc, fa}}, {va, va, va}, {vc, vc, vc}};
    t[1] = {{{fa, 0, 0}, {0, fc, 0}, {0, 0, fa}}, {va, vc, va}, {vc, va, vc}};
    t[2] = {{{0, 0, 0}, {fa, fa, 0}, {0, 0, 0}}, {va, 0, vc}, {0, 0, 0}};
    out.push_back(t);
  }
  // Non-unit inputs that saturate: a unit frame with a vector of length about
  // 2 (|l'| = |l| > 2 - 2^-(V-2) saturates), and a frame with rows of length
  // 2 against a unit vector.
  {
    const std::int64_t u = one(vb);
    const std::int64_t uf = one(fb);
    Triangle t;
    t[0] = {frames[0], {vhi, vhi, 0}, {vhi / 2, vhi / 2, vhi / 2}};
    t[1] = {{{fhi, fhi, 0}, {0, fhi, fhi}, {fhi, 0, fhi}}, {u, 0, 0}, {0, u, 0}};
    t[2] = {{{uf, 0, 0}, {0, uf, 0}, {0, 0, uf}}, {u / 2, u / 2, u / 2}, {-u, 0, 0}};
    out.push_back(t);
  }
  // Rounding ties: p_r = 2^(s-1) b with b odd, s the narrowing shift, is an
  // exact half; adding +-1 (a second product of 1 LSB by +-1 LSB) gives the
  // values just above and below it.
  const int shift = (fb - 2) + (vb - 2) - (p.light_unit.vertex_bits - 2);
  if (shift > 0) {
    const int frame_power = std::min(shift - 1, fb - 2);
    const std::int64_t a = std::int64_t{1} << frame_power;
    const std::int64_t scale = std::int64_t{1} << (shift - 1 - frame_power);
    for (std::int64_t b = -9; b <= 9; b += 2) {
      for (std::int64_t nudge : {-1, 0, 1}) {
        const std::int64_t vx = b * scale;
        if (vx < vlo || vx > vhi) continue;
        Triangle t;
        for (std::size_t k = 0; k < 3; ++k) {
          // Rows t: a x + y, b: -a x, n: a x - y, so l'.t, l'.b and l'.n are
          // the tie nudged, the negated tie, and the tie nudged the other way.
          t[k].frame = {{a, 1, 0}, {-a, 0, 0}, {a, -1, 0}};
          t[k].l = {vx, nudge, 0};
          t[k].h = {vx + static_cast<std::int64_t>(k) * 2 * scale, -nudge, 1};
        }
        out.push_back(t);
      }
    }
  }
  return out;
}

// A random rotation (a uniformly random unit quaternion) as the rows of M.
inline std::array<std::array<double, 3>, 3> random_rotation(std::mt19937_64& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  double q[4];
  double n = 0;
  for (double& c : q) {
    c = g(rng);
    n += c * c;
  }
  n = std::sqrt(n);
  const double w = q[0] / n, x = q[1] / n, y = q[2] / n, z = q[3] / n;
  return {{{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
           {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
           {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}}};
}

inline std::int64_t quantize(double x, int bits) {
  const auto q = static_cast<std::int64_t>(std::llround(std::ldexp(x, bits - 2)));
  return std::clamp(q, min_raw(bits), max_raw(bits));
}

inline std::vector<Triangle> random_triangles(std::size_t n, std::uint32_t s) {
  const model::Params& p = config().params;
  const int fb = p.host.frame_bits;
  const int vb = p.host.vector_bits;
  std::mt19937_64 rng(s);
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> stretch(1.0, 2.2);
  std::uniform_int_distribution<std::int64_t> any_frame(min_raw(fb), max_raw(fb));
  std::uniform_int_distribution<std::int64_t> any_vector(min_raw(vb), max_raw(vb));
  std::uniform_int_distribution<std::int64_t> tiny(-4, 4);
  std::uniform_int_distribution<int> kind(0, 9);
  const auto unit_vector = [&](double length) {
    double v[3] = {g(rng), g(rng), g(rng)};
    const double norm = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    return FxVec3{quantize(v[0] / norm * length, vb), quantize(v[1] / norm * length, vb),
                  quantize(v[2] / norm * length, vb)};
  };
  std::vector<Triangle> out;
  out.reserve(n);
  while (out.size() < n) {
    Triangle t;
    for (VertexWord& v : t) {
      const int k = kind(rng);
      if (k <= 5) {
        // What the host sends: an orthonormal frame and unit vectors.
        const auto r = random_rotation(rng);
        v.frame = {{quantize(r[0][0], fb), quantize(r[0][1], fb), quantize(r[0][2], fb)},
                   {quantize(r[1][0], fb), quantize(r[1][1], fb), quantize(r[1][2], fb)},
                   {quantize(r[2][0], fb), quantize(r[2][1], fb), quantize(r[2][2], fb)}};
        v.l = unit_vector(1.0);
        v.h = unit_vector(k == 5 ? stretch(rng) : 1.0);  // kind 5: too long, may saturate
      } else if (k <= 7) {
        // Any raw words: most saturate.
        for (FxVec3* row : {&v.frame.t, &v.frame.b, &v.frame.n}) {
          *row = {any_frame(rng), any_frame(rng), any_frame(rng)};
        }
        v.l = {any_vector(rng), any_vector(rng), any_vector(rng)};
        v.h = {any_vector(rng), any_vector(rng), any_vector(rng)};
      } else {
        // Near zero: the rounding of tiny sums, both signs.
        for (FxVec3* row : {&v.frame.t, &v.frame.b, &v.frame.n}) {
          *row = {any_frame(rng), tiny(rng), tiny(rng)};
        }
        v.l = {tiny(rng), any_vector(rng), tiny(rng)};
        v.h = {tiny(rng), tiny(rng), tiny(rng)};
      }
    }
    out.push_back(t);
  }
  return out;
}

// The tests both units pass; Unit is an L1RotateUnit, the seeds are the
// calling test's.

template <class Unit>
void directed_frames_extremes_and_ties_bit_exact(std::uint32_t harness_seed) {
  const std::vector<Triangle> inputs = directed_triangles();
  tb::StreamHarness<Unit> h(Unit::from_config(), stream_options(harness_seed));
  const auto result = h.run(inputs);
  const Coverage cov = expect_bit_exact(inputs, result);
  EXPECT_GT(cov.saturated_vertices, 0) << "no directed case saturates";
  EXPECT_GE(cov.ties, 100) << "too few rounding ties";
  expect_steady_rate(result, inputs.size(), Unit::kLatency, Unit::kInterval);
  expect_clean_finish(h);
}

// With M = I, l' is l re-expressed with V - 2 fraction bits: check the
// model and the RTL against that directly, not only against each other.
template <class Unit>
void identity_frame_passes_the_vector_through(std::uint32_t harness_seed) {
  const model::Params& p = config().params;
  const int vb = p.host.vector_bits;
  const int v_frac = p.light_unit.vertex_bits - 2;
  const std::int64_t u = one(p.host.frame_bits);
  const FxFrame identity{{u, 0, 0}, {0, u, 0}, {0, 0, u}};
  std::vector<Triangle> inputs;
  const std::int64_t lu = one(vb);
  for (const FxVec3& v : {FxVec3{lu, 0, 0}, FxVec3{0, -lu, 0}, FxVec3{lu / 2, lu / 4, -lu / 8}}) {
    Triangle t;
    for (VertexWord& w : t) w = {identity, v, v};
    inputs.push_back(t);
  }
  tb::StreamHarness<Unit> h(Unit::from_config(), stream_options(harness_seed));
  const auto result = h.run(inputs);
  expect_bit_exact(inputs, result);
  ASSERT_EQ(result.outputs.size(), inputs.size());
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const FxVec3 v = inputs[i][0].l;
    // Halves, quarters and eighths of one: exact in either direction.
    const auto realign = [&](std::int64_t c) {
      return v_frac >= vb - 2 ? c * (std::int64_t{1} << (v_frac - (vb - 2)))
                              : c / (std::int64_t{1} << ((vb - 2) - v_frac));
    };
    const FxVec3 want{realign(v.x), realign(v.y), realign(v.z)};
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(result.outputs[i].l[k], want) << i;
      EXPECT_EQ(result.outputs[i].h[k], want) << i;
    }
  }
}

template <class Unit>
void random_frames_and_vectors_bit_exact(std::uint32_t input_seed, std::uint32_t harness_seed) {
  const std::vector<Triangle> inputs = random_triangles(100000, input_seed);
  tb::StreamHarness<Unit> h(Unit::from_config(), stream_options(harness_seed));
  const auto result = h.run(inputs);
  const Coverage cov = expect_bit_exact(inputs, result);
  EXPECT_GT(cov.saturated_vertices, 0);
  expect_steady_rate(result, inputs.size(), Unit::kLatency, Unit::kInterval);
  expect_clean_finish(h);
}

template <class Unit>
void random_stalls_keep_every_triangle_in_order(std::uint32_t input_seed,
                                                std::uint32_t harness_seed) {
  const std::vector<Triangle> inputs = random_triangles(20000, input_seed);
  tb::StreamHarness<Unit> h(Unit::from_config(), stream_options(harness_seed, 0.6, 0.5, true));
  const auto result = h.run(inputs);
  expect_bit_exact(inputs, result);
  expect_latency_at_least(result, Unit::kLatency);
  expect_clean_finish(h);
}

template <class Unit>
void assertion_catches_input_changed_while_stalled(std::uint32_t s) {
  using Model = typename Unit::Model;
  const Unit u = Unit::from_config();
  const tb::StalledChange r = tb::change_input_while_stalled<Model>(
      s, [&](Model& io) { u.drive(io, Triangle{}); },
      [&](Model& io) { tb::put_field(io.half_i, 8, u.vector_bits, 1); });
  expect_stalled_change_caught(r);
}

}  // namespace bm::rtl_test
