// bm_cos_lookup against bm::model::cosine_lookup for every angle, and its
// enable: the registered ROM read holds while en_i is low.
#include <gtest/gtest.h>

#include <sstream>

#include "Vbm_cos_lookup.h"
#include "bm/model/angular_unit.hpp"
#include "bm/tb/clocked_model.hpp"
#include "bm/tb/ports.hpp"
#include "rtl_test_support.hpp"

namespace bm::rtl_test {
namespace {

TEST(RtlCosLookup, EveryAngleBitExact) {
  const Config& c = config();
  const int a = c.params.angular_unit.angle_bits;
  const int out_bits = c.params.angular_unit.cos_entry_bits + 1;
  tb::ClockedModel<Vbm_cos_lookup> m(seed(31));
  auto& io = m.io();
  io.en_i = 1;
  Mismatches bad;
  for (std::int64_t u = 0; u < (std::int64_t{1} << a); ++u) {
    tb::put_port(io.angle_i, u, a);
    m.tick();
    const std::int64_t got = tb::signed_port(io.cos_o, out_bits);
    // The model takes signed angles; u and u - 2^A are the same angle.
    const std::int64_t want = model::cosine_lookup(u - (std::int64_t{1} << a), c.params, c.tables);
    if (got != want) {
      std::ostringstream s;
      s << "angle " << u << ": rtl " << got << ", model " << want;
      bad.add(s.str());
    }
  }
  EXPECT_EQ(bad.count(), 0) << bad.text();
  EXPECT_FALSE(m.failed());
}

TEST(RtlCosLookup, HoldsWhileDisabled) {
  const Config& c = config();
  const int a = c.params.angular_unit.angle_bits;
  const int out_bits = c.params.angular_unit.cos_entry_bits + 1;
  tb::ClockedModel<Vbm_cos_lookup> m(seed(32));
  auto& io = m.io();
  io.en_i = 1;
  tb::put_port(io.angle_i, 0, a);  // cos 0: the largest entry
  m.tick();
  const std::int64_t held = tb::signed_port(io.cos_o, out_bits);
  io.en_i = 0;
  tb::put_port(io.angle_i, std::int64_t{1} << (a - 1), a);  // cos pi
  m.tick();
  m.tick();
  EXPECT_EQ(tb::signed_port(io.cos_o, out_bits), held);
  io.en_i = 1;
  m.tick();
  EXPECT_EQ(tb::signed_port(io.cos_o, out_bits), -held);
}

}  // namespace
}  // namespace bm::rtl_test
