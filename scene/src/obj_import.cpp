// Wavefront OBJ/MTL import through tinyobjloader (what is read is documented in
// obj_import.hpp). tinyobjloader is Debian's shared library with its
// implementation inside, so TINYOBJLOADER_IMPLEMENTATION is defined nowhere
// here; the double-precision build (TINYOBJLOADER_USE_DOUBLE, set by its CMake
// target) is the one linked.
#include "bm/scene/obj_import.hpp"

#include <tiny_obj_loader.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <tuple>

#include "bm/scene/import_error.hpp"
#include "bm/scene/texture_image.hpp"
#include "geometry_builder.hpp"
#include "obj_scan.hpp"
#include "scene_paths.hpp"

namespace bm::scene {

namespace fs = std::filesystem;
using golden::Vec3;

namespace {

// Reads each `mtllib` through resolve_reference, so MTL files obey the same
// folder rule as everything else, and remembers which file each material
// came from. Errors are kept and rethrown after tinyobjloader returns.
class MtlReader : public tinyobj::MaterialReader {
 public:
  MtlReader(fs::path folder, std::string obj_file, const ImportOptions& options)
      : folder_(std::move(folder)), obj_file_(std::move(obj_file)), options_(options) {}

  bool operator()(const std::string& name, std::vector<tinyobj::material_t>* materials,
                  std::map<std::string, int>* names, std::string* warn, std::string* err) override {
    if (error_) return false;
    try {
      const fs::path path =
          resolve_reference(folder_, name, options_.allow_outside_paths, obj_file_,
                            "mtllib '" + one_line(name, 100) + "'", "mtllib");
      std::ifstream in(path);
      if (!in) {
        throw ImportError(obj_file_, "mtllib '" + one_line(name, 100) + "'",
                          "cannot open " + path.string());
      }
      const std::size_t before = materials->size();
      std::string mtl_warn;
      std::string mtl_err;
      tinyobj::LoadMtl(names, materials, &in, &mtl_warn, &mtl_err);
      if (!mtl_err.empty()) throw ImportError(path.string(), "", one_line(mtl_err));
      for (std::size_t i = before; i < materials->size(); ++i) {
        source_.push_back(path.string());
      }
      (void)warn;
      (void)err;
      return true;
    } catch (const ImportError& e) {
      error_ = e;
      return false;
    }
  }

  const std::optional<ImportError>& error() const { return error_; }
  const std::string& source_of(std::size_t material) const { return source_.at(material); }

 private:
  fs::path folder_;
  std::string obj_file_;
  ImportOptions options_;
  std::vector<std::string> source_;
  std::optional<ImportError> error_;
};

TextureImage load_texture(const fs::path& mtl_folder, const std::string& name,
                          const std::string& mtl_file, const std::string& element,
                          const ImportOptions& options) {
  const fs::path path = resolve_reference(mtl_folder, name, options.allow_outside_paths, mtl_file,
                                          element, "texture");
  return decode_texture_image(read_whole_file(path, mtl_file, element), mtl_file,
                              element + " '" + one_line(name, 100) + "'", options);
}

SceneMaterial convert_material(const tinyobj::material_t& m, const std::string& mtl_file,
                               const ImportOptions& options, int* textures_loaded) {
  const std::string element = "newmtl " + one_line(m.name, 100);
  const double ns = m.shininess;
  if (!std::isfinite(ns) || ns < 0.0) {
    throw ImportError(mtl_file, element, "Ns must be a finite number >= 0");
  }
  for (const double k : m.specular) {
    if (!std::isfinite(k) || k < 0.0) {
      throw ImportError(mtl_file, element, "Ks must be finite numbers >= 0");
    }
  }
  SceneMaterial out;
  out.name = m.name;
  out.shading.ambient = 0.0;
  out.shading.shininess = std::clamp(ns, 1.0, 1024.0);
  out.shading.specular = (m.specular[0] + m.specular[1] + m.specular[2]) / 3.0;
  const fs::path folder = folder_of(mtl_file);
  const bool has_norm = !m.normal_texname.empty();
  const bool has_bump = !m.bump_texname.empty();
  if (!has_norm && !has_bump) return out;
  const std::string& name = has_norm ? m.normal_texname : m.bump_texname;
  const tinyobj::texture_option_t& option = has_norm ? m.normal_texopt : m.bump_texopt;
  const std::string map_element = element + ": " + (has_norm ? "norm" : "map_Bump");
  BumpMap bump;
  bump.image = load_texture(folder, name, mtl_file, map_element, options);
  ++*textures_loaded;
  bump.kind = bump.image.channels >= 3 ? BumpKind::kNormal : BumpKind::kHeight;
  if (has_norm && bump.kind != BumpKind::kNormal) {
    throw ImportError(mtl_file, map_element,
                      "'" + one_line(name, 100) + "' has " + std::to_string(bump.image.channels) +
                          " channel(s); a normal map must be RGB or RGBA");
  }
  bump.scale = option.bump_multiplier;
  if (!std::isfinite(bump.scale)) throw ImportError(mtl_file, map_element, "-bm is not finite");
  bump.wrap_s = bump.wrap_t = option.clamp ? TextureWrap::kClampToEdge : TextureWrap::kRepeat;
  bump.source = (folder / name).string();
  out.bump = std::move(bump);
  return out;
}

class ObjImporter {
 public:
  ObjImporter(std::string file, const ImportOptions& options)
      : file_(std::move(file)), options_(options) {}

  ImportedScene run();

 private:
  void import_shape(const tinyobj::shape_t& shape);
  void import_run(const tinyobj::shape_t& shape, std::size_t first_face, std::size_t end_face,
                  const std::vector<std::size_t>& face_offset, const std::vector<Vec3>& computed,
                  int material);
  int material_of(int id);

  std::string file_;
  ImportOptions options_;
  ObjScan scan_;
  tinyobj::attrib_t attrib_;
  std::vector<tinyobj::material_t> obj_materials_;
  ImportedScene scene_;
  std::size_t faces_seen_ = 0;  // faces of earlier shapes: the index into scan_.face_lines
  int default_material_ = -1;
};

int ObjImporter::material_of(int id) {
  if (id >= 0 && static_cast<std::size_t>(id) < obj_materials_.size()) return id;
  if (default_material_ < 0) {
    default_material_ = static_cast<int>(scene_.materials.size());
    SceneMaterial m;
    m.name = "default";
    m.shading.ambient = 0.0;
    m.shading.specular = 0.0;
    m.shading.shininess = 1.0;
    scene_.materials.push_back(m);
  }
  return default_material_;
}

Vec3 position(const tinyobj::attrib_t& a, int index) {
  const auto i = static_cast<std::size_t>(index) * 3;
  return {a.vertices[i], a.vertices[i + 1], a.vertices[i + 2]};
}

void ObjImporter::import_run(const tinyobj::shape_t& shape, std::size_t first_face,
                             std::size_t end_face, const std::vector<std::size_t>& face_offset,
                             const std::vector<Vec3>& computed, int material) {
  const tinyobj::mesh_t& mesh = shape.mesh;
  const SceneMaterial& m = scene_.materials[static_cast<std::size_t>(material)];
  PrimitiveGeometry g;
  std::map<std::tuple<int, int, int>, int> vertex_of;
  bool any_uv = false;
  bool any_computed = false;
  std::vector<Vec3> normals;
  std::vector<golden::Vec2> uvs;
  for (std::size_t f = first_face; f < end_face; ++f) {
    const std::size_t n = mesh.num_face_vertices[f];
    const std::size_t base = face_offset[f];
    bool face_has_normals = true;
    bool face_has_uvs = true;
    for (std::size_t c = 0; c < n; ++c) {
      face_has_normals = face_has_normals && mesh.indices[base + c].normal_index >= 0;
      face_has_uvs = face_has_uvs && mesh.indices[base + c].texcoord_index >= 0;
    }
    if (m.bump && !face_has_uvs) {
      throw ImportError(
          file_, "line " + std::to_string(scan_.face_lines[faces_seen_ + f]),
          "the face has no texture coordinates, but its material " + m.name + " has a bump map");
    }
    any_uv = any_uv || face_has_uvs;
    any_computed = any_computed || !face_has_normals;
    std::vector<int> corner(n);
    for (std::size_t c = 0; c < n; ++c) {
      const tinyobj::index_t& idx = mesh.indices[base + c];
      const int vn = face_has_normals ? idx.normal_index : -1;
      const int vt = face_has_uvs ? idx.texcoord_index : -1;
      const auto key = std::make_tuple(idx.vertex_index, vt, vn);
      auto found = vertex_of.find(key);
      if (found == vertex_of.end()) {
        found = vertex_of.emplace(key, static_cast<int>(g.positions.size())).first;
        g.positions.push_back(position(attrib_, idx.vertex_index));
        Vec3 normal{0, 0, 1};
        if (vn >= 0) {
          const auto i = static_cast<std::size_t>(vn) * 3;
          normal = {attrib_.normals[i], attrib_.normals[i + 1], attrib_.normals[i + 2]};
        } else {
          normal = computed[static_cast<std::size_t>(idx.vertex_index)];
        }
        const double len = golden::length(normal);
        // Zero only for a position whose faces all have zero area: those
        // triangles are dropped, and so is the vertex.
        normals.push_back(len > 0.0 ? normal / len : Vec3{0, 0, 1});
        golden::Vec2 uv{0, 0};
        if (vt >= 0) {
          const auto i = static_cast<std::size_t>(vt) * 2;
          uv = {attrib_.texcoords[i], 1.0 - attrib_.texcoords[i + 1]};
        }
        uvs.push_back(uv);
      }
      corner[c] = found->second;
    }
    for (std::size_t c = 1; c + 1 < n; ++c)
      g.triangles.push_back({corner[0], corner[c], corner[c + 1]});
  }
  g.normals = std::move(normals);
  if (any_uv) g.uvs = std::move(uvs);
  if (any_computed) ++scene_.summary.primitives_with_computed_normals;
  const ErrorPlace place{file_,
                         "line " + std::to_string(scan_.face_lines[faces_seen_ + first_face])};
  check_triangle_limit(scene_, static_cast<std::int64_t>(g.triangles.size()), options_, place);
  append_primitive(scene_, std::move(g), Mat4{}, material, options_, place);
}

void ObjImporter::import_shape(const tinyobj::shape_t& shape) {
  const tinyobj::mesh_t& mesh = shape.mesh;
  const std::size_t faces = mesh.num_face_vertices.size();
  if (faces == 0) return;
  std::vector<std::size_t> face_offset(faces);
  std::size_t offset = 0;
  for (std::size_t f = 0; f < faces; ++f) {
    face_offset[f] = offset;
    offset += mesh.num_face_vertices[f];
  }
  if (offset != mesh.indices.size() || mesh.material_ids.size() != faces) {
    throw ImportError(file_, "shape '" + one_line(shape.name, 100) + "'",
                      "tinyobjloader returned inconsistent face arrays");
  }
  const std::size_t vertex_count = attrib_.vertices.size() / 3;
  const std::size_t normal_count = attrib_.normals.size() / 3;
  const std::size_t uv_count = attrib_.texcoords.size() / 2;
  for (const tinyobj::index_t& idx : mesh.indices) {
    // obj_scan checked the file; this guards the arrays against any
    // disagreement between the two readers.
    if (idx.vertex_index < 0 || static_cast<std::size_t>(idx.vertex_index) >= vertex_count ||
        (idx.normal_index >= 0 && static_cast<std::size_t>(idx.normal_index) >= normal_count) ||
        (idx.texcoord_index >= 0 && static_cast<std::size_t>(idx.texcoord_index) >= uv_count)) {
      throw ImportError(file_, "shape '" + one_line(shape.name, 100) + "'",
                        "a face index is out of range");
    }
  }
  // Area-weighted normals by position, from the faces without normals.
  std::vector<Vec3> computed(vertex_count);
  for (std::size_t f = 0; f < faces; ++f) {
    const std::size_t n = mesh.num_face_vertices[f];
    const std::size_t base = face_offset[f];
    bool has_normals = true;
    for (std::size_t c = 0; c < n; ++c)
      has_normals = has_normals && mesh.indices[base + c].normal_index >= 0;
    if (has_normals) continue;
    // Twice the polygon's vector area: the sum of its fan triangles' cross products.
    Vec3 area{0, 0, 0};
    const Vec3 p0 = position(attrib_, mesh.indices[base].vertex_index);
    for (std::size_t c = 1; c + 1 < n; ++c) {
      area = area + golden::cross(position(attrib_, mesh.indices[base + c].vertex_index) - p0,
                                  position(attrib_, mesh.indices[base + c + 1].vertex_index) - p0);
    }
    for (std::size_t c = 0; c < n; ++c) {
      Vec3& sum = computed[static_cast<std::size_t>(mesh.indices[base + c].vertex_index)];
      sum = sum + area;
    }
  }
  ++scene_.summary.meshes;
  std::size_t first = 0;
  while (first < faces) {
    std::size_t end = first + 1;
    while (end < faces && mesh.material_ids[end] == mesh.material_ids[first]) ++end;
    import_run(shape, first, end, face_offset, computed, material_of(mesh.material_ids[first]));
    first = end;
  }
}

ImportedScene ObjImporter::run() {
  std::error_code ec;
  if (!fs::is_regular_file(fs::path(file_), ec)) {
    throw ImportError(file_, "", "file not found or not a regular file");
  }
  const std::vector<unsigned char> bytes = read_whole_file(file_, file_, "");
  const std::string text(bytes.begin(), bytes.end());
  scan_ = scan_obj(text, file_);

  MtlReader mtl(folder_of(file_), file_, options_);
  std::vector<tinyobj::shape_t> shapes;
  std::string warn;
  std::string err;
  std::istringstream in(text);
  const bool ok = tinyobj::LoadObj(&attrib_, &shapes, &obj_materials_, &warn, &err, &in, &mtl,
                                   /*triangulate=*/false, /*default_vcols_fallback=*/false);
  if (mtl.error()) throw *mtl.error();
  if (!ok) throw ImportError(file_, "", "malformed OBJ: " + one_line(err));

  std::size_t total_faces = 0;
  for (const auto& shape : shapes) total_faces += shape.mesh.num_face_vertices.size();
  if (total_faces != scan_.face_lines.size()) {
    throw ImportError(file_, "",
                      "tinyobjloader read " + std::to_string(total_faces) +
                          " faces, the file has " + std::to_string(scan_.face_lines.size()));
  }
  for (std::size_t i = 0; i < obj_materials_.size(); ++i) {
    scene_.materials.push_back(convert_material(obj_materials_[i], mtl.source_of(i), options_,
                                                &scene_.summary.textures_loaded));
  }
  for (const auto& shape : shapes) {
    import_shape(shape);
    faces_seen_ += shape.mesh.num_face_vertices.size();
  }
  scene_.summary.skipped_point_primitives = scan_.point_elements;
  scene_.summary.skipped_line_primitives = scan_.line_elements;
  finish_summary(scene_);
  return std::move(scene_);
}

}  // namespace

ImportedScene import_obj(const std::string& path, const ImportOptions& options) {
  return ObjImporter(path, options).run();
}

}  // namespace bm::scene
