# bm_rtl_models(<target> CONFIG <params.json> SHININESS <s>)
#
# Verilates the RTL units for one parameter set into the static library
# <target>. The parameter values and the tables come from the one generator
# (bm_rtl_build, see bm_rtl_build.cmake), written while configuring into
# <binary dir>/<target>_tables: a Verilator parameter file per unit and the
# table images it names (the 1/sqrt table of renormalization is written for
# every set, since the renormalization unit is tested in every set). Sets
# <target>_TABLE_DIR in the caller's scope. For the default parameter set the
# files pass only the table names, so the RTL's own defaults (bm_pkg,
# generated from the same defaults) are what gets tested.
#
# Every unit is verilated with FST tracing compiled in (enabled at run time
# only, see bm/tb/clocked_model.hpp), -Wall (a warning fails the build, so each
# parameter set is lint-clean), --assert (the handshake assertions are live)
# and --x-assign/--x-initial unique (registers without reset start random).
# Verilated code does not get bm_warnings; the library is a SYSTEM target, so
# its headers do not trip the harness's -Werror either.

include(${CMAKE_CURRENT_LIST_DIR}/bm_rtl_build.cmake)
# bm_verilate: verilate() with one shared Verilator runtime, a model's small
# files compiled as one, and precompiled Verilator headers (see there).
include(${CMAKE_CURRENT_LIST_DIR}/../../cmake/bm_verilated.cmake)

# bm_rtl_verilate(<target> <prefix> <top module> [COVERAGE] <verilator args>...)
# One Verilated model in <target>: every RTL source with the lint waivers,
# FST tracing compiled in (enabled at run time only), -O3 (bm_verilate sets
# it on the whole target), and with COVERAGE Verilator's line and toggle
# coverage.
function(bm_rtl_verilate target prefix top)
  set(coverage)
  set(args ${ARGN})
  if(args)
    list(GET args 0 first)
    if(first STREQUAL "COVERAGE")
      set(coverage COVERAGE)
      list(REMOVE_AT args 0)
    endif()
  endif()
  bm_verilate(${target}
    PREFIX ${prefix}
    TOP_MODULE ${top}
    SOURCES ${BM_RTL_LINT_CONFIG} ${BM_RTL_SOURCES}
    TRACE_FST
    ${coverage}
    VERILATOR_ARGS ${args})
endfunction()

function(bm_rtl_models target)
  cmake_parse_arguments(ARG "" "CONFIG;SHININESS" "" ${ARGN})
  bm_rtl_build(${target}_tables CONFIG ${ARG_CONFIG} SHININESS ${ARG_SHININESS} OUT_VAR tables)
  set(common_args -Wall --assert --x-assign unique --x-initial unique)
  # Stream units carry a 16-bit order tag (a harness choice, not the set's).
  set(stream_args ${common_args} -GUserWidth=16)
  add_library(${target} STATIC)
  set_target_properties(${target} PROPERTIES SYSTEM ON)
  # unit: <top module> <prefix> <parameter file stem> <harness arguments>
  macro(_unit top prefix stem)
    bm_rtl_parameter_args(${tables} ${stem} parameters)
    bm_rtl_verilate(${target} ${prefix} ${top} ${ARGN} ${parameters})
  endmacro()
  _unit(bm_a1_to_angles Vbm_a1_to_angles bm_a1_to_angles ${stream_args})
  _unit(bm_a3_shade Vbm_a3_shade bm_a3_shade ${stream_args} -GExposeTerms=1'b1)
  _unit(bm_cos_lookup Vbm_cos_lookup bm_cos_lookup ${common_args})
  _unit(bm_cordic_vectoring Vbm_cordic_vectoring bm_cordic_vectoring ${stream_args})
  _unit(bm_l1_rotate Vbm_l1_rotate bm_l1_rotate ${stream_args})
  _unit(bm_l1_rotate_shared Vbm_l1_rotate_shared bm_l1_rotate_shared ${stream_args})
  _unit(bm_l2_interpolate Vbm_l2_interpolate bm_l2_interpolate ${stream_args})
  _unit(bm_l2_angles Vbm_l2_angles bm_l2_angles ${stream_args})
  # Renormalization in both modes that use the table (table, newton).
  _unit(bm_renormalize Vbm_renormalize bm_renormalize ${stream_args})
  _unit(bm_renormalize Vbm_renormalize_newton bm_renormalize_newton ${stream_args})
  # The filtering A2's combinational pieces: the footprint (bilinear and
  # trilinear) and the conversion of the blend.
  _unit(bm_a2_taps Vbm_a2_taps bm_a2_taps ${common_args})
  _unit(bm_a2_taps Vbm_a2_taps_trilinear bm_a2_taps_trilinear ${common_args})
  _unit(bm_vector_to_angles Vbm_vector_to_angles bm_vector_to_angles ${common_args})
  set(${target}_TABLE_DIR ${tables} PARENT_SCOPE)
endfunction()
