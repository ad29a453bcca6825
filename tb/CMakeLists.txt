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
set(BM_RTL_PIPELINE_CONFIGS
    default=${CMAKE_CURRENT_SOURCE_DIR}/configs/default.json
    narrow=${CMAKE_CURRENT_SOURCE_DIR}/configs/narrow.json
    wide=${CMAKE_CURRENT_SOURCE_DIR}/configs/wide.json
    angle=${CMAKE_CURRENT_SOURCE_DIR}/configs/angle.json
    bilinear=${CMAKE_CURRENT_SOURCE_DIR}/configs/bilinear.json
    trilinear=${CMAKE_CURRENT_SOURCE_DIR}/configs/trilinear.json
    bilinear1=${CMAKE_CURRENT_SOURCE_DIR}/configs/bilinear1.json
    trilinear1=${CMAKE_CURRENT_SOURCE_DIR}/configs/trilinear1.json
    CACHE STRING "name=params.json for every verilated pipeline build")
# Line and toggle coverage of the default build, for scripts/coverage (off:
# another verilation of the whole pipe).
option(BM_RTL_COVERAGE "Also verilate the default pipeline with coverage" OFF)
set(coverage)
if(BM_RTL_COVERAGE)
  set(coverage COVERAGE default)
endif()
bm_rtl_pipelines(bm_rtl_pipelines SHININESS 32 CONFIGS ${BM_RTL_PIPELINE_CONFIGS} ${coverage})

add_library(bm_regress STATIC
    src/pipe_stimulus.cpp
    src/texture_port.cpp
    src/reference.cpp
    src/scoreboard.cpp
    src/synthetic_frames.cpp
    src/regression.cpp)
target_link_libraries(bm_regress PUBLIC bm_tb bm_tlm bm_rtl_pipelines PRIVATE bm_warnings)
