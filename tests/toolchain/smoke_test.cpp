// The verilated counter runs as a SystemC module under a SystemC clock.
// SystemC elaborates once per process, so the whole check is one test and
// sc_main hands control to GoogleTest.
#include <gtest/gtest.h>

#include <systemc>

#include "Vbm_smoke_counter.h"

namespace {

TEST(ToolchainSmoke, VerilatedCounterCountsEnabledRisingEdges) {
  sc_core::sc_clock clk("clk", 10, sc_core::SC_NS);
  sc_core::sc_signal<bool> rst_n("rst_n");
  sc_core::sc_signal<bool> en("en");
  sc_core::sc_signal<uint32_t> count("count");

  Vbm_smoke_counter dut("dut");
  dut.clk_i(clk);
  dut.rst_ni(rst_n);
  dut.en_i(en);
  dut.count_o(count);

  rst_n.write(false);
  en.write(false);
  sc_core::sc_start(25, sc_core::SC_NS);
  EXPECT_EQ(count.read(), 0u) << "reset holds the count at zero";

  rst_n.write(true);
  sc_core::sc_start(20, sc_core::SC_NS);
  EXPECT_EQ(count.read(), 0u) << "disabled counter must not move";

  en.write(true);
  // Rising edges at 45, 55, ..., 135 ns: ten of them in the next 100 ns.
  sc_core::sc_start(100, sc_core::SC_NS);
  EXPECT_EQ(count.read(), 10u);

  en.write(false);
  sc_core::sc_start(50, sc_core::SC_NS);
  EXPECT_EQ(count.read(), 10u);
}

}  // namespace

int sc_main(int argc, char* argv[]) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
