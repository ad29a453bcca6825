// glTF scene traversal: nodes and their transforms, primitives, the camera and
// the lights, into an ImportedScene (what is read is documented in
// gltf_import.hpp).
#include "bm/scene/gltf_import.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <utility>

#include "bm/scene/import_error.hpp"
#include "geometry_builder.hpp"
#include "gltf_accessor.hpp"
#include "gltf_load.hpp"
#include "gltf_material.hpp"
#include "transform.hpp"

namespace bm::scene {

using golden::Vec3;

namespace {

constexpr double kPi = 3.14159265358979323846;

std::string indexed(const char* list, std::size_t i) {
  return std::string(list) + "[" + std::to_string(i) + "]";
}

bool all_finite(const std::vector<double>& values) {
  for (const double v : values) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

class GltfImporter {
 public:
  GltfImporter(const tinygltf::Model& model, const std::string& file, const ImportOptions& options)
      : model_(model), file_(file), options_(options), materials_(model, file, options) {}

  ImportedScene run();

 private:
  std::vector<int> root_nodes() const;
  Mat4 local_matrix(std::size_t node) const;
  void visit_node(std::size_t node, const Mat4& world);
  void import_primitive(std::size_t mesh, std::size_t primitive, const Mat4& world);
  int material_index(int gltf_material, const std::string& element);
  void read_camera(std::size_t node, int camera, const Mat4& world);
  void read_light(std::size_t node, const Mat4& world);
  void check_required_extensions() const;

  const tinygltf::Model& model_;
  std::string file_;
  ImportOptions options_;
  GltfMaterialReader materials_;
  ImportedScene scene_;
  int default_material_ = -1;
  std::vector<bool> visited_;
};

void GltfImporter::check_required_extensions() const {
  for (const std::string& name : model_.extensionsRequired) {
    if (name == "KHR_lights_punctual" || name.rfind("KHR_materials_", 0) == 0) continue;
    throw ImportError(file_, "extensionsRequired",
                      "extension '" + one_line(name, 100) + "' is not supported");
  }
}

std::vector<int> GltfImporter::root_nodes() const {
  const std::size_t node_count = model_.nodes.size();
  if (!model_.scenes.empty()) {
    std::size_t scene = 0;
    if (model_.defaultScene >= 0) {
      scene = static_cast<std::size_t>(model_.defaultScene);
      if (scene >= model_.scenes.size()) {
        throw ImportError(file_, "scene",
                          "scene " + std::to_string(scene) + " does not exist (" +
                              std::to_string(model_.scenes.size()) + " scenes)");
      }
    }
    for (const int n : model_.scenes[scene].nodes) {
      if (n < 0 || static_cast<std::size_t>(n) >= node_count) {
        throw ImportError(file_, indexed("scenes", scene),
                          "node " + std::to_string(n) + " does not exist (" +
                              std::to_string(node_count) + " nodes)");
      }
    }
    return model_.scenes[scene].nodes;
  }
  // No scenes: every node that is nobody's child, in index order.
  std::vector<bool> is_child(node_count, false);
  for (std::size_t i = 0; i < node_count; ++i) {
    for (const int c : model_.nodes[i].children) {
      if (c >= 0 && static_cast<std::size_t>(c) < node_count) {
        is_child[static_cast<std::size_t>(c)] = true;
      }
    }
  }
  std::vector<int> roots;
  for (std::size_t i = 0; i < node_count; ++i) {
    if (!is_child[i]) roots.push_back(static_cast<int>(i));
  }
  return roots;
}

Mat4 GltfImporter::local_matrix(std::size_t index) const {
  const tinygltf::Node& node = model_.nodes[index];
  const std::string element = indexed("nodes", index);
  if (!node.matrix.empty()) {
    if (node.matrix.size() != 16 || !all_finite(node.matrix)) {
      throw ImportError(file_, element, "matrix must be 16 finite numbers");
    }
    Mat4 m;
    for (std::size_t i = 0; i < 16; ++i) m.m[i] = node.matrix[i];
    return m;
  }
  Vec3 t{0, 0, 0};
  Vec3 s{1, 1, 1};
  std::array<double, 4> q{0, 0, 0, 1};
  if (!node.translation.empty()) {
    if (node.translation.size() != 3 || !all_finite(node.translation)) {
      throw ImportError(file_, element, "translation must be 3 finite numbers");
    }
    t = {node.translation[0], node.translation[1], node.translation[2]};
  }
  if (!node.scale.empty()) {
    if (node.scale.size() != 3 || !all_finite(node.scale)) {
      throw ImportError(file_, element, "scale must be 3 finite numbers");
    }
    s = {node.scale[0], node.scale[1], node.scale[2]};
  }
  if (!node.rotation.empty()) {
    if (node.rotation.size() != 4 || !all_finite(node.rotation)) {
      throw ImportError(file_, element, "rotation must be 4 finite numbers");
    }
    q = {node.rotation[0], node.rotation[1], node.rotation[2], node.rotation[3]};
    if (q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3] == 0.0) {
      throw ImportError(file_, element, "rotation is a zero quaternion");
    }
  }
  return trs(t, q, s);
}

int GltfImporter::material_index(int gltf_material, const std::string& element) {
  if (gltf_material < 0) {
    if (default_material_ < 0) {
      default_material_ = static_cast<int>(scene_.materials.size());
      scene_.materials.push_back(GltfMaterialReader::default_material());
    }
    return default_material_;
  }
  if (static_cast<std::size_t>(gltf_material) >= model_.materials.size()) {
    throw ImportError(file_, element,
                      "material " + std::to_string(gltf_material) + " does not exist (" +
                          std::to_string(model_.materials.size()) + " materials)");
  }
  return gltf_material;  // the file's materials come first, in order
}

void GltfImporter::import_primitive(std::size_t mesh, std::size_t index, const Mat4& world) {
  const tinygltf::Primitive& p = model_.meshes[mesh].primitives[index];
  const std::string element = indexed("meshes", mesh) + "." + indexed("primitives", index);
  const int mode = p.mode < 0 ? TINYGLTF_MODE_TRIANGLES : p.mode;
  switch (mode) {
    case TINYGLTF_MODE_POINTS:
      ++scene_.summary.skipped_point_primitives;
      return;
    case TINYGLTF_MODE_LINE:
    case TINYGLTF_MODE_LINE_LOOP:
    case TINYGLTF_MODE_LINE_STRIP:
      ++scene_.summary.skipped_line_primitives;
      return;
    case TINYGLTF_MODE_TRIANGLES:
    case TINYGLTF_MODE_TRIANGLE_STRIP:
    case TINYGLTF_MODE_TRIANGLE_FAN:
      break;
    default:
      throw ImportError(file_, element,
                        "mode " + std::to_string(mode) + " is not a glTF primitive mode");
  }
  const int material = material_index(p.material, element);
  const SceneMaterial& m = scene_.materials[static_cast<std::size_t>(material)];
  const int texcoord = m.bump ? m.bump->texcoord : 0;
  const std::string uv_name = "TEXCOORD_" + std::to_string(texcoord);

  AccessorUse use;
  use.file = file_;
  use.user = element;
  use.max_count = static_cast<std::size_t>(std::max<std::int64_t>(options_.max_triangles, 1)) * 3;
  auto attribute = [&](const std::string& name) {
    const auto it = p.attributes.find(name);
    return it == p.attributes.end() ? -1 : it->second;
  };
  const int position_accessor = attribute("POSITION");
  if (position_accessor < 0) throw ImportError(file_, element, "has no POSITION attribute");

  // The triangle limit first, from the counts alone, before any array is read.
  {
    use.semantic = p.indices >= 0 ? "indices" : "POSITION";
    const std::size_t count =
        accessor_count(model_, p.indices >= 0 ? p.indices : position_accessor, use);
    const std::size_t triangles =
        mode == TINYGLTF_MODE_TRIANGLES ? count / 3 : (count >= 3 ? count - 2 : 0);
    check_triangle_limit(
        scene_, static_cast<std::int64_t>(std::min<std::size_t>(triangles, std::size_t{1} << 40)),
        options_, ErrorPlace{file_, element});
  }

  PrimitiveGeometry g;
  use.semantic = "POSITION";
  use.type = TINYGLTF_TYPE_VEC3;
  for (const auto& e : read_float_accessor(model_, position_accessor, use)) {
    g.positions.push_back({e[0], e[1], e[2]});
  }
  const std::size_t n = g.positions.size();
  auto check_count = [&](std::size_t count, const std::string& semantic) {
    if (count != n) {
      throw ImportError(
          file_, element,
          semantic + " has " + std::to_string(count) + " elements, POSITION " + std::to_string(n));
    }
  };
  if (const int a = attribute("NORMAL"); a >= 0) {
    use.semantic = "NORMAL";
    const auto values = read_float_accessor(model_, a, use);
    check_count(values.size(), use.semantic);
    for (std::size_t i = 0; i < values.size(); ++i) {
      const Vec3 v{values[i][0], values[i][1], values[i][2]};
      if (!(golden::dot(v, v) > 0.0)) {
        throw ImportError(file_, indexed("accessors", static_cast<std::size_t>(a)),
                          "NORMAL element " + std::to_string(i) + " has zero length");
      }
      g.normals.push_back(golden::normalize(v));
    }
  }
  if (const int a = attribute(uv_name); a >= 0) {
    use.semantic = uv_name;
    use.type = TINYGLTF_TYPE_VEC2;
    use.allow_normalized_unsigned = true;
    const auto values = read_float_accessor(model_, a, use);
    check_count(values.size(), use.semantic);
    for (const auto& e : values) g.uvs.push_back({e[0], e[1]});
    use.allow_normalized_unsigned = false;
  } else if (m.bump) {
    throw ImportError(file_, element,
                      "its material " + m.name + " has a normal texture on " + uv_name +
                          ", but the primitive has no " + uv_name + " attribute");
  }
  if (const int a = attribute("TANGENT"); a >= 0) {
    use.semantic = "TANGENT";
    use.type = TINYGLTF_TYPE_VEC4;
    const auto values = read_float_accessor(model_, a, use);
    check_count(values.size(), use.semantic);
    for (std::size_t i = 0; i < values.size(); ++i) {
      const auto& e = values[i];
      if (!(e[0] * e[0] + e[1] * e[1] + e[2] * e[2] > 0.0) || e[3] == 0.0) {
        throw ImportError(file_, indexed("accessors", static_cast<std::size_t>(a)),
                          "TANGENT element " + std::to_string(i) +
                              " has a zero xyz or a zero w (w must be +1 or -1)");
      }
      const double len = std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
      g.tangents.push_back({e[0] / len, e[1] / len, e[2] / len, e[3]});
    }
  }

  std::vector<std::uint32_t> order;
  if (p.indices >= 0) {
    use.semantic = "indices";
    use.type = TINYGLTF_TYPE_SCALAR;
    order = read_index_accessor(model_, p.indices, use, n);
  } else {
    order.resize(n);
    for (std::size_t i = 0; i < n; ++i) order[i] = static_cast<std::uint32_t>(i);
  }
  const ErrorPlace place{file_, element};
  const std::size_t count = order.size();
  auto tri = [&](std::size_t a, std::size_t b, std::size_t c) {
    g.triangles.push_back(
        {static_cast<int>(order[a]), static_cast<int>(order[b]), static_cast<int>(order[c])});
  };
  if (mode == TINYGLTF_MODE_TRIANGLES) {
    if (count % 3 != 0) {
      throw ImportError(file_, element,
                        std::to_string(count) + " vertices do not make whole triangles");
    }
    check_triangle_limit(scene_, static_cast<std::int64_t>(count / 3), options_, place);
    for (std::size_t i = 0; i + 2 < count; i += 3) tri(i, i + 1, i + 2);
  } else if (count >= 3) {
    check_triangle_limit(scene_, static_cast<std::int64_t>(count - 2), options_, place);
    for (std::size_t i = 0; i + 2 < count; ++i) {
      if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
        // The specification's order keeps every strip triangle counter-clockwise.
        tri(i, i + 1 + i % 2, i + 2 - i % 2);
      } else {
        tri(i + 1, i + 2, 0);
      }
    }
  }
  append_primitive(scene_, std::move(g), world, material, options_, place);
}

void GltfImporter::read_camera(std::size_t node, int camera, const Mat4& world) {
  if (camera < 0) return;
  if (static_cast<std::size_t>(camera) >= model_.cameras.size()) {
    throw ImportError(file_, indexed("nodes", node),
                      "camera " + std::to_string(camera) + " does not exist (" +
                          std::to_string(model_.cameras.size()) + " cameras)");
  }
  if (scene_.camera) return;  // the first one met is the scene's
  const tinygltf::Camera& c = model_.cameras[static_cast<std::size_t>(camera)];
  const std::string element = indexed("cameras", static_cast<std::size_t>(camera));
  SceneCamera out;
  out.name = c.name.empty() ? element : c.name;
  out.node = static_cast<int>(node);
  golden::Camera& g = out.camera;
  const Vec3 eye = transform_point(world, {0, 0, 0});
  const Vec3 forward = transform_direction(world, {0, 0, -1});
  const Vec3 up = transform_direction(world, {0, 1, 0});
  if (!golden::is_finite(eye) || !(golden::length(forward) > 0.0) || !(golden::length(up) > 0.0) ||
      !(golden::length(golden::cross(forward, up)) > 0.0)) {
    throw ImportError(file_, indexed("nodes", node),
                      "the camera's transform is singular (no view direction)");
  }
  g.eye = eye;
  g.target = eye + golden::normalize(forward);
  g.up = golden::normalize(up);
  if (c.type == "perspective") {
    const auto& p = c.perspective;
    if (!(p.yfov > 0.0 && p.yfov < kPi) || !(p.znear > 0.0) || !std::isfinite(p.znear) ||
        !std::isfinite(p.zfar) || (p.zfar != 0.0 && !(p.zfar > p.znear)) ||
        !std::isfinite(p.aspectRatio) || p.aspectRatio < 0.0) {
      throw ImportError(file_, element,
                        "perspective needs 0 < yfov < pi, znear > 0, zfar > znear (or absent), "
                        "aspectRatio > 0 (or absent)");
    }
    g.orthographic = false;
    g.fov_y_degrees = p.yfov * 180.0 / kPi;
    g.near_plane = p.znear;
    g.far_plane = p.zfar;
    out.infinite_far = p.zfar == 0.0;
    if (p.aspectRatio > 0.0) out.aspect_ratio = p.aspectRatio;
  } else if (c.type == "orthographic") {
    const auto& o = c.orthographic;
    if (!(o.xmag != 0.0) || !(o.ymag != 0.0) || !std::isfinite(o.xmag) || !std::isfinite(o.ymag) ||
        !(o.znear >= 0.0) || !(o.zfar > o.znear) || !std::isfinite(o.zfar)) {
      throw ImportError(file_, element,
                        "orthographic needs xmag and ymag not zero, znear >= 0, zfar > znear");
    }
    g.orthographic = true;
    g.half_height = std::abs(o.ymag);
    g.near_plane = o.znear;
    g.far_plane = o.zfar;
    out.xmag = std::abs(o.xmag);
    out.ymag = std::abs(o.ymag);
  } else {
    throw ImportError(file_, element,
                      "type '" + one_line(c.type, 50) + "' is not perspective or orthographic");
  }
  scene_.camera = out;
}

void GltfImporter::read_light(std::size_t node, const Mat4& world) {
  const auto ext = model_.nodes[node].extensions.find("KHR_lights_punctual");
  if (ext == model_.nodes[node].extensions.end()) return;
  const std::string element = indexed("nodes", node) + ".extensions.KHR_lights_punctual";
  const tinygltf::Value& light_ref = ext->second.Get("light");
  if (!light_ref.IsInt()) throw ImportError(file_, element, "light is not an integer");
  const int index = light_ref.GetNumberAsInt();
  if (index < 0 || static_cast<std::size_t>(index) >= model_.lights.size()) {
    throw ImportError(file_, element,
                      "light " + std::to_string(index) + " does not exist (" +
                          std::to_string(model_.lights.size()) + " lights)");
  }
  const tinygltf::Light& l = model_.lights[static_cast<std::size_t>(index)];
  const std::string light_element =
      "extensions.KHR_lights_punctual.lights[" + std::to_string(index) + "]";
  SceneLight out;
  out.name = l.name.empty() ? light_element : l.name;
  if (!l.color.empty()) {
    if (l.color.size() != 3 || !all_finite(l.color)) {
      throw ImportError(file_, light_element, "color must be 3 finite numbers");
    }
    out.color = {l.color[0], l.color[1], l.color[2]};
  }
  if (!std::isfinite(l.intensity) || l.intensity < 0.0 || !std::isfinite(l.range) ||
      l.range < 0.0) {
    throw ImportError(file_, light_element, "intensity and range must be finite and >= 0");
  }
  out.intensity = l.intensity;
  out.range = l.range;
  if (l.type == "spot") {
    ++scene_.summary.skipped_spot_lights;
    return;
  }
  if (l.type == "directional") {
    const Vec3 towards = transform_direction(world, {0, 0, 1});
    if (!(golden::length(towards) > 0.0) || !golden::is_finite(towards)) {
      throw ImportError(file_, indexed("nodes", node),
                        "the light's transform is singular (no direction)");
    }
    out.light = golden::directional_light(golden::normalize(towards));
  } else if (l.type == "point") {
    out.light = golden::point_light(transform_point(world, {0, 0, 0}));
  } else {
    throw ImportError(file_, light_element,
                      "type '" + one_line(l.type, 50) + "' is not directional, point or spot");
  }
  scene_.lights.push_back(out);
}

void GltfImporter::visit_node(std::size_t root, const Mat4& parent) {
  // Depth first without recursion, so that a deep hierarchy cannot exhaust
  // the stack; a node reached a second time means a cycle or two parents.
  std::vector<std::pair<std::size_t, Mat4>> stack{{root, parent}};
  while (!stack.empty()) {
    auto [index, parent_world] = stack.back();
    stack.pop_back();
    if (visited_[index]) {
      throw ImportError(file_, indexed("nodes", index),
                        "is reached twice from the scene's roots (glTF nodes form trees: a "
                        "cycle, or a node with two parents)");
    }
    visited_[index] = true;
    const tinygltf::Node& node = model_.nodes[index];
    const Mat4 world = parent_world * local_matrix(index);
    read_camera(index, node.camera, world);
    read_light(index, world);
    if (node.mesh >= 0) {
      if (static_cast<std::size_t>(node.mesh) >= model_.meshes.size()) {
        throw ImportError(file_, indexed("nodes", index),
                          "mesh " + std::to_string(node.mesh) + " does not exist (" +
                              std::to_string(model_.meshes.size()) + " meshes)");
      }
      ++scene_.summary.meshes;
      const auto mesh = static_cast<std::size_t>(node.mesh);
      for (std::size_t p = 0; p < model_.meshes[mesh].primitives.size(); ++p) {
        import_primitive(mesh, p, world);
      }
    }
    for (auto c = node.children.rbegin(); c != node.children.rend(); ++c) {
      if (*c < 0 || static_cast<std::size_t>(*c) >= model_.nodes.size()) {
        throw ImportError(file_, indexed("nodes", index),
                          "child " + std::to_string(*c) + " does not exist (" +
                              std::to_string(model_.nodes.size()) + " nodes)");
      }
      stack.emplace_back(static_cast<std::size_t>(*c), world);
    }
  }
}

ImportedScene GltfImporter::run() {
  check_required_extensions();
  for (std::size_t i = 0; i < model_.materials.size(); ++i) {
    scene_.materials.push_back(materials_.read(static_cast<int>(i)));
  }
  visited_.assign(model_.nodes.size(), false);
  for (const int root : root_nodes()) visit_node(static_cast<std::size_t>(root), Mat4{});
  scene_.summary.textures_loaded = materials_.textures_loaded();
  finish_summary(scene_);
  if (scene_.camera && scene_.camera->infinite_far) {
    golden::Camera& c = scene_.camera->camera;
    const double reach =
        golden::length(c.eye - scene_.summary.bounds_centre) + scene_.summary.bounds_radius;
    c.far_plane = std::max(2.0 * reach, 2.0 * c.near_plane);
  }
  return std::move(scene_);
}

}  // namespace

ImportedScene import_gltf(const std::string& path, const ImportOptions& options) {
  std::string extension = std::filesystem::path(path).extension().string();
  for (char& ch : extension) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  const tinygltf::Model model = load_gltf_model(path, extension == ".glb", options);
  return GltfImporter(model, path, options).run();
}

}  // namespace bm::scene
