# One more hardware build, after the fact: bumpsim-regress with the Verilated
# pipeline of exactly one parameter file, on the libraries of a main build.
# `bumpsim regress --verilate` and `--random-hardware` configure it, once per
# hardware, in a folder of the build cache (cli/src/hardware_build.cpp):
#
#   cmake -S tb/hardware -B <cache>/<hash>/build -DBM_MAIN_BUILD=<main build>
#         -DBM_HARDWARE=<parameter file> -DBM_HARDWARE_NAME=hw_<hash>
#
# The main build exports its libraries (bumpsim-libraries.cmake) and its RTL
# generator (bm_rtl_build); this project verilates bm_top with the files that
# generator writes, as tb/CMakeLists.txt does for tb/configs, and compiles only
# tb/src/regression.cpp and regress_main.cpp besides.
#
# -DBM_RTL_SOURCE_DIR=<dir> verilates the RTL of another folder (a copy of
# rtl/ with its CMakeLists.txt) instead of the repository's: scripts/mutate
# builds each mutant so, in a folder named by the hash of the mutated copy.
cmake_minimum_required(VERSION 3.25)
project(bumpsim_hardware LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
foreach(required BM_MAIN_BUILD BM_HARDWARE BM_HARDWARE_NAME)
  if(NOT ${required})
    message(FATAL_ERROR "tb/hardware: -D${required} is required")
  endif()
endforeach()
if(NOT EXISTS ${BM_MAIN_BUILD}/bumpsim-libraries.cmake)
  message(FATAL_ERROR "tb/hardware: ${BM_MAIN_BUILD} is not a bumpsim build with the RTL "
                      "(no bumpsim-libraries.cmake)")
endif()
get_filename_component(repo ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)

# What the exported libraries link: the same packages as the main build.
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PNG REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(tinyobjloader REQUIRED)
pkg_check_modules(SYSTEMC REQUIRED IMPORTED_TARGET systemc)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_package(verilator REQUIRED)
include(${BM_MAIN_BUILD}/bumpsim-libraries.cmake)

set(BM_RTL_SOURCE_DIR ${repo}/rtl CACHE PATH "the RTL folder to verilate (a copy of rtl/)")
if(NOT EXISTS ${BM_RTL_SOURCE_DIR}/CMakeLists.txt)
  message(FATAL_ERROR "tb/hardware: BM_RTL_SOURCE_DIR ${BM_RTL_SOURCE_DIR} holds no RTL "
                      "(no CMakeLists.txt)")
endif()
add_subdirectory(${BM_RTL_SOURCE_DIR} rtl)
set(BM_RTL_BUILD_PREBUILT ${BM_MAIN_BUILD}/bm_rtl_build)
include(${repo}/tb/cmake/bm_rtl_pipelines.cmake)
bm_rtl_pipelines(bm_rtl_pipelines SHININESS 32 CONFIGS ${BM_HARDWARE_NAME}=${BM_HARDWARE})
# The Verilated code is built with -O3 (cmake/bm_verilated.cmake); a build
# that is run briefly and once, as a mutant's, may trade simulation speed for
# compile time with a lower level here (e.g. -O1; it comes after the -O3).
set(BM_VERILATED_OPTIMIZATION "" CACHE STRING "an optimization flag for the Verilated pipeline, after -O3")
if(BM_VERILATED_OPTIMIZATION)
  target_compile_options(bm_rtl_pipelines PRIVATE ${BM_VERILATED_OPTIMIZATION})
endif()

add_library(bm_regress STATIC ${repo}/tb/src/regression.cpp)
target_link_libraries(bm_regress PUBLIC bm_regress_support bm_rtl_pipelines PRIVATE bm_warnings)
add_executable(bumpsim-regress ${repo}/cli/regress_main.cpp)
target_link_libraries(bumpsim-regress PRIVATE bm_regress_command bm_regress bm_warnings)
