// import_scene's choice of reader by extension.
#include <gtest/gtest.h>

#include "bm/scene/import_error.hpp"
#include "bm/scene/import_scene.hpp"

namespace bm::scene {
namespace {

TEST(ImportScene, RefusesAnUnknownExtensionByName) {
  try {
    import_scene("models/teapot.fbx");
    FAIL() << "no error";
  } catch (const ImportError& e) {
    EXPECT_STREQ(e.what(),
                 "models/teapot.fbx: extension '.fbx' is not a scene format (.gltf, .glb or .obj)");
  }
}

TEST(ImportScene, RefusesAFileWithoutExtension) {
  try {
    import_scene("scene");
    FAIL() << "no error";
  } catch (const ImportError& e) {
    EXPECT_STREQ(e.what(), "scene: no file extension; scenes are .gltf, .glb or .obj");
  }
}

TEST(ImportScene, ImportErrorIsAnInputError) {
  EXPECT_THROW(import_scene("x.ply"), golden::InputError);
}

}  // namespace
}  // namespace bm::scene
