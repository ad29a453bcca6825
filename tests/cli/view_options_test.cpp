// The view options: numbered frame files, the cameras of an orbit, and
// --camera's checks.
#include "bm/cli/view_options.hpp"

#include <gtest/gtest.h>

#include "bm/cli/option_values.hpp"

namespace bm::cli {
namespace {

TEST(FramePath, NumbersFramesBeforeTheExtension) {
  EXPECT_EQ(frame_path("out/frame.png", 7, 8), "out/frame_0007.png");
  EXPECT_EQ(frame_path("a.b/frame", 12, 20), "a.b/frame_0012");
  EXPECT_EQ(frame_path("render.pfm", 0, 1), "render.pfm");
  EXPECT_EQ(frame_label(0, 1), "");
  EXPECT_EQ(frame_label(3, 8), " frame 3/8");
}

// The sphere scene's camera at (0, -6, 3), up +z, centre the origin: a
// quarter turn over the path moves frame k by 90 k / 4 degrees
// counter-clockwise seen from +z.
TEST(FrameCameras, OrbitTheSceneCentreAboutTheCameraUp) {
  const golden::Scene scene = golden::make_scene(golden::SceneKind::kSphere, 8, 8);
  ViewOptions v;
  v.frames = 4;
  v.orbit = "360";
  const std::vector<golden::Camera> c = frame_cameras(scene, v);
  ASSERT_EQ(c.size(), 4u);
  EXPECT_NEAR(c[0].eye.x, 0.0, 1e-12);
  EXPECT_NEAR(c[0].eye.y, -6.0, 1e-12);
  EXPECT_NEAR(c[1].eye.x, 6.0, 1e-9);  // 90 degrees: -y turns to +x
  EXPECT_NEAR(c[1].eye.y, 0.0, 1e-9);
  EXPECT_NEAR(c[1].eye.z, 3.0, 1e-12);
  EXPECT_NEAR(c[2].eye.y, 6.0, 1e-9);
  EXPECT_NEAR(c[3].eye.x, -6.0, 1e-9);
  for (const golden::Camera& k : c) {
    EXPECT_NEAR(golden::length(k.target), 0.0, 1e-9);
    EXPECT_EQ(k.up.z, 1.0);
  }
}

TEST(FrameCameras, CameraOptionReplacesTheViewAndEnclosesTheScene) {
  const golden::Scene scene = golden::make_scene(golden::SceneKind::kSphere, 8, 8);
  ViewOptions v;
  v.camera = "10,0,0,0,0,0,0,0,1,30";
  const golden::Camera c = frame_cameras(scene, v).front();
  EXPECT_EQ(c.eye.x, 10.0);
  EXPECT_FALSE(c.orthographic);
  EXPECT_EQ(c.fov_y_degrees, 30.0);
  // The sphere of radius 1.5 lies between 8.5 and 11.5 from the eye.
  EXPECT_LT(c.near_plane, 8.5);
  EXPECT_GT(c.far_plane, 11.5);
}

TEST(FrameCameras, BadViewsAreUsageErrors) {
  const golden::Scene scene = golden::make_scene(golden::SceneKind::kSphere, 8, 8);
  ViewOptions v;
  v.camera = "1,2,3";
  EXPECT_THROW(frame_cameras(scene, v), UsageError);
  v.camera = "0,0,0,0,0,0,0,0,1";  // eye == target
  EXPECT_THROW(frame_cameras(scene, v), UsageError);
  v.camera = "0,-5,0,0,0,0,0,0,1,180";  // no such field of view
  EXPECT_THROW(frame_cameras(scene, v), UsageError);
  v.camera.clear();
  v.orbit = "90";  // one frame
  EXPECT_THROW(frame_cameras(scene, v), UsageError);
  v.frames = 3;
  v.orbit = "nan";
  EXPECT_THROW(frame_cameras(scene, v), UsageError);
}

}  // namespace
}  // namespace bm::cli
