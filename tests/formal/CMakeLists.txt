# Formal proofs of the handshake, FIFO and credit units (scripts/formal,
# rtl/formal/): BMC to depth 24 and k-induction with yosys-smtbmc and z3,
# structural checks that ready outputs come from registers, and mutants that
# must fail. One test per module, formal.<module>, label formal; each takes
# seconds, so they belong to the normal run (scripts/test). They need no RTL
# build and no tables: they read rtl/*.sv directly.
find_program(BM_YOSYS_SMTBMC yosys-smtbmc)
find_program(BM_Z3 z3)
find_program(BM_YOSYS yosys)
if(NOT BM_YOSYS_SMTBMC OR NOT BM_Z3 OR NOT BM_YOSYS)
  message(WARNING "formal proofs not registered: yosys, yosys-smtbmc or z3 missing "
                  "(apt-get install yosys z3)")
  return()
endif()

set(BM_FORMAL_MODULES bm_fifo bm_credits bm_credit_stage bm_stage_output bm_a2_fetch bm_state)
foreach(module IN LISTS BM_FORMAL_MODULES)
  add_test(NAME formal.${module}
           COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/formal --only ${module}
                   --out ${CMAKE_CURRENT_BINARY_DIR}/${module})
  # COST: started among the first, as the synthesis tests (seconds each).
  set_tests_properties(formal.${module} PROPERTIES LABELS formal COST 60 TIMEOUT 300)
endforeach()
# The pipe's default depth (bm_fifo and bm_a2_fetch at 24 entries): about a
# minute and a half, so labelled long as well (scripts/regress runs it).
add_test(NAME formal.default_depth
         COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/formal --long --only fifo_d24 --only a2_d24
                 --out ${CMAKE_CURRENT_BINARY_DIR}/default_depth)
set_tests_properties(formal.default_depth PROPERTIES LABELS "formal;long" COST 100 TIMEOUT 900)
