// The configuration port's writes (bm::model::pipe_state): what a draw's
// state change is made of, the round trip through the register map, and the
// bad writes the RTL flags and the model refuses, each naming the register.
#include "bm/model/pipe_state.hpp"

#include <gtest/gtest.h>

#include "bm/model/tables.hpp"

namespace bm::model {
namespace {

PipeState state_for(const Params& p, double shininess, std::int64_t ambient, std::int64_t weight) {
  return {{ambient, weight}, make_tables(p, shininess).spec};
}

std::string error_of(const PipeState& start, const std::vector<StateWrite>& w, const Params& p) {
  try {
    applied(start, w, p);
  } catch (const ParamError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(PipeState, AChangeIsTheMaterialTheTableAndCommit) {
  const Params p;  // 2^8 + 1 = 257 entries, one per write
  const PipeState s = state_for(p, 200.0, 51, 307);
  const std::vector<StateWrite> w = state_writes(s, p);
  ASSERT_EQ(w.size(), 2u + 257u + 1u);
  EXPECT_EQ(w[0], (StateWrite{kRegAmbient, 51}));
  EXPECT_EQ(w[1], (StateWrite{kRegSpecular, 307}));
  EXPECT_EQ(w[2], (StateWrite{kSpecTableBase, static_cast<std::uint64_t>(s.spec[0])}));
  EXPECT_EQ(w[258], (StateWrite{kSpecTableBase + 256, 2048}));  // x^200 at x = 1: 1.0 in u1.11
  EXPECT_EQ(w.back(), (StateWrite{kRegCommit, 0}));
  const PipeState back = applied(state_for(p, 32.0, 0, 0), w, p);
  EXPECT_EQ(back.coefficients.ambient, 51);
  EXPECT_EQ(back.coefficients.specular, 307);
  EXPECT_EQ(back.spec, s.spec);
}

TEST(PipeState, WritesCarryTableWriteRateEntries) {
  Params p;
  p.microarchitecture.table_write_rate = 4;
  const PipeState s = state_for(p, 7.5, 1, 2);
  const std::vector<StateWrite> w = state_writes(s, p);
  ASSERT_EQ(w.size(), 2u + 65u + 1u);  // ceil(257 / 4) = 65
  // Entries 4..7 in one beat, entry j at bits [12 j, 12 j + 12).
  const StateWrite& beat = w[3];
  EXPECT_EQ(beat.addr, kSpecTableBase + 4);
  for (int j = 0; j < 4; ++j) {
    EXPECT_EQ(static_cast<std::int64_t>((beat.data >> (12 * j)) & 0xfff), s.spec[4 + j]) << j;
  }
  // The last beat holds entry 256 alone.
  EXPECT_EQ(w[w.size() - 2], (StateWrite{kSpecTableBase + 256, 2048}));
  EXPECT_EQ(applied(state_for(p, 1.0, 0, 0), w, p).spec, s.spec);
}

TEST(PipeState, BadWritesNameTheRegister) {
  const Params p;  // Q = 10: 11-bit weights; Es = 12
  const PipeState start = state_for(p, 32.0, 0, 0);
  const StateWrite commit{kRegCommit, 0};
  EXPECT_NE(error_of(start, {{0x0003, 1}, commit}, p).find("0x3: no register is mapped"),
            std::string::npos);
  EXPECT_NE(error_of(start, {{kSpecTableBase + 257, 0}, commit}, p)
                .find("SPEC_TABLE[257]: index outside [0, 256]"),
            std::string::npos);
  EXPECT_NE(error_of(start, {{kRegAmbient, 0x800}, commit}, p)
                .find("AMBIENT: 0x800 is wider than its 11 bits"),
            std::string::npos);
  EXPECT_NE(error_of(start, {{kSpecTableBase + 3, 0x1000}, commit}, p).find("SPEC_TABLE[3]"),
            std::string::npos);
  EXPECT_NE(error_of(start, {{kRegAmbient, 1}}, p).find("do not end with COMMIT"),
            std::string::npos);
  EXPECT_NE(error_of(start, {commit, {kRegAmbient, 1}}, p).find("follow the draw's COMMIT"),
            std::string::npos);
  // The largest values that fit are taken.
  EXPECT_EQ(applied(start, {{kRegSpecular, 0x7ff}, commit}, p).coefficients.specular, 0x7ff);
}

TEST(PipeState, TwoBuffersAndTheWriteRateAreHardwareParameters) {
  Params p;
  p.microarchitecture.state_buffers = 3;
  EXPECT_THROW(validate(p), ParamError);
  p.microarchitecture.state_buffers = 2;
  p.microarchitecture.table_write_rate = 6;  // 6 x 12 bits > 64
  try {
    validate(p);
    FAIL();
  } catch (const ParamError& e) {
    EXPECT_NE(std::string(e.what()).find("microarchitecture.table_write_rate"), std::string::npos);
  }
  p.microarchitecture.table_write_rate = 5;
  EXPECT_NO_THROW(validate(p));
  // A second power table doubles its bytes: 257 x 12 bits = 385.5 bytes each.
  const double one = total_table_bytes(Params{});
  EXPECT_DOUBLE_EQ(total_table_bytes(p) - one, 385.5);
}

}  // namespace
}  // namespace bm::model
