#pragma once
// Perturbed normals, two ways.
//
// Blinn (1978), eq. 1: n' = n + (F_u (n x P_v) - F_v (n x P_u)) / |n|, with
// n = P_u x P_v and F the gradient of the displacement per unit parameter.
// The tangent-space form, eq. 2: n' = normalize(-F_u, -F_v, 1) in (t, b, n),
// with F per texel.
//
// Eq. 1 reduces to eq. 2 when P_u and P_v are orthonormal: then n = t x b is
// unit, n x P_v = -t and n x P_u = b, so n' = n - F_u t - F_v b, which is
// (-F_u, -F_v, 1) in the frame. More generally on the plane, where P_u and
// P_v are orthogonal with lengths W*l and H*l (l the texel size), the factors
// cancel after normalization. That is why every method agrees on `flat`.
#include "bm/golden/gradient.hpp"
#include "bm/golden/vec.hpp"

namespace bm::golden {

// Eq. 1, unnormalized as Blinn writes it. fu, fv per unit of u and v.
Vec3 blinn_normal(Vec3 pu, Vec3 pv, double fu, double fv);

// Eq. 2, unit length. fu, fv per texel.
Vec3 tangent_space_normal(Gradient g);

// The per-parameter gradient of a displacement of bump_scale * h * texel_size
// world units, from the per-texel gradient: one texel is 1/W of u, so
// F_u(param) = F_u(texel) * W * texel_size.
Gradient parameter_gradient(Gradient per_texel, int map_width, int map_height, double texel_size);

}  // namespace bm::golden
