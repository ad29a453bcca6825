#pragma once
// Raw fixed-point vectors and angle pairs. The format of the components is
// the stage's (see DATAPATH.md); the struct carries only the integers.
#include <cstdint>

namespace bm::model {

struct FxVec3 {
  std::int64_t x = 0;
  std::int64_t y = 0;
  std::int64_t z = 0;
};

// Rows of the rotation matrix M: t, b, n.
struct FxFrame {
  FxVec3 t;
  FxVec3 b;
  FxVec3 n;
};

// Binary angles of angular_unit.angle_bits: theta in [0, 2^(bits-1)] (0 to pi),
// phi signed (-pi to pi).
struct FxAngles {
  std::int64_t theta = 0;
  std::int64_t phi = 0;
};

inline bool operator==(FxVec3 a, FxVec3 b) { return a.x == b.x && a.y == b.y && a.z == b.z; }
inline bool operator==(FxAngles a, FxAngles b) { return a.theta == b.theta && a.phi == b.phi; }

}  // namespace bm::model
