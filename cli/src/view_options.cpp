#include "bm/cli/view_options.hpp"

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <sstream>

#include "bm/cli/option_values.hpp"
#include "bm/golden/error.hpp"
#include "bm/golden/mesh.hpp"

namespace bm::cli {

void add_view_options(CLI::App& command, ViewOptions& v) {
  command
      .add_option("--depth", v.depth,
                  "Depth test: early (only each pixel's nearest fragment is shaded), late "
                  "(every fragment is shaded, the nearest written) or none (every fragment "
                  "shaded and written, the last drawn wins); the summary gives the overdraw")
      ->check(CLI::IsMember({"early", "late", "none"}))
      ->capture_default_str();
  command.add_option("--camera", v.camera,
                     "Camera eye,target,up[,fov]: nine numbers in world space, and a vertical "
                     "field of view in degrees for a perspective view (without it the scene "
                     "camera's projection stays); near and far enclose the scene");
  command
      .add_option("--frames", v.frames,
                  "Frames along a camera path orbiting the scene's centre (--orbit); images "
                  "are numbered, out/frame.png -> out/frame_0007.png")
      ->check(CLI::Range(1, kMaxFrames))
      ->capture_default_str();
  command.add_option("--orbit", v.orbit,
                     "Degrees the camera turns about the scene's centre (around its up axis) "
                     "over the frames; frame k is turned k * DEGREES / frames (default 360)");
}

golden::DepthTest depth_test(const ViewOptions& v) { return *golden::parse_depth_test(v.depth); }

namespace {

golden::Camera given_camera(const golden::Scene& scene, const std::string& text,
                            const golden::BoundingSphere& bounds) {
  const std::vector<double> x = parse_number_list("--camera", text);
  if (x.size() != 9 && x.size() != 10) {
    throw UsageError("--camera: expected eye,target,up[,fov]: 9 or 10 numbers, got " +
                     std::to_string(x.size()) + " in '" + text + "'");
  }
  golden::Camera c = scene.camera;
  c.eye = {x[0], x[1], x[2]};
  c.target = {x[3], x[4], x[5]};
  c.up = {x[6], x[7], x[8]};
  if (x.size() == 10) {
    c.orthographic = false;
    c.fov_y_degrees = x[9];
  }
  const double d = golden::length(c.eye - bounds.centre);
  c.far_plane = 1.01 * (d + bounds.radius);
  c.near_plane = d > bounds.radius ? 0.5 * (d - bounds.radius) : 1e-4 * c.far_plane;
  if (!(c.far_plane > 0.0)) c.far_plane = 1.0;
  if (!(c.near_plane > 0.0)) c.near_plane = 1e-4 * c.far_plane;
  try {
    golden::validate(c);
  } catch (const golden::InputError& e) {
    throw UsageError(std::string("--camera: ") + e.what());
  }
  return c;
}

}  // namespace

std::vector<golden::Camera> frame_cameras(const golden::Scene& scene, const ViewOptions& v) {
  if (v.frames < 1 || v.frames > kMaxFrames) {
    throw UsageError("--frames: " + std::to_string(v.frames) + " is outside [1, " +
                     std::to_string(kMaxFrames) + "]");
  }
  if (!v.orbit.empty() && v.frames == 1) {
    throw UsageError("--orbit: needs --frames N with N > 1");
  }
  const double degrees = v.orbit.empty() ? 360.0 : parse_number("--orbit", v.orbit);
  const golden::BoundingSphere bounds = golden::bounding_sphere(scene.mesh);
  const golden::Camera first =
      v.camera.empty() ? scene.camera : given_camera(scene, v.camera, bounds);
  std::vector<golden::Camera> out;
  out.reserve(static_cast<std::size_t>(v.frames));
  for (int k = 0; k < v.frames; ++k) {
    out.push_back(golden::orbit(first, bounds.centre, degrees * k / v.frames));
  }
  return out;
}

std::string frame_path(const std::string& path, int frame, int frames) {
  if (frames <= 1) return path;
  char tag[16];
  std::snprintf(tag, sizeof tag, "_%04d", frame);
  const std::size_t slash = path.find_last_of('/');
  const std::size_t dot = path.find_last_of('.');
  const bool has_extension = dot != std::string::npos && (slash == std::string::npos || dot > slash);
  return has_extension ? path.substr(0, dot) + tag + path.substr(dot) : path + tag;
}

std::string frame_label(int frame, int frames) {
  return frames <= 1 ? "" : " frame " + std::to_string(frame) + "/" + std::to_string(frames);
}

std::string describe_visibility(const golden::RasterStats& s, golden::DepthTest depth) {
  std::ostringstream out;
  out << "depth " << golden::to_string(depth) << ": " << s.fragments << " fragments rasterized, "
      << s.shaded << " shaded, " << s.covered << " pixels covered, overdraw " << std::fixed
      << std::setprecision(3) << golden::overdraw(s) << ", " << s.shaded - s.written
      << " shaded and not written; " << s.culled << " back faces culled, " << s.back_faces
      << " drawn";
  return out.str();
}

}  // namespace bm::cli
