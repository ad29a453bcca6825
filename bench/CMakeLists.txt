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
# filter_scene_bench renders a real scene: the glTF torus of scripts/make-scene,
# generated here once (Python 3, standard library only).
if(TARGET filter_scene_bench)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  set(BM_FILTER_SCENE ${CMAKE_CURRENT_BINARY_DIR}/filter_scene.glb)
  add_custom_command(
    OUTPUT ${BM_FILTER_SCENE}
    COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/scripts/make-scene --triangles 200000
            --texture 1024 --out ${BM_FILTER_SCENE}
    DEPENDS ${PROJECT_SOURCE_DIR}/scripts/make-scene
    COMMENT "Generating the filter benchmark's scene (200,000 triangles, 1024x1024 normal map)"
    VERBATIM)
  add_custom_target(bm_filter_scene DEPENDS ${BM_FILTER_SCENE})
  add_dependencies(filter_scene_bench bm_filter_scene)
  target_link_libraries(filter_scene_bench PRIVATE bm_cli_lib bm_tlm)
  target_compile_definitions(filter_scene_bench PRIVATE
                             BM_FILTER_SCENE_DEFAULT="${BM_FILTER_SCENE}")
endif()
