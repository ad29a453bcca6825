# The float reference: untimed, no SystemC, no file I/O.
file(GLOB BM_GOLDEN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(bm_golden STATIC ${BM_GOLDEN_SOURCES})
target_include_directories(bm_golden PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(bm_golden PRIVATE bm_warnings)
# parallel_for's worker threads.
find_package(Threads REQUIRED)
target_link_libraries(bm_golden PUBLIC Threads::Threads)
