# The bit-accurate datapath: the exact integer arithmetic of every stage, as
# pure functions. No SystemC and no timing here; the TLM model calls these.
file(GLOB BM_MODEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(bm_model STATIC ${BM_MODEL_SOURCES})
target_include_directories(bm_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(bm_model PUBLIC bm_golden nlohmann_json::nlohmann_json PRIVATE bm_warnings)

# The SystemC TLM-2.0 model: the datapath plus the timing of TIMING.md.
add_subdirectory(tlm)

# The area model's committed coefficients (scripts/area-fit writes them),
# embedded in the library so that no command looks for a data file at run
# time; a change of the file re-runs the configure.
set(BM_AREA_COEFFICIENTS ${CMAKE_CURRENT_SOURCE_DIR}/data/area_coefficients.json)
file(READ ${BM_AREA_COEFFICIENTS} BM_AREA_COEFFICIENTS_TEXT)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${BM_AREA_COEFFICIENTS})
configure_file(src/area_coefficients.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/area_coefficients.cpp @ONLY)
target_sources(bm_model PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/area_coefficients.cpp)
