// L1 with three shared rotators (bm_l1_rotate_shared) against
// bm::model::rotate_into_frame, bit for bit, on the vectors of
// l1_rotate_test.cpp (identity and axis-permuting frames, full-scale and
// saturating inputs, rounding ties, random frames and vectors), plus what the
// shared schedule adds: per-vertex flags assembled over its two cycles,
// back-to-back triangles with and without output back-pressure, one accept
// every second cycle under a continuous offer, the documented latency, and
// ready_o and valid_o cycle for cycle against the documented handshake.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <deque>
#include <random>
#include <sstream>
#include <vector>

#include "Vbm_l1_rotate_shared.h"
#include "bm/model/host_interface.hpp"
#include "bm/model/light_unit.hpp"
#include "bm/tb/clocked_model.hpp"
#include "bm/tb/stream_harness.hpp"
#include "rtl_test_support.hpp"

namespace bm::rtl_test {
namespace {

// bm_l1_rotate_shared's Latency and initiation interval (its header).
constexpr int kLatency = 3;
constexpr int kIi = 2;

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

std::ostream& operator<<(std::ostream& os, FxVec3 v) {
  return os << "(" << v.x << ", " << v.y << ", " << v.z << ")";
}

std::ostream& operator<<(std::ostream& os, const RotateOutput& o) {
  for (int k = 0; k < 3; ++k) {
    os << (k ? "; " : "") << "l'" << k << " " << o.l[k] << " h'" << k << " " << o.h[k]
       << (o.saturated[k] ? " sat" : "");
  }
  return os;
}

std::ostream& operator<<(std::ostream& os, const Triangle& t) {
  for (int k = 0; k < 3; ++k) {
    os << (k ? "; " : "") << "t " << t[k].frame.t << " b " << t[k].frame.b << " n " << t[k].frame.n
       << " l " << t[k].l << " h " << t[k].h;
  }
  return os;
}

struct L1SharedUnit {
  using Model = Vbm_l1_rotate_shared;
  using Input = Triangle;
  using Output = RotateOutput;
  int frame_bits;
  int vector_bits;
  int vertex_bits;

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

L1SharedUnit unit() {
  const model::Params& p = config().params;
  return {p.host.frame_bits, p.host.vector_bits, p.light_unit.vertex_bits};
}

RotateOutput reference(const Triangle& tri) {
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
int ties_of(const Triangle& tri) {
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

Coverage expect_bit_exact(const std::vector<Triangle>& inputs,
                          const tb::StreamResult<RotateOutput>& result) {
  Coverage cov;
  EXPECT_TRUE(result.errors.empty()) << join(result.errors);
  EXPECT_EQ(result.outputs.size(), inputs.size());
  if (result.outputs.size() != inputs.size()) return cov;
  Mismatches bad;
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const RotateOutput want = reference(inputs[i]);
    for (bool s : want.saturated) cov.saturated_vertices += s ? 1 : 0;
    cov.ties += ties_of(inputs[i]);
    if (!(want == result.outputs[i])) {
      std::ostringstream s;
      s << "triangle " << i << " [" << inputs[i] << "]: rtl [" << result.outputs[i] << "], model ["
        << want << "]";
      bad.add(s.str());
    }
  }
  EXPECT_EQ(bad.count(), 0) << bad.text();
  return cov;
}
std::int64_t one(int bits) { return std::int64_t{1} << (bits - 2); }
std::int64_t max_raw(int bits) { return (std::int64_t{1} << (bits - 1)) - 1; }
std::int64_t min_raw(int bits) { return -(std::int64_t{1} << (bits - 1)); }

// The 48 signed permutation matrices: the identity, every rotation by
// multiples of 90 degrees about the axes, and their mirror images (a host
// frame may be left-handed).
std::vector<FxFrame> axis_frames() {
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
std::vector<FxVec3> probe_vectors() {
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

std::vector<Triangle> directed_triangles() {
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
std::array<std::array<double, 3>, 3> random_rotation(std::mt19937_64& rng) {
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

std::int64_t quantize(double x, int bits) {
  const auto q = static_cast<std::int64_t>(std::llround(std::ldexp(x, bits - 2)));
  return std::clamp(q, min_raw(bits), max_raw(bits));
}

std::vector<Triangle> random_triangles(std::size_t n, std::uint32_t s) {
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

// Without back-pressure every triangle leaves kLatency cycles after its
// accept, and a continuous offer is accepted every kIi cycles: n triangles
// take kIi (n - 1) + kLatency cycles and the one on which the last leaves.
void expect_half_rate(const tb::StreamResult<RotateOutput>& result, std::size_t n) {
  for (std::uint64_t l : result.latencies) ASSERT_EQ(l, std::uint64_t{kLatency});
  EXPECT_EQ(result.cycles, kIi * (n - 1) + kLatency + 1);
}

// One cycle-by-cycle run of the unit, driven here rather than by
// tb::StreamHarness so that every cycle's ready_o and valid_o can be held to
// the handshake rule of the module header:
//   the unit advances on a cycle with ready_i | ~valid_o;
//   ready_o = (ready_i | ~valid_o) & ~busy, busy from the cycle after an
//   accept through the next cycle the unit advances (the h rotations);
//   valid_o rises at the end of the cycle after that one (h' narrowed), so
//   kLatency cycles after the accept when nothing stalls.
// The upstream keeps an offer (valid_i and data) until it is taken and
// drives another triangle's data while it offers nothing; the order tag in
// user_i is the triangle's index.
struct DirectRun {
  std::vector<RotateOutput> outputs;
  std::vector<std::uint64_t> accept_cycles;  // counted from the end of the reset
  std::vector<std::uint64_t> output_cycles;
  std::vector<std::string> errors;
};

DirectRun run_direct(const std::vector<Triangle>& inputs, double valid_probability,
                     double ready_probability, std::uint32_t s) {
  DirectRun run;
  const L1SharedUnit u = unit();
  tb::ClockedModel<Vbm_l1_rotate_shared> m(s);
  Vbm_l1_rotate_shared& io = m.io();
  io.valid_i = 0;
  io.ready_i = 0;
  io.user_i = 0;
  m.reset();
  const std::uint64_t start = m.cycle();
  std::mt19937_64 rng(s);
  std::bernoulli_distribution offer(valid_probability);
  std::bernoulli_distribution accept(ready_probability);
  std::uniform_int_distribution<std::size_t> any(0, inputs.size() - 1);
  const auto error = [&](const std::string& what) {
    if (run.errors.size() < 10)
      run.errors.push_back("cycle " + std::to_string(m.cycle()) + ": " + what);
  };
  // The documented rule's state: busy, the h' narrowing cycle, the output.
  bool busy = false, narrowing = false, valid = false;
  std::size_t next = 0;
  bool offering = false;
  const std::uint64_t limit = 20 * inputs.size() + 1000;
  while (run.outputs.size() < inputs.size() && m.cycle() - start < limit) {
    if (!offering && next < inputs.size() && offer(rng)) {
      offering = true;
      u.drive(io, inputs[next]);
      tb::put_port(io.user_i, static_cast<std::int64_t>(next & 0xffff), 16);
    } else if (!offering) {
      u.drive(io, inputs[any(rng)]);
      tb::put_port(io.user_i, static_cast<std::int64_t>(rng() & 0xffff), 16);
    }
    io.valid_i = offering ? 1 : 0;
    io.ready_i = accept(rng) ? 1 : 0;
    m.settle();

    const bool advance = io.ready_i || !valid;
    if (static_cast<bool>(io.valid_o) != valid) error("valid_o differs from the documented rule");
    if (static_cast<bool>(io.ready_o) != (advance && !busy)) {
      error("ready_o differs from the documented rule");
    }
    const bool in_fire = io.valid_i && io.ready_o;
    if (io.valid_o && io.ready_i) {
      const std::size_t i = run.outputs.size();
      if ((static_cast<std::size_t>(io.user_o) & 0xffff) != (i & 0xffff)) {
        error("output " + std::to_string(i) + " carries the wrong tag");
      }
      run.outputs.push_back(u.sample(io));
      run.output_cycles.push_back(m.cycle() - start);
    }
    if (in_fire) {
      run.accept_cycles.push_back(m.cycle() - start);
      ++next;
      offering = false;
    }
    if (advance) {
      valid = narrowing;
      narrowing = busy;
      busy = in_fire;
    }
    m.tick();
  }
  if (run.outputs.size() != inputs.size()) error("not every triangle came out");
  if (m.failed()) error("an RTL assertion failed (see the log above)");
  return run;
}

void expect_direct_bit_exact(const std::vector<Triangle>& inputs, const DirectRun& run) {
  EXPECT_TRUE(run.errors.empty()) << join(run.errors);
  ASSERT_EQ(run.outputs.size(), inputs.size());
  Mismatches bad;
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const RotateOutput want = reference(inputs[i]);
    if (!(want == run.outputs[i])) {
      std::ostringstream s;
      s << "triangle " << i << ": rtl [" << run.outputs[i] << "], model [" << want << "]";
      bad.add(s.str());
    }
  }
  EXPECT_EQ(bad.count(), 0) << bad.text();
}

TEST(RtlL1RotateShared, DirectedFramesExtremesAndTiesBitExact) {
  const std::vector<Triangle> inputs = directed_triangles();
  tb::StreamHarness<L1SharedUnit> h(unit(), stream_options(seed(141)));
  const auto result = h.run(inputs);
  const Coverage cov = expect_bit_exact(inputs, result);
  EXPECT_GT(cov.saturated_vertices, 0) << "no directed case saturates";
  EXPECT_GE(cov.ties, 100) << "too few rounding ties";
  expect_half_rate(result, inputs.size());
  const auto errors = h.finish();
  EXPECT_TRUE(errors.empty()) << join(errors);
}

TEST(RtlL1RotateShared, IdentityFramePassesTheVectorThrough) {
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
  tb::StreamHarness<L1SharedUnit> h(unit(), stream_options(seed(142)));
  const auto result = h.run(inputs);
  expect_bit_exact(inputs, result);
  ASSERT_EQ(result.outputs.size(), inputs.size());
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const FxVec3 v = inputs[i][0].l;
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

// The flag of vertex k covers l'_k (narrowed on the first cycle after the
// accept) and h'_k (on the second): a vertex saturating only in l, one only
// in h, one in both, one in neither, in every arrangement over the three
// vertices, back to back, so that a flag kept from the previous triangle or
// from the wrong cycle shows. Rows of length about 2 against vectors of
// length about 2 clamp at both ends of s2.(V - 2); l' = -2 exactly fits.
TEST(RtlL1RotateShared, SaturationFlagsPerVertexOverBothCycles) {
  const model::Params& p = config().params;
  const int fb = p.host.frame_bits;
  const int vb = p.host.vector_bits;
  const int vbits = p.light_unit.vertex_bits;
  const std::int64_t fhi = max_raw(fb);
  const std::int64_t vhi = max_raw(vb), vlo = min_raw(vb);
  const std::int64_t u = one(vb);
  const FxFrame long_rows{{fhi, 0, 0}, {0, fhi, 0}, {0, 0, fhi}};
  const FxFrame identity{{one(fb), 0, 0}, {0, one(fb), 0}, {0, 0, one(fb)}};
  // kind: 0 neither, 1 l only (clamps at the top), 2 h only (at the bottom),
  // 3 both (l at the bottom, h at the top).
  const auto vertex = [&](int kind) {
    switch (kind) {
      case 1:
        return VertexWord{long_rows, {vhi, 0, 0}, {u / 2, -u / 4, 0}};
      case 2:
        return VertexWord{long_rows, {0, u / 3, -u / 2}, {0, vlo, 0}};
      case 3:
        return VertexWord{long_rows, {0, 0, vlo}, {vhi, vhi, vhi}};
      default:
        return VertexWord{identity, {vlo, 0, u}, {0, vlo, -u}};
    }
  };
  std::vector<Triangle> inputs;
  std::vector<std::array<int, 3>> kinds;
  for (int code = 0; code < 64; ++code) {
    const std::array<int, 3> k{code & 3, (code >> 2) & 3, (code >> 4) & 3};
    kinds.push_back(k);
    inputs.push_back({vertex(k[0]), vertex(k[1]), vertex(k[2])});
  }
  // The same triangles once more in another order: saturating after clean
  // and clean after saturating.
  for (int code = 0; code < 64; ++code) {
    const int c = (code * 37 + 11) % 64;
    kinds.push_back(kinds[static_cast<std::size_t>(c)]);
    inputs.push_back(inputs[static_cast<std::size_t>(c)]);
  }
  // The vectors do what they are meant to: the model's flags and clamps.
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const RotateOutput want = reference(inputs[i]);
    for (std::size_t k = 0; k < 3; ++k) {
      const int kind = kinds[i][k];
      ASSERT_EQ(want.saturated[k], kind != 0) << i << " " << k;
      if (kind == 0) {
        EXPECT_EQ(want.l[k].x, min_raw(vbits)) << "-2 fits";
      } else if (kind == 1) {
        EXPECT_EQ(want.l[k].x, max_raw(vbits));
      } else if (kind == 2) {
        EXPECT_EQ(want.h[k].y, min_raw(vbits));
      } else {
        EXPECT_EQ(want.l[k].z, min_raw(vbits));
        EXPECT_EQ(want.h[k].x, max_raw(vbits));
      }
    }
  }
  for (const double ready : {1.0, 0.4}) {
    tb::StreamHarness<L1SharedUnit> h(unit(), stream_options(seed(143), 1.0, ready, true));
    const auto result = h.run(inputs);
    expect_bit_exact(inputs, result);
    if (ready == 1.0) expect_half_rate(result, inputs.size());
    const auto errors = h.finish();
    EXPECT_TRUE(errors.empty()) << join(errors);
  }
}

TEST(RtlL1RotateShared, RandomFramesAndVectorsBitExact) {
  const std::vector<Triangle> inputs = random_triangles(100000, seed(144));
  tb::StreamHarness<L1SharedUnit> h(unit(), stream_options(seed(145)));
  const auto result = h.run(inputs);
  const Coverage cov = expect_bit_exact(inputs, result);
  EXPECT_GT(cov.saturated_vertices, 0);
  expect_half_rate(result, inputs.size());
  const auto errors = h.finish();
  EXPECT_TRUE(errors.empty()) << join(errors);
}

TEST(RtlL1RotateShared, RandomStallsKeepEveryTriangleInOrder) {
  const std::vector<Triangle> inputs = random_triangles(20000, seed(146));
  tb::StreamHarness<L1SharedUnit> h(unit(), stream_options(seed(147), 0.6, 0.5, true));
  const auto result = h.run(inputs);
  expect_bit_exact(inputs, result);
  for (std::uint64_t l : result.latencies) ASSERT_GE(l, std::uint64_t{kLatency});
  const auto errors = h.finish();
  EXPECT_TRUE(errors.empty()) << join(errors);
}

// Triangles offered on every cycle the unit can take one, with the sink
// ready on every cycle, on few, and on most.
TEST(RtlL1RotateShared, BackToBackWithAndWithoutBackPressure) {
  const std::vector<Triangle> inputs = random_triangles(20000, seed(148));
  for (const double ready : {1.0, 0.2, 0.5, 0.9}) {
    tb::StreamHarness<L1SharedUnit> h(unit(), stream_options(seed(149), 1.0, ready, true));
    const auto result = h.run(inputs);
    expect_bit_exact(inputs, result);
    if (ready == 1.0) {
      expect_half_rate(result, inputs.size());
    } else {
      for (std::uint64_t l : result.latencies) ASSERT_GE(l, std::uint64_t{kLatency});
      // Half rate is the most: a sink ready on a fraction r of the cycles
      // takes about r per cycle.
      EXPECT_GE(result.cycles, kIi * inputs.size());
    }
    const auto errors = h.finish();
    EXPECT_TRUE(errors.empty()) << join(errors) << " (ready " << ready << ")";
  }
}

TEST(RtlL1RotateShared, AcceptsOneTriangleEveryTwoCyclesWithTheDocumentedLatency) {
  const std::vector<Triangle> inputs = random_triangles(2000, seed(150));
  const DirectRun run = run_direct(inputs, 1.0, 1.0, seed(151));
  expect_direct_bit_exact(inputs, run);
  ASSERT_EQ(run.accept_cycles.size(), inputs.size());
  ASSERT_EQ(run.output_cycles.size(), inputs.size());
  EXPECT_EQ(run.accept_cycles.front(), 0u) << "the first offer waits";
  for (std::size_t i = 1; i < inputs.size(); ++i) {
    ASSERT_EQ(run.accept_cycles[i] - run.accept_cycles[i - 1], std::uint64_t{kIi}) << i;
  }
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    ASSERT_EQ(run.output_cycles[i] - run.accept_cycles[i], std::uint64_t{kLatency}) << i;
  }
}

TEST(RtlL1RotateShared, ReadyAndValidFollowTheDocumentedHandshake) {
  const std::vector<Triangle> inputs = random_triangles(20000, seed(152));
  const std::array<std::array<double, 2>, 4> shapes{
      {{1.0, 0.5}, {0.5, 1.0}, {0.7, 0.3}, {0.9, 0.8}}};
  std::uint32_t s = seed(153);
  for (const auto& shape : shapes) {
    const DirectRun run = run_direct(inputs, shape[0], shape[1], s++);
    expect_direct_bit_exact(inputs, run);
  }
}

TEST(RtlL1RotateShared, AssertionCatchesInputChangedWhileStalled) {
  const L1SharedUnit u = unit();
  const tb::StalledChange r = tb::change_input_while_stalled<Vbm_l1_rotate_shared>(
      seed(154), [&](Vbm_l1_rotate_shared& io) { u.drive(io, Triangle{}); },
      [&](Vbm_l1_rotate_shared& io) { tb::put_field(io.half_i, 8, u.vector_bits, 1); });
  ASSERT_TRUE(r.stalled);
  EXPECT_TRUE(r.quiet_while_held);
  EXPECT_TRUE(r.caught);
}

}  // namespace
}  // namespace bm::rtl_test
