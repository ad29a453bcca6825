# bm_rtl_pipelines(<target> SHININESS <s> CONFIGS <name>=<params.json> ...
#                  [COVERAGE <name>...])
#
# Verilates the whole pipeline (rtl/bm_top.sv) once per parameter set into the
# static library <target>, each as its own class Vbm_top_<name>, with that
# set's tables written at build time by bm_rtl_tables into
# <binary dir>/<target>_<name>_tables. Writes <binary dir>/generated/
# bm_rtl_pipelines.hpp, which includes every class and lists the builds as
# the X-macro BM_RTL_PIPELINES(X): X(name, "params JSON", shininess,
# "table dir"), so the harness can name them and check a run's parameter set
# against the hardware it was built for.
#
# A set's file names only what it changes from the defaults: the -G values
# come from that file laid over tb/configs/defaults.json, the full default
# parameter set (tests/regress checks it against params.hpp). An empty file
# ({}) passes no -G at all, so the RTL's own defaults (bm_pkg) are what gets
# built.
#
# A name under COVERAGE is verilated a second time with line and toggle
# coverage (--coverage), as the build <name>_coverage (class
# Vbm_top_<name>_coverage), for scripts/coverage.
#
# Every build is -Wall (a warning fails it), --assert (the handshake and
# credit assertions are live), --x-assign/--x-initial unique (registers
# without reset start from the seed's random values), with FST tracing
# compiled in (enabled at run time only) and -O3.

# _bm_rtl_rounding (the rounding-mode codes of bm_pkg) and bm_rtl_verilate are
# bm_rtl_models.cmake's.
include(${CMAKE_CURRENT_LIST_DIR}/bm_rtl_models.cmake)
set(BM_RTL_DEFAULT_PARAMS ${CMAKE_CURRENT_LIST_DIR}/../configs/defaults.json)

function(_bm_rtl_param json defaults config section key out)
  string(JSON value ERROR_VARIABLE missing GET "${json}" ${section} ${key})
  if(missing)
    string(JSON value ERROR_VARIABLE no_default GET "${defaults}" ${section} ${key})
    if(no_default)
      message(FATAL_ERROR "${config}: ${section}.${key} has no default in ${BM_RTL_DEFAULT_PARAMS}")
    endif()
  endif()
  set(${out} ${value} PARENT_SCOPE)
endfunction()

# The -G values of bm_top for one parameter file.
function(_bm_rtl_top_generics config out)
  file(READ ${config} json)
  file(READ ${BM_RTL_DEFAULT_PARAMS} defaults)
  string(JSON keys LENGTH "${json}")
  if(keys EQUAL 0)
    set(${out} "" PARENT_SCOPE)
    return()
  endif()
  set(generics)
  macro(_take section key generic)
    _bm_rtl_param("${json}" "${defaults}" ${config} ${section} ${key} value)
    list(APPEND generics -G${generic}=${value})
  endmacro()
  macro(_take_rounding section key generic)
    _bm_rtl_param("${json}" "${defaults}" ${config} ${section} ${key} value)
    _bm_rtl_rounding(${value} ${config} ${section}.${key} code)
    list(APPEND generics -G${generic}=${code})
  endmacro()
  _take(host frame_bits FrameBits)
  _take(host vector_bits VectorBits)
  _take(host bary_frac_bits BaryFracBits)
  _take(host coef_frac_bits CoefFracBits)
  _take(host texel_theta_bits TexelThetaBits)
  _take(host texel_phi_bits TexelPhiBits)
  # model::texel_bytes: ceil((T + P) / 8) rounded up to 1, 2, 4 or 8.
  _bm_rtl_param("${json}" "${defaults}" ${config} host texel_theta_bits theta_bits)
  _bm_rtl_param("${json}" "${defaults}" ${config} host texel_phi_bits phi_bits)
  math(EXPR texel_bits "${theta_bits} + ${phi_bits}")
  if(texel_bits LESS_EQUAL 8)
    set(texel_bytes 1)
  elseif(texel_bits LESS_EQUAL 16)
    set(texel_bytes 2)
  elseif(texel_bits LESS_EQUAL 32)
    set(texel_bytes 4)
  else()
    set(texel_bytes 8)
  endif()
  list(APPEND generics -GTexelBytes=${texel_bytes})
  _take(light_unit vertex_bits VertexBits)
  _take_rounding(light_unit vertex_rounding VertexRounding)
  _take(light_unit interp_bits InterpBits)
  _take_rounding(light_unit interp_rounding InterpRounding)
  _bm_rtl_param("${json}" "${defaults}" ${config} light_unit renormalize renormalize)
  if(renormalize STREQUAL "off")
    list(APPEND generics -GRenormalize=0)
  elseif(renormalize STREQUAL "table")
    list(APPEND generics -GRenormalize=1)
  elseif(renormalize STREQUAL "newton")
    list(APPEND generics -GRenormalize=2)
  else()
    message(FATAL_ERROR "${config}: light_unit.renormalize: unknown mode '${renormalize}'")
  endif()
  _bm_rtl_param("${json}" "${defaults}" ${config} light_unit domain domain)
  if(NOT domain STREQUAL "vector")
    message(FATAL_ERROR "${config}: light_unit.domain = ${domain} has no RTL")
  endif()
  _take(light_unit renorm_addr_bits RenormAddrBits)
  _take(light_unit renorm_entry_bits RenormEntryBits)
  _take_rounding(light_unit renorm_rounding RenormRounding)
  _take(angular_unit angle_bits AngleBits)
  _take(angular_unit cordic_iterations CordicIterations)
  _take(angular_unit cordic_frac_bits CordicFracBits)
  _take(angular_unit cordic_guard_bits CordicGuardBits)
  _take_rounding(angular_unit cordic_rounding CordicRounding)
  _take(angular_unit cos_addr_bits CosAddrBits)
  _take(angular_unit cos_entry_bits CosEntryBits)
  _take(angular_unit shade_frac_bits ShadeFracBits)
  _take_rounding(angular_unit shade_rounding ShadeRounding)
  _take(angular_unit spec_addr_bits SpecAddrBits)
  _take(angular_unit spec_entry_bits SpecEntryBits)
  _take(angular_unit output_bits OutputBits)
  _take_rounding(angular_unit output_rounding OutputRounding)
  _take(microarchitecture pipes Pipes)
  foreach(stage l1 l2 a1 a3)
    string(TOUPPER ${stage} upper)
    _take(microarchitecture ${stage}_latency ${upper}Latency)
    _take(microarchitecture ${stage}_ii ${upper}Ii)
    _take(microarchitecture ${stage}_fifo_depth ${upper}Depth)
  endforeach()
  _take(microarchitecture a2_fifo_depth A2Depth)
  set(${out} ${generics} PARENT_SCOPE)
endfunction()

function(bm_rtl_pipelines target)
  cmake_parse_arguments(ARG "" "SHININESS" "CONFIGS;COVERAGE" ${ARGN})
  add_library(${target} STATIC)
  set_target_properties(${target} PROPERTIES SYSTEM ON)
  set(generated ${CMAKE_CURRENT_BINARY_DIR}/generated)
  set(includes "")
  set(list "")
  foreach(entry IN LISTS ARG_CONFIGS)
    string(REPLACE "=" ";" entry ${entry})
    list(GET entry 0 name)
    list(GET entry 1 config)
    get_filename_component(config ${config} ABSOLUTE)
    set(tables ${CMAKE_CURRENT_BINARY_DIR}/${target}_${name}_tables)
    set(table_files ${tables}/bm_cos.memh ${tables}/bm_spec.memh ${tables}/bm_atan.memh
                    ${tables}/bm_gain.memh ${tables}/bm_rsqrt.memh)
    add_custom_command(
      OUTPUT ${table_files}
      COMMAND bm_rtl_tables --params ${config} --shininess ${ARG_SHININESS} --out-dir ${tables}
      DEPENDS bm_rtl_tables ${config}
      COMMENT "RTL pipeline tables for ${name}"
      VERBATIM)
    add_custom_target(${target}_${name}_tables DEPENDS ${table_files})
    add_dependencies(${target} ${target}_${name}_tables)
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${config} ${BM_RTL_DEFAULT_PARAMS})
    _bm_rtl_top_generics(${config} generics)
    set(variants ${name})
    if(name IN_LIST ARG_COVERAGE)
      list(APPEND variants ${name}_coverage)
    endif()
    file(READ ${config} json)
    string(REPLACE "\n" " " json "${json}")
    foreach(variant IN LISTS variants)
      set(coverage)
      if(variant MATCHES "_coverage$")
        set(coverage COVERAGE)
      endif()
      bm_rtl_verilate(${target} Vbm_top_${variant} bm_top ${coverage}
        -Wall --assert --x-assign unique --x-initial unique ${generics}
        -GAtanFile=\"${tables}/bm_atan.memh\" -GGainFile=\"${tables}/bm_gain.memh\"
        -GCosFile=\"${tables}/bm_cos.memh\" -GSpecFile=\"${tables}/bm_spec.memh\"
        -GRsqrtFile=\"${tables}/bm_rsqrt.memh\")
      string(APPEND includes "#include \"Vbm_top_${variant}.h\"\n")
      string(APPEND list " \\\n  X(${variant}, R\"json(${json})json\", ${ARG_SHININESS}, \"${tables}\")")
    endforeach()
  endforeach()
  # The harness can write coverage for any build (ClockedModel::write_coverage);
  # builds without --coverage simply have no points.
  target_sources(${target} PRIVATE ${VERILATOR_ROOT}/include/verilated_cov.cpp)
  file(CONFIGURE OUTPUT ${generated}/${target}.hpp
    CONTENT "#pragma once
// Generated by tb/cmake/bm_rtl_pipelines.cmake: the Verilated pipelines.
${includes}
// X(name, parameter JSON, shininess of the power table, table directory)
#define BM_RTL_PIPELINES(X)${list}
" @ONLY)
  target_include_directories(${target} INTERFACE ${generated})
endfunction()
