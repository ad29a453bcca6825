#pragma once
// The pipe's programmable state and its register map. The host writes the
// material registers and the specular power table through the configuration
// port, per draw, in the command stream ahead of the draw's triangles: a
// sequence of writes closed by COMMIT, after which the draw's fragments
// follow. The other tables (cosine, CORDIC arctangent and gain, 1/sqrt) are
// fixed-function ROMs: they hold mathematical constants no driver changes,
// the cosine table has six copies that a write port would have to reach, and
// the constant-address CORDIC tables fold into logic.
//
// This file is the one source of the register map: the RTL's decoder takes
// these addresses as parameters (bm_pkg, generated), and rtl/REGISTERS.md is
// generated from register_map().
#include <cstdint>
#include <string>
#include <vector>

#include "bm/model/angular_unit.hpp"
#include "bm/model/params.hpp"

namespace bm::model {

inline constexpr std::uint32_t kRegAmbient = 0x0000;     // u1.Q ambient weight
inline constexpr std::uint32_t kRegSpecular = 0x0001;    // u1.Q specular weight
inline constexpr std::uint32_t kRegCommit = 0x0002;      // the draw's state is complete
inline constexpr std::uint32_t kSpecTableBase = 0x1000;  // + k: power table entry k
inline constexpr int kConfigAddrBits = 16;
// A3 reads the material on its accept and the power table this many cycles
// later (its third stage): the last read of a draw's state (TIMING.md
// section 10).
inline constexpr int kStateReadOffset = 2;

// One beat of the configuration port: a register write, or up to
// table_write_rate consecutive power-table entries from address
// kSpecTableBase + k (entry j of the beat in bits [j Es, (j + 1) Es)).
struct StateWrite {
  std::uint32_t addr = 0;
  std::uint64_t data = 0;
  bool operator==(const StateWrite& o) const { return addr == o.addr && data == o.data; }
};

// What the pipe's shading reads: the material and the power table.
struct PipeState {
  ShadeCoefficients coefficients;
  std::vector<std::int64_t> spec;  // 2^spec_addr_bits + 1 entries, u1.(Es - 1)
};

// The writes that load `state`: AMBIENT, SPECULAR, the table in beats of
// table_write_rate entries, COMMIT.
std::vector<StateWrite> state_writes(const PipeState& state, const Params& p);

// Applies one write to `state` (sized for p), as the RTL does; true for
// COMMIT. Throws ParamError naming the register for what the RTL flags: an
// unmapped address, a table index out of range, a value wider than its
// register.
bool apply_state_write(PipeState& state, const StateWrite& w, const Params& p);

// The state a sequence of writes leaves, starting from `state`; throws as
// apply_state_write, and ParamError when the writes do not end with COMMIT.
PipeState applied(PipeState state, const std::vector<StateWrite>& writes, const Params& p);

// The register map for the documentation (rtl/REGISTERS.md) and the RTL's
// decoder: one entry per register or register array.
struct RegisterInfo {
  std::string name;
  std::uint32_t addr = 0;
  std::uint32_t count = 1;  // entries of an array
  int width = 0;            // bits of one entry
  std::string description;
};
std::vector<RegisterInfo> register_map(const Params& p);
std::string register_map_markdown(const Params& p);

}  // namespace bm::model
