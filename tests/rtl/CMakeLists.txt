# Bit-exact regression of the RTL units against the C++ datapath (bm_model),
# one test executable per parameter set, because the widths are fixed when
# the RTL is verilated. Each set is one JSON file that drives the -G values,
# the tables (bm_rtl_build) and the C++ reference alike:
#   default  {}: the RTL's own defaults (bm_pkg) against params.hpp's
#   alt      angle_bits 10, cos_addr_bits 8, cordic_iterations 10 and every
#            other width changed; the other rounding modes; alignment rounds
#            (interp 16 -> 14 fraction bits); odd light-unit widths (frame 14,
#            vector 13, vertex 15, barycentrics u1.12), L1 round_half_up, L2
#            truncate, renormalization round_half_up with a 48-entry table;
#            the filter's widths V 10, U 12, Lambda 2
#   wide     the exact-shift paths: no angle guard bits, inputs shifted left
#            into the CORDIC, S > 2E + 1, a power table without interpolation
#            (spec_addr_bits = shade_frac_bits), a cosine table addressed by
#            every offset bit, ambient weights that round; the light unit at
#            its widest (24-bit frames, vectors, vertices and barycentrics),
#            L1 truncate, L2 round_half_up, renormalization truncate with
#            6-bit entry fractions (results shifted left when s > e)
# Tests are named <set>.<suite>.<test> and labelled rtl.
set(BM_RTL_TEST_SOURCES
    ${CMAKE_CURRENT_SOURCE_DIR}/a1_to_angles_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/a2_filter_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/a3_shade_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/cos_lookup_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/cordic_vectoring_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/l1_rotate_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/l1_rotate_shared_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/l2_interpolate_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/l2_angles_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/ports_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/renormalize_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/tables_test.cpp)

function(bm_rtl_test_set name shininess)
  set(models bm_rtl_${name}_models)
  set(config ${CMAKE_CURRENT_SOURCE_DIR}/configs/${name}.json)
  bm_rtl_models(${models} CONFIG ${config} SHININESS ${shininess})
  set(target bm_rtl_${name}_tests)
  add_executable(${target} ${BM_RTL_TEST_SOURCES})
  target_link_libraries(${target} PRIVATE ${models} bm_tb bm_model GTest::gtest_main bm_warnings)
  target_compile_definitions(${target} PRIVATE
    BM_RTL_PARAMS_FILE="${config}"
    BM_RTL_SHININESS=${shininess}
    BM_RTL_TABLE_DIR="${${models}_TABLE_DIR}")
  # Every test file includes GoogleTest, nlohmann/json and the Verilator
  # headers (through rtl_test_support.hpp and bm/tb/stream_harness.hpp);
  # precompiled once per set. (Not shared between the sets: GCC accepts a
  # precompiled header only with the same -D values, and the BM_RTL_* ones
  # differ.)
  target_precompile_headers(${target} PRIVATE <gtest/gtest.h> <nlohmann/json.hpp>
                            <verilated.h> <verilated_cov.h> <verilated_fst_c.h>)
  # The harness is compiled at -O1: its time goes into the verilated models
  # and the datapath, both libraries built at -O3, and -O3 on GoogleTest's
  # templates only costs compile time (7.7 s against 5.8 s a file).
  target_compile_options(${target} PRIVATE -O1)
  gtest_discover_tests(${target} TEST_PREFIX ${name}. PROPERTIES LABELS rtl DISCOVERY_TIMEOUT 60)
  set(${models}_TABLE_DIR ${${models}_TABLE_DIR} PARENT_SCOPE)
endfunction()

bm_rtl_test_set(default 32.0)
bm_rtl_test_set(alt 7.5)
bm_rtl_test_set(wide 200.0)

# Every unit lint-clean with Verilator -Wall at its defaults (the builds above
# cover the other parameter sets).
add_test(NAME rtl.lint COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/lint)
set_tests_properties(rtl.lint PROPERTIES LABELS rtl COST 50)

# Yosys synthesis (no latches, `check` clean; prints cells, flip-flops and the
# longest path) with the default set's tables, under its own label (ctest -L
# synth): every unit (about two minutes in all, labelled long as well, so
# that scripts/regress runs them and scripts/test leaves them out), one test per unit,
# synth.units.<unit>, so that the units run in parallel with each other and
# with the rest instead of as the longest single test. The whole pipe
# (bm_pipe, bm_top) is checked coarsely (scripts/synth --quick: elaborated,
# proc, flattened, the same latch and `check` assertions, in seconds); its
# full synthesis takes about ten minutes and belongs to scripts/synth.
set(BM_SYNTH_UNITS bm_cordic_vectoring bm_a1_to_angles bm_cos_lookup bm_a3_shade bm_fifo
    bm_credits bm_stage_output bm_credit_stage bm_delay_stage bm_l1_rotate bm_l1_rotate_shared
    bm_l2_interpolate
    bm_l2_angles
    bm_pipe_reg bm_padded_stage bm_state
    bm_renormalize bm_renormalize_newton bm_a2_fetch bm_a2_taps bm_vector_to_angles bm_a2_filter)
set(synth_tests)
foreach(unit IN LISTS BM_SYNTH_UNITS)
  add_test(NAME synth.units.${unit}
           COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/synth --tables ${bm_rtl_default_models_TABLE_DIR}
                   ${unit})
  list(APPEND synth_tests synth.units.${unit})
endforeach()
add_test(NAME synth.top
         COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/synth --quick
                 --tables ${bm_rtl_default_models_TABLE_DIR} bm_pipe bm_top)
# COST: ctest starts the costliest tests first. A fresh build has no timings
# of earlier runs (Testing/Temporary/CTestCostData.txt) and would otherwise
# start the synthesis, seconds each, after the hundreds of short tests, last.
set_tests_properties(${synth_tests} synth.top PROPERTIES LABELS synth COST 100)
set_tests_properties(${synth_tests} PROPERTIES LABELS "synth;long")
# In their place in scripts/test: every unit through the quick synthesis
# (elaborated, proc, flattened; no latches, `check` clean), seconds in all,
# so that a latch or a synthesis failure in any module fails scripts/test too.
add_test(NAME synth.units_quick
         COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/synth --quick
                 --tables ${bm_rtl_default_models_TABLE_DIR} ${BM_SYNTH_UNITS})
set_tests_properties(synth.units_quick PROPERTIES LABELS synth COST 100)
