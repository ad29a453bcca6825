# The bumpsim command: argument parsing, image files, and the commands that
# drive the layers. Everything but main() lives in bm_cli_lib so tests reuse it.
file(GLOB BM_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# `bumpsim regress` drives the Verilated pipeline (tb/), built only with the RTL.
if(NOT BM_BUILD_RTL)
  list(REMOVE_ITEM BM_CLI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/regress_command.cpp)
endif()
add_library(bm_cli_lib STATIC ${BM_CLI_SOURCES})
target_include_directories(bm_cli_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(bm_cli_lib PUBLIC bm_golden bm_model bm_tlm PNG::PNG CLI11::CLI11 nlohmann_json::nlohmann_json
                      PRIVATE bm_warnings)
if(BM_BUILD_RTL)
  target_link_libraries(bm_cli_lib PUBLIC bm_regress)
  target_compile_definitions(bm_cli_lib PRIVATE BM_HAVE_RTL)
endif()
# run_parallel() starts std::threads.
find_package(Threads REQUIRED)
target_link_libraries(bm_cli_lib PUBLIC Threads::Threads)

add_executable(bumpsim main.cpp)
target_link_libraries(bumpsim PRIVATE bm_cli_lib bm_warnings)
