# Tests of scene import (label scene). The tests write their glTF, OBJ, MTL and
# image files into a fresh temporary folder at run time, so every expected
# value sits next to the data it comes from.
file(GLOB bm_scene_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(bm_scene_tests ${bm_scene_test_sources})
target_link_libraries(bm_scene_tests PRIVATE bm_scene PNG::PNG nlohmann_json::nlohmann_json GTest::gtest_main
                      bm_warnings)
# GoogleTest precompiled once for the executable (see bm_layer_tests in
# tests/CMakeLists.txt).
target_precompile_headers(bm_scene_tests PRIVATE <gtest/gtest.h>)
gtest_discover_tests(bm_scene_tests PROPERTIES LABELS scene DISCOVERY_TIMEOUT 60)
