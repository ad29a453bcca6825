# The synthesizable RTL: the file lists the harness builds verilate. The
# package comes first because every unit refers to it. lint.vlt holds the
# only lint waivers.
set(BM_RTL_DIR ${CMAKE_CURRENT_SOURCE_DIR} PARENT_SCOPE)
set(BM_RTL_LINT_CONFIG ${CMAKE_CURRENT_SOURCE_DIR}/lint.vlt PARENT_SCOPE)
set(BM_RTL_SOURCES
    ${CMAKE_CURRENT_SOURCE_DIR}/bm_pkg.sv
    ${CMAKE_CURRENT_SOURCE_DIR}/bm_round.sv
    ${CMAKE_CURRENT_SOURCE_DIR}/bm_resize.sv
    ${CMAKE_CURRENT_SOURCE_DIR}/bm_align.sv
    ${CMAKE_CURRENT_SOURCE_DIR}/bm_saturate.sv
    ${CMAKE_CURRENT_SOURCE_DIR}/bm_stream_checker.sv
    ${CMAKE_CURRENT_SOURCE_DIR}/bm_cordic_vectoring.sv
    ${CMAKE_CURRENT_SOURCE_DIR}/bm_a1_to_angles.sv
    ${CMAKE_CURRENT_SOURCE_DIR}/bm_cos_lookup.sv
    ${CMAKE_CURRENT_SOURCE_DIR}/bm_pipe_reg.sv
    ${CMAKE_CURRENT_SOURCE_DIR}/bm_a3_shade.sv
    ${CMAKE_CURRENT_SOURCE_DIR}/bm_l1_rotate.sv
    ${CMAKE_CURRENT_SOURCE_DIR}/bm_l1_rotate_shared.sv
    ${CMAKE_CURRENT_SOURCE_DIR}/bm_l2_interpolate.sv
    ${CMAKE_CURRENT_SOURCE_DIR}/bm_l2_angles.sv
    ${CMAKE_CURRENT_SOURCE_DIR}/bm_renormalize.sv
    ${CMAKE_CURRENT_SOURCE_DIR}/bm_fifo.sv
    ${CMAKE_CURRENT_SOURCE_DIR}/bm_credits.sv
    ${CMAKE_CURRENT_SOURCE_DIR}/bm_stage_output.sv
    ${CMAKE_CURRENT_SOURCE_DIR}/bm_credit_stage.sv
    ${CMAKE_CURRENT_SOURCE_DIR}/bm_delay_line.sv
    ${CMAKE_CURRENT_SOURCE_DIR}/bm_delay_stage.sv
    ${CMAKE_CURRENT_SOURCE_DIR}/bm_padded_stage.sv
    ${CMAKE_CURRENT_SOURCE_DIR}/bm_a2_fetch.sv
    ${CMAKE_CURRENT_SOURCE_DIR}/bm_a2_taps.sv
    ${CMAKE_CURRENT_SOURCE_DIR}/bm_vector_to_angles.sv
    ${CMAKE_CURRENT_SOURCE_DIR}/bm_a2_filter.sv
    ${CMAKE_CURRENT_SOURCE_DIR}/bm_state.sv
    ${CMAKE_CURRENT_SOURCE_DIR}/bm_pipe.sv
    ${CMAKE_CURRENT_SOURCE_DIR}/bm_top.sv
    PARENT_SCOPE)
