# bm_rtl_models(<target> CONFIG <params.json> SHININESS <s>)
#
# Verilates the RTL units for one parameter set into the static library
# <target>, with the tables for that set written at build time into
# <binary dir>/<target>_tables by bm_rtl_tables (the shared generator; it
# writes bm_rsqrt.memh even when the set leaves renormalization off, since the
# renormalization unit is tested in every set). Sets <target>_TABLE_DIR in
# the caller's scope.
#
# The parameter file is the one source of the configuration: bm_rtl_tables and
# the C++ reference read it as a parameter set, and this function turns the
# same keys into -G parameters. A file with no keys ({}) means the defaults,
# and then no -G is passed at all, so the RTL's own defaults (bm_pkg) are what
# gets tested. Any other file must name every key the RTL takes (listed
# below); a missing one is a configure error.
#
# Every unit is verilated with FST tracing compiled in (enabled at run time
# only, see bm/tb/clocked_model.hpp), -Wall (a warning fails the build, so each
# parameter set is lint-clean), --assert (the handshake assertions are live)
# and --x-assign/--x-initial unique (registers without reset start random).
# Verilated code does not get bm_warnings; the library is a SYSTEM target, so
# its headers do not trip the harness's -Werror either.

function(_bm_rtl_json_get json config section key out)
  string(JSON value ERROR_VARIABLE err GET "${json}" ${section} ${key})
  if(err)
    message(FATAL_ERROR "${config}: ${section}.${key} is required by the RTL build "
                        "(give every RTL key, or none for the defaults)")
  endif()
  set(${out} ${value} PARENT_SCOPE)
endfunction()

function(_bm_rtl_rounding name config key out)
  if(name STREQUAL "truncate")
    set(${out} 0 PARENT_SCOPE)
  elseif(name STREQUAL "round_half_up")
    set(${out} 1 PARENT_SCOPE)
  elseif(name STREQUAL "convergent")
    set(${out} 2 PARENT_SCOPE)
  else()
    message(FATAL_ERROR "${config}: ${key}: unknown rounding '${name}'")
  endif()
endfunction()

# bm_rtl_verilate(<target> <prefix> <top module> [COVERAGE] <verilator args>...)
# One Verilated model in <target>: every RTL source with the lint waivers,
# FST tracing compiled in (enabled at run time only), -O3, and with COVERAGE
# Verilator's line and toggle coverage.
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
  verilate(${target}
    PREFIX ${prefix}
    TOP_MODULE ${top}
    SOURCES ${BM_RTL_LINT_CONFIG} ${BM_RTL_SOURCES}
    TRACE_FST
    ${coverage}
    OPT_FAST -O3
    VERILATOR_ARGS ${args})
endfunction()

function(bm_rtl_models target)
  cmake_parse_arguments(ARG "" "CONFIG;SHININESS" "" ${ARGN})
  get_filename_component(config ${ARG_CONFIG} ABSOLUTE)
  set(tables ${CMAKE_CURRENT_BINARY_DIR}/${target}_tables)
  set(table_files ${tables}/bm_cos.memh ${tables}/bm_spec.memh ${tables}/bm_atan.memh
                  ${tables}/bm_gain.memh ${tables}/bm_rsqrt.memh)
  add_custom_command(
    OUTPUT ${table_files}
    COMMAND bm_rtl_tables --params ${config} --shininess ${ARG_SHININESS} --out-dir ${tables}
    DEPENDS bm_rtl_tables ${config}
    COMMENT "RTL tables for ${config}"
    VERBATIM)
  add_custom_target(${target}_tables DEPENDS ${table_files})
  # Reconfigure when the parameter file changes: it decides the -G values.
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${config})

  file(READ ${config} json)
  string(JSON keys LENGTH "${json}")
  set(a1_generics)
  set(a3_generics)
  set(cos_generics)
  set(cordic_generics)
  set(l1_generics)
  set(l2_generics)
  set(renorm_generics)
  if(keys GREATER 0)
    foreach(key angle_bits cordic_iterations cordic_frac_bits cordic_guard_bits cordic_rounding
                cos_addr_bits cos_entry_bits shade_frac_bits shade_rounding spec_addr_bits
                spec_entry_bits output_bits output_rounding)
      _bm_rtl_json_get("${json}" ${config} angular_unit ${key} ${key})
    endforeach()
    _bm_rtl_json_get("${json}" ${config} light_unit interp_bits interp_bits)
    _bm_rtl_json_get("${json}" ${config} host coef_frac_bits coef_frac_bits)
    foreach(key cordic_rounding shade_rounding output_rounding)
      _bm_rtl_rounding(${${key}} ${config} angular_unit.${key} ${key})
    endforeach()
    foreach(key frame_bits vector_bits bary_frac_bits)
      _bm_rtl_json_get("${json}" ${config} host ${key} ${key})
    endforeach()
    foreach(key vertex_bits vertex_rounding interp_rounding renorm_addr_bits renorm_entry_bits
                renorm_rounding)
      _bm_rtl_json_get("${json}" ${config} light_unit ${key} ${key})
    endforeach()
    foreach(key vertex_rounding interp_rounding renorm_rounding)
      _bm_rtl_rounding(${${key}} ${config} light_unit.${key} ${key})
    endforeach()
    set(l1_generics
        -GFrameBits=${frame_bits} -GVectorBits=${vector_bits} -GVertexBits=${vertex_bits}
        -GVertexRounding=${vertex_rounding})
    set(l2_generics
        -GBaryFracBits=${bary_frac_bits} -GVertexBits=${vertex_bits} -GInterpBits=${interp_bits}
        -GInterpRounding=${interp_rounding})
    set(renorm_generics
        -GInterpBits=${interp_bits} -GRenormAddrBits=${renorm_addr_bits}
        -GRenormEntryBits=${renorm_entry_bits} -GRenormRounding=${renorm_rounding})
    set(a1_generics
        -GInBits=${interp_bits} -GAngleBits=${angle_bits}
        -GCordicIterations=${cordic_iterations} -GCordicFracBits=${cordic_frac_bits}
        -GCordicGuardBits=${cordic_guard_bits} -GCordicRounding=${cordic_rounding})
    set(cos_generics
        -GAngleBits=${angle_bits} -GCosAddrBits=${cos_addr_bits} -GCosEntryBits=${cos_entry_bits})
    set(a3_generics
        ${cos_generics}
        -GShadeFracBits=${shade_frac_bits} -GShadeRounding=${shade_rounding}
        -GSpecAddrBits=${spec_addr_bits} -GSpecEntryBits=${spec_entry_bits}
        -GOutputBits=${output_bits} -GOutputRounding=${output_rounding}
        -GCoefFracBits=${coef_frac_bits})
    # The standalone CORDIC gets A1's theta configuration (the wider accumulator).
    math(EXPR cordic_width "${cordic_frac_bits} + 5")
    math(EXPR atan_bits "${angle_bits} + ${cordic_guard_bits}")
    math(EXPR angle_width "${atan_bits} + 1")
    set(cordic_generics
        -GWidth=${cordic_width} -GIterations=${cordic_iterations} -GAtanBits=${atan_bits}
        -GAngleWidth=${angle_width})
  endif()

  set(common_args -Wall --assert --x-assign unique --x-initial unique)
  # Stream units carry a 16-bit order tag.
  set(stream_args ${common_args} -GUserWidth=16)
  add_library(${target} STATIC)
  set_target_properties(${target} PROPERTIES SYSTEM ON)
  add_dependencies(${target} ${target}_tables)
  bm_rtl_verilate(${target} Vbm_a1_to_angles bm_a1_to_angles
    ${stream_args} ${a1_generics}
    -GAtanFile=\"${tables}/bm_atan.memh\" -GGainFile=\"${tables}/bm_gain.memh\")
  bm_rtl_verilate(${target} Vbm_a3_shade bm_a3_shade
    ${stream_args} ${a3_generics} -GExposeTerms=1'b1
    -GCosFile=\"${tables}/bm_cos.memh\" -GSpecFile=\"${tables}/bm_spec.memh\")
  bm_rtl_verilate(${target} Vbm_cos_lookup bm_cos_lookup
    ${common_args} ${cos_generics} -GCosFile=\"${tables}/bm_cos.memh\")
  bm_rtl_verilate(${target} Vbm_cordic_vectoring bm_cordic_vectoring
    ${stream_args} ${cordic_generics} -GAtanFile=\"${tables}/bm_atan.memh\")
  bm_rtl_verilate(${target} Vbm_l1_rotate bm_l1_rotate
    ${stream_args} ${l1_generics})
  bm_rtl_verilate(${target} Vbm_l2_interpolate bm_l2_interpolate
    ${stream_args} ${l2_generics})
  # Renormalization in both modes that use the table (table, newton).
  bm_rtl_verilate(${target} Vbm_renormalize bm_renormalize
    ${stream_args} ${renorm_generics} -GRsqrtFile=\"${tables}/bm_rsqrt.memh\")
  bm_rtl_verilate(${target} Vbm_renormalize_newton bm_renormalize
    ${stream_args} ${renorm_generics} -GNewton=1'b1
    -GRsqrtFile=\"${tables}/bm_rsqrt.memh\")
  set(${target}_TABLE_DIR ${tables} PARENT_SCOPE)
endfunction()
