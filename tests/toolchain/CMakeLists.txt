# Proves that Verilator, SystemC (pkg-config; Debian ships no CMake config)
# and GoogleTest build and link together, so later layers do not have to.
find_package(verilator REQUIRED)
# verilator_link_systemc() looks for these.
set(SYSTEMC_INCLUDE ${SYSTEMC_INCLUDEDIR})
set(SYSTEMC_LIBDIR ${SYSTEMC_LIBDIR})

add_executable(bm_toolchain_tests smoke_test.cpp)
target_link_libraries(bm_toolchain_tests PRIVATE PkgConfig::SYSTEMC GTest::gtest)
verilate(bm_toolchain_tests SYSTEMC
  PREFIX Vbm_smoke_counter
  TOP_MODULE bm_smoke_counter
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/bm_smoke_counter.sv
  OPT_FAST -O3
  VERILATOR_ARGS -Wall)
verilator_link_systemc(bm_toolchain_tests)
gtest_discover_tests(bm_toolchain_tests PROPERTIES LABELS "toolchain;long" DISCOVERY_TIMEOUT 60)
