# The transaction-level model: SystemC 2.3.4 with TLM-2.0. Debian's
# libsystemc is built for C++17, which the whole project uses.
file(GLOB BM_TLM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(bm_tlm STATIC ${BM_TLM_SOURCES})
target_include_directories(bm_tlm PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(bm_tlm PUBLIC bm_model PkgConfig::SYSTEMC PRIVATE bm_warnings)
# Nearly every file includes SystemC and TLM-2.0 (0.8 s to parse); precompiled
# once. (No file here defines SC_INCLUDE_FX or another SystemC switch first.)
target_precompile_headers(bm_tlm PRIVATE <systemc> <tlm>)
# libsystemc.so calls sc_main; pull the stub from this archive unless the
# program defines its own (see sc_main_stub.cpp).
target_link_options(bm_tlm INTERFACE "LINKER:-u,sc_main")
