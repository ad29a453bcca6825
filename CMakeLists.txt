cmake_minimum_required(VERSION 3.25)
project(bumpsim VERSION 0.1.0 LANGUAGES CXX)

# Debian's libsystemc.so is built for C++17; every target that may include
# SystemC (verilated code too) must use the same standard.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(BM_BUILD_TESTS "Build the unit tests" ON)
option(BM_BUILD_BENCHMARKS "Build the Google Benchmarks" ON)
option(BM_BUILD_TOOLCHAIN_SMOKE "Build the Verilator+SystemC smoke test" ON)
option(BM_BUILD_RTL "Build the RTL harness and its Verilator regression" ON)
option(BM_BUILD_FUZZERS "Build the libFuzzer harnesses (clang only; the fuzz preset)" OFF)
if(BM_BUILD_FUZZERS AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "BM_BUILD_FUZZERS needs clang (libFuzzer), not ${CMAKE_CXX_COMPILER_ID}: "
                      "use the fuzz preset or -DCMAKE_CXX_COMPILER=clang++-14")
endif()

# Our own code: strict warnings. Applied per target so that verilated and
# third-party code keeps its own flags.
add_library(bm_warnings INTERFACE)
target_compile_options(bm_warnings INTERFACE -Wall -Wextra -Wpedantic -Werror)

find_package(PkgConfig REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PNG REQUIRED)
# Debian ships SystemC with pkg-config files only, no CMake config.
pkg_check_modules(SYSTEMC REQUIRED IMPORTED_TARGET systemc)

add_subdirectory(golden)
add_subdirectory(scene)
add_subdirectory(model)
add_subdirectory(cli)
if(BM_BUILD_RTL)
  add_subdirectory(rtl)
  add_subdirectory(tb)
endif()

# The libraries a build of one more hardware configuration links
# (tb/hardware/, configured by `bumpsim regress --verilate`), and the RTL
# generator it runs (bm_rtl_build, beside this file).
if(BM_BUILD_RTL)
  export(TARGETS bm_warnings bm_golden bm_scene bm_model bm_tlm bm_cli_lib bm_verilated_runtime
                 bm_tb bm_regress_support bm_regress_command
         FILE ${CMAKE_BINARY_DIR}/bumpsim-libraries.cmake)
endif()

if(BM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

if(BM_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

if(BM_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
