# scripts/mutate (issue 13): the catalogue applies to today's rtl/ (every
# find text exactly once) and bad catalogues are refused, without building
# anything (label mutate); with the RTL, a run of three mutants through the
# lint, their verilation and the regression (label long: a verilation of the
# whole pipe per mutant, minutes each).
add_test(NAME mutate.catalogue_applies
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/catalogue_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(mutate.catalogue_applies PROPERTIES LABELS mutate TIMEOUT 120)
if(BM_BUILD_RTL)
  add_test(NAME mutate.three_mutants
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/three_mutants_test.sh ${PROJECT_SOURCE_DIR}
                   ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/three_mutants)
  set_tests_properties(mutate.three_mutants PROPERTIES LABELS "mutate;long" TIMEOUT 3600)
endif()
