# Scene import: glTF 2.0 and Wavefront OBJ/MTL files, with their bump-map
# images, into plain structs a rasterizer consumes (bm/scene/imported_scene.hpp).
# File I/O, so it is a layer of its own beside golden (which does none); it
# uses golden's vector, camera, light and material types.
#
# The three libraries are Debian's shared builds (libtinygltf, libtinyobjloader,
# libstb): their implementations are compiled into those libraries, so no
# *_IMPLEMENTATION macro is defined in this project (a second copy of the same
# functions would violate the one-definition rule). Their headers are included
# as system headers so that their warnings do not trip -Werror.
find_package(TinyGLTF REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

file(GLOB BM_SCENE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(bm_scene STATIC ${BM_SCENE_SOURCES})
target_include_directories(bm_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# tinyobjloader_double: OBJ numbers parsed as double, the precision of golden's types.
target_link_libraries(bm_scene PUBLIC bm_golden
                      PRIVATE TinyGLTF::TinyGLTF tinyobjloader::tinyobjloader_double
                              nlohmann_json::nlohmann_json PkgConfig::STB bm_warnings)
