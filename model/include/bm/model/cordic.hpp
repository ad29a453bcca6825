#pragma once
// A1: conversion of a tangent-space vector to angles with two vectoring-mode
// CORDICs, shifts and adds only. The first takes (x, y) to the +x axis and
// yields phi and K |(x, y)|; the second takes (K z, K |(x, y)|) and yields
// theta. Scaling z by the CORDIC gain K keeps both operands of the second
// CORDIC equally scaled, so no vector is ever normalized.
#include <array>
#include <cstddef>
#include <cstdint>

#include "bm/model/fx_vec.hpp"
#include "bm/model/params.hpp"
#include "bm/model/tables.hpp"

namespace bm::model {

struct CordicResult {
  std::int64_t angle = 0;      // accumulated rotation, binary angle with guard bits
  std::int64_t magnitude = 0;  // final x: K |(x, y)|
};

// Vectoring iterations i = 0 .. iterations-1: if y >= 0 then
// (x, y) <- (x + (y >> i), y - (x >> i)) and angle += atan[i]; otherwise the
// opposite signs. `>>` is the arithmetic (flooring) shift. Requires x >= 0.
CordicResult cordic_vectoring(std::int64_t x, std::int64_t y, const Tables& t, int iterations);

// The angles of v (components with in_frac fraction bits). The zero vector,
// and the zero (x, y) part for phi, map to angle 0, as atan2(0, 0) does.
FxAngles vector_to_angles(FxVec3 v, int in_frac, const Params& p, const Tables& t);

// vector_to_angles of a and of b, bit for bit, computed side by side (A1's
// l' and h'): twice as fast as two calls, whose CORDICs are chains of
// dependent steps.
std::array<FxAngles, 2> vector_pair_to_angles(FxVec3 a, FxVec3 b, int in_frac, const Params& p,
                                              const Tables& t);

// vector_to_angles of *v[0], ..., *v[n-1] into *out[0], ..., *out[n-1], bit
// for bit, kVectorGroup at a time side by side in 32-bit SIMD lanes where
// every CORDIC value fits them (else in 64-bit lanes): A1 on a batch of
// fragments, wherever each fragment keeps its vectors.
constexpr std::size_t kVectorGroup = 8;
void vectors_to_angles(const FxVec3* const* v, std::size_t n, int in_frac, const Params& p,
                       const Tables& t, FxAngles* const* out);

}  // namespace bm::model
