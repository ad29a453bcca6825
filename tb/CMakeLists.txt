# The RTL harness: the table writer for the $readmemh files, header-only
# drivers for Verilated units (bm_tb), and bm_rtl_models(), which verilates
# every RTL unit for one parameter set.
find_package(verilator REQUIRED)

add_executable(bm_rtl_tables src/rtl_tables_main.cpp)
target_link_libraries(bm_rtl_tables PRIVATE bm_model bm_warnings)

add_library(bm_tb INTERFACE)
target_include_directories(bm_tb INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(bm_tb INTERFACE bm_model)

include(${CMAKE_CURRENT_SOURCE_DIR}/cmake/bm_rtl_models.cmake)
