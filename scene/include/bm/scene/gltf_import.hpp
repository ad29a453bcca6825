#pragma once
// glTF 2.0 (.gltf with external buffers or data: URIs, and .glb) into an
// ImportedScene (imported_scene.hpp holds the conventions of the result).
//
// What is read:
// - The scene: `scene` when given, else scenes[0]; a file with no scenes at all
//   draws every root node (a node no other node names as a child), in index
//   order. Nodes are visited depth first in the order of `nodes` and
//   `children`; that is the drawing order. TRS (T * R * S) and `matrix` are
//   composed down the hierarchy. A node reached twice or a cycle is an error
//   (glTF nodes form strict trees).
// - Primitives: TRIANGLES, TRIANGLE_STRIP and TRIANGLE_FAN (strips and fans are
//   converted to triangles with the specification's vertex order), indexed or
//   not. POINTS, LINES, LINE_LOOP and LINE_STRIP are skipped and counted; any
//   other mode is an error. Morph targets and skins are ignored (the rest
//   pose is drawn); sparse accessors are an error.
// - Attributes: POSITION (float VEC3), NORMAL (float VEC3, transformed by the
//   inverse transpose of the world matrix), TANGENT (float VEC4: xyz by the
//   world matrix, w = handedness, times the sign of the determinant),
//   TEXCOORD_<n> with n = normalTexture.texCoord (else TEXCOORD_0; float,
//   normalized unsigned byte or short). Missing normals: flat normals per
//   triangle, as the specification requires (the primitive's vertices are
//   unshared for that). Missing tangents: generated (tangents.hpp).
// - Materials: name, doubleSided, normalTexture (index, texCoord, scale, the
//   texture's sampler wrapS/wrapT, its image from a file, a data: URI or a
//   bufferView; PNG or JPEG). A normal texture must be RGB or RGBA. Primitives
//   without a material use a material named "default" appended after the
//   file's materials, with the specification's defaults (metallic 1,
//   roughness 1, white: specular 1, shininess 1 by the mapping below).
//   The Blinn-Phong terms come from pbrMetallicRoughness:
//     alpha = roughness^2 (roughness = roughnessFactor, default 1)
//     shininess = clamp(2 / alpha^2 - 2, 1, 1024)
//       (the exponent whose Blinn-Phong lobe matches the Beckmann/GGX
//       distribution of that alpha near its peak; the clamp keeps it inside
//       the shininess range the pipeline's tables cover and away from the
//       infinity of roughness 0)
//     specular = F0 = 0.04 * (1 - metallic) + metallic * Y(baseColorFactor)
//       (the reflectance at normal incidence of a dielectric with IOR 1.5,
//       blended towards the base colour for metals; Y = 0.2126 R + 0.7152 G +
//       0.0722 B). Textures other than the normal texture are not read.
// - Camera: the first node with a camera met in the drawing order above.
// - Lights: KHR_lights_punctual directional and point lights of the nodes in
//   the drawing order; spot lights are counted and skipped.
// - extensionsRequired other than KHR_lights_punctual and KHR_materials_* (which
//   only refine the shading this mapping approximates anyway) are an error:
//   Draco, meshopt, quantized positions or texture transforms would be drawn wrong.
#include <string>

#include "bm/scene/import_options.hpp"
#include "bm/scene/imported_scene.hpp"

namespace bm::scene {

ImportedScene import_gltf(const std::string& path, const ImportOptions& options = {});

// The Blinn-Phong terms of a metallic-roughness material, as documented above.
// The factors are clamped into [0, 1] first, as the specification's ranges.
golden::Material blinn_phong_from_metallic_roughness(double metallic, double roughness,
                                                     golden::Vec3 base_color);

}  // namespace bm::scene
