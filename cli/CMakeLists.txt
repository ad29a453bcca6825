# The bumpsim command: argument parsing, image files, and the commands that
# drive the layers. Everything but main() lives in bm_cli_lib so tests reuse it.
add_library(bm_cli_lib STATIC
    src/angular_map_command.cpp
    src/app.cpp
    src/area_command.cpp
    src/area_synthesis.cpp
    src/atomic_file.cpp
    src/bump_source.cpp
    src/error_maps.cpp
    src/file_scene.cpp
    src/heat_map.cpp
    src/html_report.cpp
    src/image_io.cpp
    src/input_output_paths.cpp
    src/intensity_image.cpp
    src/memory_context.cpp
    src/memory_report.cpp
    src/interrupt_cleanup.cpp
    src/normal_map_command.cpp
    src/number_text.cpp
    src/option_values.cpp
    src/output_set.cpp
    src/parallel.cpp
    src/params_command.cpp
    src/params_file.cpp
    src/precision_command.cpp
    src/quoted_text.cpp
    src/random_hardware.cpp
    src/render_command.cpp
    src/render_fixed.cpp
    src/shell_command.cpp
    src/simulate_command.cpp
    src/slurm_array.cpp
    src/svg_plot.cpp
    src/study.cpp
    src/study_area.cpp
    src/study_db.cpp
    src/sweep.cpp
    src/sweep_command.cpp
    src/tables_command.cpp
    src/text_hash.cpp
    src/view_options.cpp
    src/what_if.cpp)
target_include_directories(bm_cli_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# The area cache's default synthesis command is the source tree's scripts/synth.
set_property(SOURCE src/area_synthesis.cpp APPEND PROPERTY COMPILE_DEFINITIONS
             BM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
find_package(SQLite3 REQUIRED)
target_link_libraries(bm_cli_lib PUBLIC bm_golden bm_scene bm_model bm_tlm PNG::PNG CLI11::CLI11 nlohmann_json::nlohmann_json SQLite::SQLite3
                      PRIVATE bm_warnings)
# CLI11 and nlohmann/json are header-only and take 1.5 s and 1.3 s to parse;
# half of the files include them. Precompiled once.
target_precompile_headers(bm_cli_lib PRIVATE <CLI/CLI.hpp> <nlohmann/json.hpp>)
# run_parallel() starts std::threads.
find_package(Threads REQUIRED)
target_link_libraries(bm_cli_lib PUBLIC Threads::Threads)

# bumpsim does not link the Verilated RTL, so the main job never waits for it;
# `bumpsim regress` runs bumpsim-regress, the same command line with the
# regression linked in (tools/bm_rtl_build.cpp is the RTL build's generator,
# built while configuring: tb/cmake/bm_rtl_build.cmake).
add_executable(bumpsim main.cpp)
target_link_libraries(bumpsim PRIVATE bm_cli_lib bm_warnings)

#
# The command lives in bm_regress_command, without the builds (bm_regress),
# so that a build of one more hardware configuration (tb/hardware/, which
# hardware_build.cpp configures) links it with its own bm_regress; a
# bumpsim-regress links the command, then the builds.
if(BM_BUILD_RTL)
  add_library(bm_regress_command STATIC
      src/regress_command.cpp
      src/hardware_build.cpp
      src/random_hardware_regress.cpp)
  target_link_libraries(bm_regress_command PUBLIC bm_cli_lib bm_regress_support
                        PRIVATE bm_warnings)
  set_target_properties(bm_regress_command PROPERTIES PRECOMPILE_HEADERS_REUSE_FROM bm_cli_lib)
  # Where tb/hardware/ is and how this build was configured.
  set_source_files_properties(src/hardware_build.cpp PROPERTIES COMPILE_DEFINITIONS
      "BM_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\";BM_BINARY_DIR=\"${CMAKE_BINARY_DIR}\";BM_CMAKE_COMMAND=\"${CMAKE_COMMAND}\";BM_CMAKE_GENERATOR=\"${CMAKE_GENERATOR}\";BM_CXX_COMPILER=\"${CMAKE_CXX_COMPILER}\";BM_BUILD_TYPE=\"${CMAKE_BUILD_TYPE}\"")
  add_executable(bumpsim-regress regress_main.cpp)
  target_link_libraries(bumpsim-regress PRIVATE bm_regress_command bm_regress bm_warnings)
  set_target_properties(bumpsim-regress PROPERTIES PRECOMPILE_HEADERS_REUSE_FROM bm_cli_lib)
endif()
