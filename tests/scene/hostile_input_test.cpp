// Hostile input: systematically corrupted .glb and .obj files must end in a
// scene or an ImportError, never in a crash or another exception. (Run under
// the sanitizers, this is also the check that nothing reads out of bounds.)
#include <gtest/gtest.h>

#include "bm/scene/import_error.hpp"
#include "bm/scene/import_scene.hpp"
#include "gltf_fixture.hpp"

namespace bm::scene {
namespace {

using testing::TempDir;

enum class Outcome { kImported, kRefused, kOther };

// Imports `bytes` as `name`: a scene, an ImportError, or anything else.
Outcome import_bytes(const TempDir& dir, const std::string& name,
                     const std::vector<unsigned char>& bytes) {
  const std::string path = dir.write(name, bytes);
  try {
    import_scene(path);
  } catch (const ImportError&) {
    return Outcome::kRefused;
  } catch (...) {
    return Outcome::kOther;
  }
  return Outcome::kImported;
}

TEST(HostileInput, CorruptedGlbBytes) {
  TempDir dir;
  testing::Bytes bin = testing::quad_buffer();
  nlohmann::json j = testing::quad_gltf();
  j["buffers"][0] = {{"byteLength", bin.size()}};
  j["images"] = nlohmann::json::array();
  j["textures"] = nlohmann::json::array();
  j["materials"][0].erase("normalTexture");
  const std::vector<unsigned char> good = testing::glb_bytes(j.dump(), bin.data());
  ASSERT_EQ(import_bytes(dir, "good.glb", good), Outcome::kImported);
  // Every 2nd byte of the binary chunk and every 7th of the header and JSON,
  // set to values that break numbers, structure and indices.
  int refused = 0;
  for (std::size_t i = 0; i < good.size(); ++i) {
    const bool in_json = i < good.size() - bin.size();
    if (i % (in_json ? 7 : 2) != 0) continue;
    for (const int value : {0xff, static_cast<int>('9')}) {
      std::vector<unsigned char> bad = good;
      bad[i] = static_cast<unsigned char>(value);
      const Outcome outcome = import_bytes(dir, "bad.glb", bad);
      ASSERT_NE(outcome, Outcome::kOther) << "byte " << i << " = " << value;
      refused += outcome == Outcome::kRefused ? 1 : 0;
    }
  }
  EXPECT_GT(refused, 0);  // the sweep did reach the error paths
}

TEST(HostileInput, CorruptedObjText) {
  TempDir dir;
  const std::string good =
      "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\n"
      "f 1/1/1 2/2/1 3/3/1 4/4/1\nf -4/-4/-1 -3/-3/-1 -2/-2/-1\n";
  for (std::size_t i = 0; i < good.size(); ++i) {
    for (const char value : {'-', '9'}) {
      std::string bad = good;
      bad[i] = value;
      ASSERT_NE(import_bytes(dir, "bad.obj", {bad.begin(), bad.end()}), Outcome::kOther)
          << "char " << i << " = " << int(value);
    }
  }
}

}  // namespace
}  // namespace bm::scene
