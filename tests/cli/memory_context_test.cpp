// Running out of memory is reported with the phase that ran out, after the
// phases have unwound to the top level.
#include "bm/cli/memory_context.hpp"

#include <gtest/gtest.h>

#include <new>

namespace bm::cli {
namespace {

TEST(MemoryContext, NamesTheInnermostPhaseAnAllocationFailureLeft) {
  { const MemoryContext earlier("a phase that ended well"); }  // forgets earlier commands' phases
  EXPECT_EQ(out_of_memory_message().rfind("out of memory (peak resident memory ", 0), 0u);
  try {
    MemoryContext outer("importing the scene");
    {
      MemoryContext inner("converting the 4096x4096 bump map to texels");
      EXPECT_EQ(MemoryContext::current(), "converting the 4096x4096 bump map to texels");
    }
    EXPECT_EQ(MemoryContext::current(), "importing the scene");
    MemoryContext failing("rasterizing the 8192x8192 frame into the host stream");
    throw std::bad_alloc();
  } catch (const std::bad_alloc&) {
    const std::string m = out_of_memory_message();
    EXPECT_EQ(m.rfind("out of memory while rasterizing the 8192x8192 frame into the host stream "
                      "(peak resident memory ",
                      0),
              0u)
        << m;
    EXPECT_EQ(m.back(), ')');
  }
}

}  // namespace
}  // namespace bm::cli
