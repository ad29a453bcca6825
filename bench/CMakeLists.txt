file(GLOB BM_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
# rtl_bench runs the Verilated pipeline, built only with the RTL.
if(NOT BM_BUILD_RTL)
  list(REMOVE_ITEM BM_BENCH_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/rtl_bench.cpp)
endif()
foreach(src ${BM_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE bm_model benchmark::benchmark bm_warnings)
endforeach()
# fixed_bench compares bm::model::Fixed with sc_fix, so it alone needs SystemC.
if(TARGET fixed_bench)
  target_link_libraries(fixed_bench PRIVATE PkgConfig::SYSTEMC)
endif()
# simulate_bench runs the TLM model beside the untimed datapath.
if(TARGET simulate_bench)
  target_link_libraries(simulate_bench PRIVATE bm_tlm)
endif()
# rtl_bench runs the Verilated pipeline beside the TLM model.
if(TARGET rtl_bench)
  target_link_libraries(rtl_bench PRIVATE bm_regress)
endif()
