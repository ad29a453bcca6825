#include "bm/cli/random_hardware_regress.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace bm::cli {
namespace {

using Args = std::vector<std::string>;

TEST(RandomHardwareRegress, OptionsOfTheDrawAreNotHandedOn) {
  const Args args = {"regress", "--random-hardware", "8",          "--seed=3",
                     "--scene", "corners",           "--verilate", "--out-dir",
                     "d",       "--seeds",           "1",          "--engine=local"};
  EXPECT_EQ(without_options(args, {"--random-hardware", "--seed", "--out-dir", "--engine"},
                            {"--verilate"}),
            (Args{"regress", "--scene", "corners", "--seeds", "1"}));
  // --seeds is not --seed.
  EXPECT_EQ(without_options({"--seeds", "2"}, {"--seed"}, {}), (Args{"--seeds", "2"}));
}

}  // namespace
}  // namespace bm::cli
