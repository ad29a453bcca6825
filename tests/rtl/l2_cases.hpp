#pragma once
// What both L2 units (bm_l2_interpolate on L1's vectors, bm_l2_angles on
// A1's angles) are tested with: the fragment they take, its three weights as
// the model forms them, and the random weights of the fragments.
#include <algorithm>
#include <array>
#include <cstdint>
#include <ostream>
#include <random>

#include "bm/model/light_unit.hpp"
#include "rtl_test_support.hpp"

namespace bm::rtl_test {

// l'_k and h'_k at the three vertices (Vertex: FxVec3 s2.(V - 2) from L1, or
// FxAngles from A1: theta unsigned, phi signed), and the weights w1, w2 (u1.W).
template <class Vertex>
struct L2Fragment {
  std::array<Vertex, 3> l{};
  std::array<Vertex, 3> h{};
  std::int64_t w1 = 0;
  std::int64_t w2 = 0;
};

template <class Vertex>
std::ostream& operator<<(std::ostream& os, const L2Fragment<Vertex>& f) {
  os << "w1 " << f.w1 << " w2 " << f.w2;
  for (int k = 0; k < 3; ++k) os << "; l'" << k << " " << f.l[k] << " h'" << k << " " << f.h[k];
  return os;
}

// (w0, w1, w2), w0 = max(0, 1 - w1 - w2) as the model clamps it.
template <class Vertex>
std::array<std::int64_t, 3> weights_of(const L2Fragment<Vertex>& f) {
  return {model::first_weight(f.w1, f.w2, config().params), f.w1, f.w2};
}

// Random weights for fragment f, u1.W with W = frac_bits: mostly a point of
// the triangle, sometimes just outside it, sometimes anything.
template <class Vertex>
void random_weights(std::mt19937_64& rng, int frac_bits, L2Fragment<Vertex>& f) {
  const std::int64_t one = std::int64_t{1} << frac_bits;
  const std::int64_t wmax = 2 * one - 1;
  std::uniform_int_distribution<std::int64_t> any_weight(0, wmax);
  std::uniform_int_distribution<std::int64_t> unit_weight(0, one);
  std::uniform_int_distribution<std::int64_t> tiny(-3, 3);
  const int wk = std::uniform_int_distribution<int>(0, 9)(rng);
  if (wk <= 5) {
    // A point of the triangle: w1 + w2 <= 1.
    f.w1 = unit_weight(rng);
    f.w2 = std::uniform_int_distribution<std::int64_t>(0, one - f.w1)(rng);
  } else if (wk <= 7) {
    // Perspective division rounded outside: the sum a few LSB above one.
    f.w1 = unit_weight(rng);
    f.w2 = std::clamp<std::int64_t>(one - f.w1 + tiny(rng), 0, wmax);
  } else {
    f.w1 = any_weight(rng);
    f.w2 = any_weight(rng);
  }
}

}  // namespace bm::rtl_test
