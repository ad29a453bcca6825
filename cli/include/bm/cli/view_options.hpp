#pragma once
// How a scene is viewed, shared by render, simulate and regress: the depth
// test, a camera that replaces the scene's, and a camera path of several
// frames orbiting the scene's centre.
#include <string>
#include <vector>

#include "bm/golden/camera.hpp"
#include "bm/golden/fragment_stream.hpp"
#include "bm/golden/scene.hpp"

namespace CLI {
class App;
}  // namespace CLI

namespace bm::cli {

struct ViewOptions {
  std::string depth = "early";  // early, late or none
  std::string camera;           // eye,target,up[,fov]; empty: the scene's
  int frames = 1;
  std::string orbit;  // degrees swept over the frames; empty: 360 with frames > 1
};

inline constexpr int kMaxFrames = 10000;

// Registers --depth, --camera, --frames and --orbit.
void add_view_options(CLI::App& command, ViewOptions& view);

// The depth test --depth names (checked by add_view_options).
golden::DepthTest depth_test(const ViewOptions& view);

// The camera of every frame, checked (UsageError names the option): the
// scene's, or --camera's, turned for frame k by k * orbit / frames degrees
// about the axis through the centre of the mesh's bounding sphere along the
// camera's up. --camera keeps the scene camera's projection unless a field of
// view is given (then perspective), and sets near and far to enclose the
// bounding sphere: far = 1.01 (d + r), near = (d - r) / 2 when the eye is
// outside it, else far / 10^4 (d the eye's distance from the centre, r the
// radius).
std::vector<golden::Camera> frame_cameras(const golden::Scene& scene, const ViewOptions& view);

// With more than one frame, frame k's file: "_NNNN" (four digits, from 0)
// before the extension, out/frame.png -> out/frame_0007.png; the path itself
// for a single frame.
std::string frame_path(const std::string& path, int frame, int frames);

// "" for a single frame, else " frame k/N" for messages.
std::string frame_label(int frame, int frames);

// One line on what the depth test did: the fragments rasterized and shaded,
// the pixels covered, the overdraw factor, the fragments shaded but not
// written, and the back faces culled and drawn.
std::string describe_visibility(const golden::RasterStats& s, golden::DepthTest depth);

}  // namespace bm::cli
