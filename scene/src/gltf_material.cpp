// glTF material conversion (the mapping is documented in gltf_import.hpp).
#include "gltf_material.hpp"

#include <algorithm>
#include <cmath>

#include "bm/scene/gltf_import.hpp"
#include "bm/scene/import_error.hpp"
#include "bm/scene/texture_image.hpp"
#include "scene_paths.hpp"

namespace bm::scene {

namespace {

TextureWrap wrap_mode(int code, const std::string& file, const std::string& element,
                      const char* which) {
  switch (code) {
    case TINYGLTF_TEXTURE_WRAP_REPEAT:
      return TextureWrap::kRepeat;
    case TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE:
      return TextureWrap::kClampToEdge;
    case TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT:
      return TextureWrap::kMirroredRepeat;
    default:
      throw ImportError(file, element,
                        std::string(which) + " " + std::to_string(code) +
                            " is not REPEAT (10497), CLAMP_TO_EDGE (33071) or MIRRORED_REPEAT "
                            "(33648)");
  }
}

std::string indexed(const char* list, int i) {
  return std::string(list) + "[" + std::to_string(i) + "]";
}

}  // namespace

golden::Material blinn_phong_from_metallic_roughness(double metallic, double roughness,
                                                     golden::Vec3 base_color) {
  const double m = std::clamp(metallic, 0.0, 1.0);
  const double r = std::clamp(roughness, 0.0, 1.0);
  const double alpha = r * r;
  // roughness 0 gives 2/0 = inf, which the clamp turns into the upper bound.
  const double exponent = alpha > 0.0 ? 2.0 / (alpha * alpha) - 2.0 : 1024.0;
  const double luminance = 0.2126 * std::clamp(base_color.x, 0.0, 1.0) +
                           0.7152 * std::clamp(base_color.y, 0.0, 1.0) +
                           0.0722 * std::clamp(base_color.z, 0.0, 1.0);
  golden::Material out;
  out.ambient = 0.0;
  out.shininess = std::clamp(exponent, 1.0, 1024.0);
  out.specular = 0.04 * (1.0 - m) + m * luminance;
  return out;
}

SceneMaterial GltfMaterialReader::default_material() {
  SceneMaterial out;
  out.name = "default";
  // The specification's defaults: metallic 1, roughness 1, white. A file with
  // no material is drawn as the reference viewers draw it.
  out.shading = blinn_phong_from_metallic_roughness(1.0, 1.0, {1.0, 1.0, 1.0});
  return out;
}

SceneMaterial GltfMaterialReader::read(int index) {
  const tinygltf::Material& m = model_.materials[static_cast<std::size_t>(index)];
  const std::string element = indexed("materials", index);
  SceneMaterial out;
  out.name = m.name.empty() ? element : m.name;
  out.double_sided = m.doubleSided;
  const auto& pbr = m.pbrMetallicRoughness;
  golden::Vec3 base{1.0, 1.0, 1.0};
  if (pbr.baseColorFactor.size() == 4) {
    base = {pbr.baseColorFactor[0], pbr.baseColorFactor[1], pbr.baseColorFactor[2]};
  } else if (!pbr.baseColorFactor.empty()) {
    throw ImportError(file_, element + ".pbrMetallicRoughness",
                      "baseColorFactor must have 4 components");
  }
  if (!golden::is_finite(base) || !std::isfinite(pbr.metallicFactor) ||
      !std::isfinite(pbr.roughnessFactor)) {
    throw ImportError(file_, element + ".pbrMetallicRoughness", "factors must be finite");
  }
  out.shading = blinn_phong_from_metallic_roughness(pbr.metallicFactor, pbr.roughnessFactor, base);
  if (m.normalTexture.index >= 0) {
    out.bump = read_normal_texture(m.normalTexture, element + ".normalTexture");
  }
  return out;
}

BumpMap GltfMaterialReader::read_normal_texture(const tinygltf::NormalTextureInfo& info,
                                                const std::string& element) {
  if (static_cast<std::size_t>(info.index) >= model_.textures.size()) {
    throw ImportError(file_, element,
                      "texture " + std::to_string(info.index) + " does not exist (" +
                          std::to_string(model_.textures.size()) + " textures)");
  }
  if (info.texCoord < 0) {
    throw ImportError(file_, element, "texCoord " + std::to_string(info.texCoord) + " is negative");
  }
  if (!std::isfinite(info.scale)) throw ImportError(file_, element, "scale is not finite");
  const tinygltf::Texture& texture = model_.textures[static_cast<std::size_t>(info.index)];
  const std::string texture_element = indexed("textures", info.index);
  BumpMap bump;
  bump.kind = BumpKind::kNormal;
  bump.scale = info.scale;
  bump.texcoord = info.texCoord;
  if (texture.sampler >= 0) {
    if (static_cast<std::size_t>(texture.sampler) >= model_.samplers.size()) {
      throw ImportError(file_, texture_element,
                        "sampler " + std::to_string(texture.sampler) + " does not exist (" +
                            std::to_string(model_.samplers.size()) + " samplers)");
    }
    const std::string sampler_element = indexed("samplers", texture.sampler);
    const tinygltf::Sampler& s = model_.samplers[static_cast<std::size_t>(texture.sampler)];
    bump.wrap_s = wrap_mode(s.wrapS, file_, sampler_element, "wrapS");
    bump.wrap_t = wrap_mode(s.wrapT, file_, sampler_element, "wrapT");
  }
  if (texture.source < 0 || static_cast<std::size_t>(texture.source) >= model_.images.size()) {
    throw ImportError(file_, texture_element,
                      "source image " + std::to_string(texture.source) + " does not exist (" +
                          std::to_string(model_.images.size()) + " images)");
  }
  const tinygltf::Image& image = model_.images[static_cast<std::size_t>(texture.source)];
  bump.source = image.uri.empty() ? indexed("images", texture.source) : percent_decode(image.uri);
  bump.image = decoded_image(texture.source, element);
  if (bump.image.channels < 3) {
    throw ImportError(file_, element,
                      bump.source + " has " + std::to_string(bump.image.channels) +
                          " channel(s); a normal texture must be RGB or RGBA");
  }
  return bump;
}

const TextureImage& GltfMaterialReader::decoded_image(int image_index, const std::string& element) {
  const auto found = decoded_.find(image_index);
  if (found != decoded_.end()) return found->second;
  const tinygltf::Image& image = model_.images[static_cast<std::size_t>(image_index)];
  const std::string image_element = element + ": " + indexed("images", image_index);
  if (image.image.empty()) {
    throw ImportError(file_, image_element, "the image data could not be loaded");
  }
  return decoded_
      .emplace(image_index, decode_texture_image(image.image, file_, image_element, options_))
      .first->second;
}

}  // namespace bm::scene
