#pragma once
// The angular (spherical) form of Kugler (1998), Sung Kim, Lee and Park (2001)
// and Ikedo and Ohbuchi (2001): a tangent-space vector is held as a polar angle
// theta from +n and an azimuth phi from +t towards +b. The cosine between two
// directions follows from the angles alone,
//   cos(a, b) = cos th_a cos th_b + sin th_a sin th_b cos(ph_a - ph_b),
// so no vector is ever normalized: the length of a vector does not enter its
// angles.
#include "bm/golden/vec.hpp"

namespace bm::golden {

struct Angles {
  double theta = 0.0;  // [0, pi]
  double phi = 0.0;    // (-pi, pi]
};

// theta = atan2(sqrt(x^2 + y^2), z), phi = atan2(y, x). A zero vector maps to
// (0, 0), the direction of the normal, as atan2(0, 0) = 0.
Angles to_angles(Vec3 v);

// The unit vector with these angles.
Vec3 from_angles(Angles a);

double angular_cosine(Angles a, Angles b);

}  // namespace bm::golden
