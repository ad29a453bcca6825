# The RTL harness: header-only drivers for Verilated units (bm_tb), and
# bm_rtl_models(), which verilates every RTL unit for one parameter set with
# the files of the one generator (cmake/bm_rtl_build.cmake).
find_package(verilator REQUIRED)

add_library(bm_tb INTERFACE)
target_include_directories(bm_tb INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(bm_tb INTERFACE bm_model)

include(${CMAKE_CURRENT_SOURCE_DIR}/cmake/bm_rtl_models.cmake)

# The whole pipeline (rtl/bm_top.sv), verilated for each parameter set the
# regression runs, and the regression library on top: harness, texture
# memory model, scoreboard, synthetic frames (bm_regress; `bumpsim regress`
# and tests/regress use it). The power tables are for shininess 32, the
# standard scenes' material.
include(${CMAKE_CURRENT_SOURCE_DIR}/cmake/bm_rtl_pipelines.cmake)
# BM_RTL_PIPELINES picks the builds: `all` (every tb/configs/*.json, which
# scripts/regress and `bumpsim regress` users want), or a ;-list of names
# (scripts/test builds the six that its tests need: each build is about two
# minutes of compiling on two cores).
set(BM_RTL_PIPELINES all CACHE STRING "the tb/configs builds to verilate: all, or a ;-list of names")
# (An older cache entry of the name=file list is dropped.)
unset(BM_RTL_PIPELINE_CONFIGS CACHE)
set(pipeline_configs "")
if(BM_RTL_PIPELINES STREQUAL "all")
  file(GLOB configs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/configs/*.json)
  list(SORT configs)
  foreach(config ${configs})
    get_filename_component(name ${config} NAME_WE)
    list(APPEND pipeline_configs ${name}=${config})
  endforeach()
else()
  foreach(name ${BM_RTL_PIPELINES})
    if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/configs/${name}.json)
      message(FATAL_ERROR "BM_RTL_PIPELINES: no tb/configs/${name}.json")
    endif()
    list(APPEND pipeline_configs ${name}=${CMAKE_CURRENT_SOURCE_DIR}/configs/${name}.json)
  endforeach()
endif()
# Line and toggle coverage of the default build, for scripts/coverage (off:
# another verilation of the whole pipe).
option(BM_RTL_COVERAGE "Also verilate the default pipeline with coverage" OFF)
set(coverage)
if(BM_RTL_COVERAGE)
  set(coverage COVERAGE default)
endif()
bm_rtl_pipelines(bm_rtl_pipelines SHININESS 32 CONFIGS ${pipeline_configs} ${coverage})

# bm_regress_support is the part that does not depend on the builds, so that a
# build of one more hardware configuration (tb/hardware/) compiles only
# regression.cpp and its pipeline.
add_library(bm_regress_support STATIC
    src/pipe_stimulus.cpp
    src/texture_port.cpp
    src/reference.cpp
    src/scoreboard.cpp
    src/synthetic_frames.cpp)
target_link_libraries(bm_regress_support PUBLIC bm_tb bm_tlm bm_verilated_runtime
                      PRIVATE bm_warnings)
add_library(bm_regress STATIC src/regression.cpp)
target_link_libraries(bm_regress PUBLIC bm_regress_support bm_rtl_pipelines PRIVATE bm_warnings)
