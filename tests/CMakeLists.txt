# One executable per layer; one file per unit inside it. Labels per layer so
# that `ctest -L golden` (or cli, toolchain, ...) selects a layer.
# bm_layer_tests(<folder> <label> <libraries>... [PCH <header>...])
# PCH: third-party headers (GoogleTest, ...) that (nearly) every file of the
# layer includes, precompiled once for the executable instead of parsed again
# for each file (about a second for gtest.h). A precompiled header is included
# into every file of the target ahead of its own includes, so a header whose
# absence a test checks (SystemC in tlm, below) must not be one of them.
function(bm_layer_tests layer label)
  cmake_parse_arguments(ARG "" "" "PCH" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/*_test.cpp)
  if(NOT sources)
    return()
  endif()
  set(target bm_${layer}_tests)
  add_executable(${target} ${sources})
  target_link_libraries(${target} PRIVATE ${ARG_UNPARSED_ARGUMENTS} GTest::gtest_main bm_warnings)
  target_compile_definitions(${target} PRIVATE BM_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  if(ARG_PCH)
    target_precompile_headers(${target} PRIVATE ${ARG_PCH})
  endif()
  gtest_discover_tests(${target} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
endfunction()

bm_layer_tests(golden golden bm_golden PCH <gtest/gtest.h>)
bm_layer_tests(model model bm_model PCH <gtest/gtest.h>)
# rtl_build_test compares the committed rtl/bm_pkg.sv with its generator;
# param_docs_test the README's parameter table with its one source.
target_compile_definitions(bm_model_tests PRIVATE BM_RTL_DIR="${PROJECT_SOURCE_DIR}/rtl"
                                                 BM_README="${PROJECT_SOURCE_DIR}/README.md")
# Checks of the datapath against SystemC's own types (sc_fixed as an oracle).
# No PCH: one file, and it defines SC_INCLUDE_FX before including SystemC.
bm_layer_tests(model_oracle model bm_model PkgConfig::SYSTEMC)
# Not SystemC: memory_timing_test checks that its header does not include it.
bm_layer_tests(tlm tlm bm_tlm PCH <gtest/gtest.h>)
bm_layer_tests(cli cli bm_cli_lib PCH <gtest/gtest.h> <nlohmann/json.hpp>)
add_subdirectory(scene)
# Formal proofs of the RTL's FIFO, credit and port units (label formal); they
# read rtl/*.sv directly, so they do not depend on BM_BUILD_RTL.
add_subdirectory(formal)
# scripts/mutate's catalogue (label mutate) and a short mutation run (long).
add_subdirectory(mutate)
# RTL against the datapath, one executable per parameter set (label rtl).
if(BM_BUILD_RTL)
  add_subdirectory(rtl)
  add_subdirectory(rtl_timing)
  # The whole pipeline against the datapath and the TLM model (label rtl).
  add_executable(bm_regress_tests regress/pipeline_regression_test.cpp
                                  regress/random_hardware_regress_test.cpp)
  target_link_libraries(bm_regress_tests PRIVATE bm_regress_command bm_regress GTest::gtest_main
                                                 bm_warnings)
  gtest_discover_tests(bm_regress_tests TEST_PREFIX regress. PROPERTIES LABELS rtl
                       DISCOVERY_TIMEOUT 60)
  # One random hardware configuration verilated after the fact (into this
  # build's cache, tb/hardware/) and regressed on the corner frame: minutes
  # the first time, so label long (scripts/test leaves it out).
  add_test(NAME regress.random_hardware
           COMMAND bumpsim-regress regress --random-hardware 1 --seed 11 --scene corners
                   --seeds 1 --out-dir ${CMAKE_CURRENT_BINARY_DIR}/random-hardware)
  set_tests_properties(regress.random_hardware PROPERTIES LABELS "rtl;long" TIMEOUT 1800)
endif()

# End-to-end tests of the bumpsim executable: exit codes, one-line errors, no
# partial output files; with the RTL, `bumpsim regress` (bumpsim-regress) too.
if(BM_BUILD_RTL)
  set(bm_expect_regress 1)
else()
  set(bm_expect_regress 0)
endif()
add_test(NAME cli.end_to_end
         COMMAND ${CMAKE_COMMAND} -E env BUMPSIM=$<TARGET_FILE:bumpsim>
                 BM_EXPECT_REGRESS=${bm_expect_regress}
                 bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/end_to_end.sh)
# COST: started among the first (seconds; see synth.units in rtl/).
set_tests_properties(cli.end_to_end PROPERTIES LABELS cli COST 50)
# simulate --html rendered by headless chromium (scripts/setup --tests).
add_test(NAME cli.html_report_browser
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/html_report_test.sh $<TARGET_FILE:bumpsim>)
set_tests_properties(cli.html_report_browser PROPERTIES LABELS "cli;browser")
# Peak memory of `simulate` on flat, whose bump map is the frame's size: the
# README's per-pixel figure (the code image 2 bytes, the covered mask 1, the
# early depth test's nearest-triangle grid 1, the texel words 4 and the busy
# timeline 0.25 a cycle, one cycle a fragment here) times the pixels, plus
# 48 MiB for the program and its libraries (about 12 MB) and the first
# pass's bands of depths (32 MiB each), which are gone before the code image
# and the mask are made. Measured: 71 MB of 85 at 2048x2048; the map's
# gradients held whole with 16-byte texels, as before, took 146 MB there.
add_executable(bm_peak_rss memory/peak_rss_main.cpp)
target_link_libraries(bm_peak_rss PRIVATE bm_warnings)
set(bm_flat_bytes_per_pixel_x4 33)  # 8.25 bytes a pixel
set(bm_peak_rss_fixed_mib 48)
foreach(side 2048 4096)
  math(EXPR limit "${side} * ${side} * ${bm_flat_bytes_per_pixel_x4} / 4 + ${bm_peak_rss_fixed_mib} * 1048576")
  add_test(NAME memory.flat_${side}
           COMMAND bm_peak_rss ${limit} $<TARGET_FILE:bumpsim> simulate --scene flat
                   --size ${side}x${side})
endforeach()
# About 5 and 11 seconds (4.2 and 16.8 million fragments).
set_tests_properties(memory.flat_2048 memory.flat_4096 PROPERTIES LABELS cli TIMEOUT 300)
# A real single-node Slurm cluster on this machine runs a sweep, whose
# database must equal the same sweep run by the local engine (root, and
# Debian's slurm-wlm and munge, which scripts/setup installs).
add_test(NAME cluster.slurm_sweep
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cluster/cluster_test.sh $<TARGET_FILE:bumpsim>)
set_tests_properties(cluster.slurm_sweep PROPERTIES LABELS cluster COST 40 TIMEOUT 300)
# The same cluster runs `regress --random-hardware` (a job-array task per
# configuration, each verilating its hardware: long).
if(BM_BUILD_RTL)
  add_test(NAME cluster.slurm_random_hardware
           COMMAND ${CMAKE_COMMAND} -E env BM_CLUSTER_REGRESS=1
                   bash ${CMAKE_CURRENT_SOURCE_DIR}/cluster/cluster_test.sh $<TARGET_FILE:bumpsim>)
  set_tests_properties(cluster.slurm_random_hardware PROPERTIES LABELS "cluster;long"
                       TIMEOUT 2400)
endif()

if(BM_BUILD_TOOLCHAIN_SMOKE)
  add_subdirectory(toolchain)
endif()
