// The datapath composed per fragment (pipeline.hpp): a1_fragments, A1 on a
// batch with the CORDICs side by side, against a1_fragment on each fragment,
// in the vector domain (with CORDIC operands that fit 32-bit lanes and with
// wider ones) and in the angle domain, for batches of 1 to 11 fragments.
#include "bm/model/pipeline.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

#include "bm/model/cordic.hpp"

namespace bm::model {
namespace {

std::vector<LightVectors> random_vectors(const Params& p, std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const std::int64_t hi = (std::int64_t{1} << (p.light_unit.interp_bits - 1)) - 1;
  std::uniform_int_distribution<std::int64_t> c(-hi - 1, hi);
  const std::int64_t half = std::int64_t{1} << (p.angular_unit.angle_bits - 1);
  std::uniform_int_distribution<std::int64_t> angle(-half, half - 1);
  std::vector<LightVectors> v(n);
  for (LightVectors& x : v) {
    x.l = {c(rng), c(rng), c(rng)};
    x.h = {c(rng), c(rng), c(rng)};
    x.l_interpolated = {c(rng), c(rng), c(rng)};
    x.l_angles = {angle(rng) & (half - 1), angle(rng)};
    x.h_angles = {angle(rng) & (half - 1), angle(rng)};
  }
  v[0] = {};  // zero vectors
  return v;
}

void expect_a1_fragments_agree(const Params& p) {
  const Tables t = make_tables(p, 32.0);
  const std::vector<LightVectors> v = random_vectors(p, 2000, 5);
  std::vector<LightAngles> got(v.size());
  std::vector<const LightVectors*> in;
  std::vector<LightAngles*> out;
  for (std::size_t k = 0; k < v.size(); ++k) {
    in.push_back(&v[k]);
    out.push_back(&got[k]);
  }
  std::size_t first = 0;
  for (std::size_t n = 1; first < v.size(); n = n % (kVectorGroup + 3) + 1) {
    const std::size_t count = std::min(n, v.size() - first);
    a1_fragments(in.data() + first, count, p, t, out.data() + first);
    first += count;
  }
  for (std::size_t k = 0; k < v.size(); ++k) {
    const LightAngles want = a1_fragment(v[k], p, t);
    ASSERT_EQ(got[k].l, want.l) << k;
    ASSERT_EQ(got[k].h, want.h) << k;
    ASSERT_EQ(got[k].l_vector, want.l_vector) << k;
  }
}

TEST(A1Fragments, EqualsA1FragmentInTheVectorDomain) {
  Params p;
  validate(p);
  expect_a1_fragments_agree(p);
}

TEST(A1Fragments, EqualsA1FragmentWithWideCordicOperands) {
  // 30 CORDIC fraction bits: the operands no longer fit 32-bit lanes.
  Params p;
  p.angular_unit.cordic_frac_bits = 30;
  p.angular_unit.cordic_iterations = 20;
  validate(p);
  expect_a1_fragments_agree(p);
}

TEST(A1Fragments, EqualsA1FragmentInTheAngleDomain) {
  Params p;
  p.light_unit.domain = Domain::kAngle;
  validate(p);
  expect_a1_fragments_agree(p);
}

}  // namespace
}  // namespace bm::model
