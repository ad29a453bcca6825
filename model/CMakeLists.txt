# The bit-accurate datapath: the exact integer arithmetic of every stage, as
# pure functions. No SystemC and no timing here; the TLM model calls these.
file(GLOB BM_MODEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(bm_model STATIC ${BM_MODEL_SOURCES})
target_include_directories(bm_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(bm_model PUBLIC bm_golden nlohmann_json::nlohmann_json PRIVATE bm_warnings)

# The SystemC TLM-2.0 model: the datapath plus the timing of TIMING.md.
add_subdirectory(tlm)
