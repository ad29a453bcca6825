#pragma once
// Every tolerance the golden layer and its tests rely on, in one place.

namespace bm::golden::tol {

// Identities that hold exactly in real arithmetic and differ only by double
// rounding over a few operations (orthonormality, round trips, method agreement).
inline constexpr double kIdentity = 1e-12;
// Method agreement across a whole image (a few hundred operations per pixel).
inline constexpr double kMethodAgreement = 1e-9;
// Below this length a vector is treated as zero (a light direction, a tangent).
inline constexpr double kZeroLength = 1e-12;
// Below this area a triangle (in positions or in UVs) is degenerate.
inline constexpr double kZeroArea = 1e-14;

}  // namespace bm::golden::tol
