# The files of a hardware build, from the one generator.
#
# bm_rtl_build(<name> CONFIG <params.json> SHININESS <s> OUT_VAR <var>)
#   Runs bm_rtl_build (cli/tools/bm_rtl_build.cpp, on bm::model::rtl_build_files)
#   on the parameter file, writing into <binary dir>/<name>: one Verilator
#   parameter file per module the harness verilates (bm_top.f,
#   bm_l1_rotate.f, ...) and the table images they name. Sets <var> to that
#   directory. A bad parameter file stops the configure with the generator's
#   one-line error, which names the key.
#
# bm_rtl_parameter_args(<dir> <module file stem> <var>)
#   Sets <var> to the Verilator arguments that pass the module's parameter
#   file on: -f <dir>/<stem>.f, and the file's hash as a define, because
#   verilate() re-runs Verilator only when its command line changes.
#
# CMake passes these files on and reads nothing in them. The generator runs
# while configuring because verilate() elaborates (and so reads the -G values)
# at configure time; it is built then too (try_compile, from the few sources
# it needs), and again only when one of them is newer than it. The configure
# re-runs when a parameter file or one of those sources changes.

# A macro, not file-level variables, carries the paths: the callers are in several
# directories (tb/, tests/rtl/), and CMake variables are per directory.
# The repository is found from this file, so that a project of its own
# (tb/hardware/, one build per hardware configuration) can call these too.
macro(_bm_rtl_build_paths)
  get_filename_component(_bm_repo ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/../.. ABSOLUTE)
  set(_bm_rtl_build_sources
      ${_bm_repo}/cli/tools/bm_rtl_build.cpp
      ${_bm_repo}/cli/src/atomic_file.cpp
      ${_bm_repo}/cli/src/output_set.cpp
      ${_bm_repo}/cli/src/interrupt_cleanup.cpp
      ${_bm_repo}/golden/src/sampler_mode.cpp
      ${_bm_repo}/model/src/fixed.cpp
      ${_bm_repo}/model/src/params.cpp
      ${_bm_repo}/model/src/params_json.cpp
      ${_bm_repo}/model/src/memory_system_params.cpp
      ${_bm_repo}/model/src/tables.cpp
      ${_bm_repo}/model/src/rtl_build.cpp
      ${_bm_repo}/model/src/pipe_state.cpp)
  set(_bm_rtl_build_headers
      ${_bm_repo}/cli/include/bm/cli/atomic_file.hpp
      ${_bm_repo}/cli/include/bm/cli/output_set.hpp
      ${_bm_repo}/cli/include/bm/cli/interrupt_cleanup.hpp
      ${_bm_repo}/golden/include/bm/golden/sampler_mode.hpp
      ${_bm_repo}/model/include/bm/model/fixed.hpp
      ${_bm_repo}/model/include/bm/model/params.hpp
      ${_bm_repo}/model/include/bm/model/params_json.hpp
      ${_bm_repo}/model/include/bm/model/tables.hpp
      ${_bm_repo}/model/include/bm/model/rtl_build.hpp
      ${_bm_repo}/model/include/bm/model/pipe_state.hpp)
  # BM_RTL_BUILD_PREBUILT: a generator already built (the main build's),
  # used as it is.
  if(BM_RTL_BUILD_PREBUILT)
    set(BM_RTL_BUILD_TOOL ${BM_RTL_BUILD_PREBUILT})
  else()
    set(BM_RTL_BUILD_TOOL ${CMAKE_BINARY_DIR}/bm_rtl_build)
  endif()
endmacro()

function(_bm_rtl_build_tool)
  _bm_rtl_build_paths()
  get_property(done GLOBAL PROPERTY _BM_RTL_BUILD_TOOL_DONE)
  if(done OR BM_RTL_BUILD_PREBUILT)
    return()
  endif()
  set_property(GLOBAL PROPERTY _BM_RTL_BUILD_TOOL_DONE TRUE)
  set_property(DIRECTORY ${PROJECT_SOURCE_DIR} APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
               ${_bm_rtl_build_sources} ${_bm_rtl_build_headers})
  set(stale FALSE)
  if(NOT EXISTS ${BM_RTL_BUILD_TOOL})
    set(stale TRUE)
  else()
    foreach(f IN LISTS _bm_rtl_build_sources _bm_rtl_build_headers)
      if(f IS_NEWER_THAN ${BM_RTL_BUILD_TOOL})
        set(stale TRUE)
      endif()
    endforeach()
  endif()
  if(NOT stale)
    return()
  endif()
  message(STATUS "Building bm_rtl_build (the RTL build's generator)")
  try_compile(built ${CMAKE_BINARY_DIR}/CMakeFiles/bm_rtl_build_tool
    SOURCES ${_bm_rtl_build_sources}
    CMAKE_FLAGS
      "-DINCLUDE_DIRECTORIES=${_bm_repo}/golden/include;${_bm_repo}/model/include;${_bm_repo}/cli/include"
    LINK_LIBRARIES nlohmann_json::nlohmann_json CLI11::CLI11
    CXX_STANDARD 17
    CXX_STANDARD_REQUIRED ON
    NO_CACHE
    COPY_FILE ${BM_RTL_BUILD_TOOL}
    OUTPUT_VARIABLE log)
  if(NOT built)
    message(FATAL_ERROR "bm_rtl_build does not build:\n${log}")
  endif()
endfunction()

function(bm_rtl_build name)
  cmake_parse_arguments(ARG "" "CONFIG;SHININESS;OUT_VAR" "" ${ARGN})
  _bm_rtl_build_paths()
  _bm_rtl_build_tool()
  get_filename_component(config ${ARG_CONFIG} ABSOLUTE)
  set(dir ${CMAKE_CURRENT_BINARY_DIR}/${name})
  execute_process(
    COMMAND ${BM_RTL_BUILD_TOOL} --params ${config} --shininess ${ARG_SHININESS} --out-dir ${dir}
    RESULT_VARIABLE failed
    ERROR_VARIABLE error
    ERROR_STRIP_TRAILING_WHITESPACE)
  if(failed)
    message(FATAL_ERROR "RTL build ${name}: ${error}")
  endif()
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${config})
  set(${ARG_OUT_VAR} ${dir} PARENT_SCOPE)
endfunction()

function(bm_rtl_parameter_args dir stem out)
  file(SHA1 ${dir}/${stem}.f hash)
  set(${out} -f ${dir}/${stem}.f -DBM_PARAMETERS_SHA1=${hash} PARENT_SCOPE)
endfunction()
