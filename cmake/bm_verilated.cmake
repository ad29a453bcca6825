# bm_verilate(<target> PREFIX <class> <verilate() arguments>...)
#
# Verilator's verilate() (verilator-config.cmake) with three changes to how
# the generated C++ is compiled; the generated code, the Verilator command
# line and the flags that reach the compiler are unchanged otherwise.
#
# - One runtime. verilate() adds Verilator's runtime (verilated.cpp,
#   verilated_fst_c.cpp, verilated_threads.cpp: about 25 s of compiling) to
#   every target it verilates into, so each model library compiled its own
#   copy: the three unit sets of tests/rtl, tests/rtl_timing and the
#   pipelines of tb/. Every one of them is C++ (no --sc) with FST tracing, so
#   they share bm_verilated_runtime, compiled once, with the VM_* switches
#   they would have had (the runtime reads only VM_SC and VM_TRACE). A
#   runtime file the shared library does not have (another trace format, say)
#   stays in the target.
#
# - Small files in one compile. Verilator writes a model as a dozen .cpp files
#   (model, Syms, root, DepSet, Slow, Trace, ...); for the RTL units each is a
#   few kB, and nearly all of the compile time of each is parsing verilated.h
#   and verilated_fst_c.h again (ten files: 7 s, as one: 1.6 s). The files of
#   a model under 256 kB are compiled as one unity source (UNITY_BUILD_MODE
#   GROUP, one group per model); bigger ones, where the optimizer dominates
#   (the pipelines' evaluation and trace functions), stay one object each so
#   that they compile in parallel.
#
# - Precompiled verilated.h and verilated_fst_c.h for every source of the
#   target (what is left of the header parsing: 1.6 s to 0.9 s for a unit).
#
# A unity source must not have source-level flags (CMake leaves such files out
# of it), so OPT_FAST/OPT_SLOW/OPT_GLOBAL are refused: the project builds all
# verilated code with -O3, which bm_verilate sets on the whole target.
include_guard(DIRECTORY)
find_package(verilator REQUIRED)

# The runtime files bm_verilated_runtime holds; verilated_cov.cpp is the
# coverage runtime (--coverage models list it, and the harness can write
# coverage for any build). A macro: the callers are in several directories.
macro(_bm_verilated_runtime_files)
  set(runtime_files verilated.cpp verilated_fst_c.cpp verilated_threads.cpp verilated_cov.cpp)
endmacro()

function(_bm_verilated_runtime)
  if(TARGET bm_verilated_runtime)
    return()
  endif()
  _bm_verilated_runtime_files()
  set(sources)
  foreach(name IN LISTS runtime_files)
    list(APPEND sources ${VERILATOR_ROOT}/include/${name})
  endforeach()
  add_library(bm_verilated_runtime STATIC ${sources})
  set_target_properties(bm_verilated_runtime PROPERTIES SYSTEM ON)
  target_include_directories(bm_verilated_runtime PUBLIC
    ${VERILATOR_ROOT}/include ${VERILATOR_ROOT}/include/vltstd)
  # What verilate() defines for a C++ model with FST tracing.
  target_compile_definitions(bm_verilated_runtime PRIVATE
    VM_COVERAGE=0 VM_SC=0 VM_TRACE=1 VM_TRACE_FST=1 VM_TRACE_VCD=0)
  # verilated_threads.cpp needs threads, the FST writer zlib (the -lz that
  # Verilator's own cmake file adds to every FST model).
  target_link_libraries(bm_verilated_runtime PUBLIC ${VERILATOR_MT_CFLAGS} z)
endfunction()

function(bm_verilate target)
  cmake_parse_arguments(ARG "COVERAGE;TRACE;TRACE_FST;SYSTEMC;TRACE_STRUCTS"
                            "PREFIX;TOP_MODULE;THREADS;TRACE_THREADS;DIRECTORY"
                            "SOURCES;VERILATOR_ARGS;INCLUDE_DIRS;OPT_SLOW;OPT_FAST;OPT_GLOBAL"
                            ${ARGN})
  if(NOT ARG_PREFIX)
    message(FATAL_ERROR "bm_verilate(${target}): PREFIX is required")
  endif()
  if(ARG_OPT_SLOW OR ARG_OPT_FAST OR ARG_OPT_GLOBAL)
    message(FATAL_ERROR "bm_verilate(${target}): no OPT_* (-O3 is set on the whole target)")
  endif()
  if(ARG_SYSTEMC OR NOT ARG_TRACE_FST)
    message(FATAL_ERROR "bm_verilate(${target}): the shared runtime is for C++ models with "
                        "TRACE_FST; use verilate() for others")
  endif()
  _bm_verilated_runtime()
  verilate(${target} ${ARGN})

  # The file lists verilate() read, from the same file (see verilate()).
  get_target_property(binary_dir ${target} BINARY_DIR)
  set(vdir ${binary_dir}/CMakeFiles/${target}.dir/${ARG_PREFIX}.dir)
  if(ARG_DIRECTORY)
    set(vdir ${ARG_DIRECTORY})
  endif()
  include(${vdir}/${ARG_PREFIX}_copy.cmake)

  _bm_verilated_runtime_files()
  get_target_property(sources ${target} SOURCES)
  foreach(file IN LISTS ${ARG_PREFIX}_GLOBAL)
    get_filename_component(name ${file} NAME)
    if(name IN_LIST runtime_files)
      list(REMOVE_ITEM sources ${file})
    endif()
  endforeach()
  set_property(TARGET ${target} PROPERTY SOURCES ${sources})

  foreach(file IN LISTS ${ARG_PREFIX}_CLASSES_FAST ${ARG_PREFIX}_CLASSES_SLOW
                        ${ARG_PREFIX}_SUPPORT_FAST ${ARG_PREFIX}_SUPPORT_SLOW)
    set(size 0)
    if(EXISTS ${file})
      file(SIZE ${file} size)
    endif()
    if(size LESS 262144)
      set_source_files_properties(${file} TARGET_DIRECTORY ${target}
                                  PROPERTIES UNITY_GROUP ${ARG_PREFIX})
    endif()
  endforeach()

  get_target_property(done ${target} _BM_VERILATED)
  if(NOT done)
    set_target_properties(${target} PROPERTIES _BM_VERILATED ON
                          UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
    target_compile_options(${target} PRIVATE -O3)
    target_precompile_headers(${target} PRIVATE <verilated.h> <verilated_fst_c.h>)
    target_link_libraries(${target} PUBLIC bm_verilated_runtime)
  endif()
endfunction()
