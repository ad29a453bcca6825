#include "bm/golden/fragment_stream.hpp"

#include "bm/golden/error.hpp"

namespace bm::golden {

std::vector<VertexInput> vertex_inputs(const Scene& scene, const Light& light, int width,
                                       int height) {
  if (width < 1 || height < 1) throw InputError("image size must be at least 1x1");
  validate(scene.camera);
  const std::vector<Frame> frames = vertex_frames(scene.mesh);
  const double aspect = static_cast<double>(width) / height;
  std::vector<VertexInput> out(scene.mesh.vertices.size());
  for (std::size_t k = 0; k < out.size(); ++k) {
    const Vec3 p = scene.mesh.vertices[k].p;
    const Vec3 l = light_direction(light, p);
    out[k] = {project(scene.camera, aspect, p), frames[k], l,
              half_vector(l, direction_to_eye(scene.camera, p))};
  }
  return out;
}

void for_each_visible_fragment(const Scene& scene, const std::vector<VertexInput>& vertices,
                               int width, int height, RasterStats& stats,
                               const std::function<void(int, const Fragment&)>& visit) {
  DepthBuffer depth(width, height);
  const auto& triangles = scene.mesh.triangles;
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const auto& tri = triangles[t];
    const int index = static_cast<int>(t);
    rasterize_triangle({vertices[tri[0]].clip, vertices[tri[1]].clip, vertices[tri[2]].clip}, width,
                       height, CullMode::kBack, stats, [&](const Fragment& f) {
                         if (depth.test_and_set(f.x, f.y, f.depth)) visit(index, f);
                       });
  }
}

}  // namespace bm::golden
