#pragma once
// Wavefront OBJ with its MTL files into an ImportedScene (imported_scene.hpp
// holds the conventions of the result).
//
// - Faces: `f` with 3 or more corners, split into a fan from the first corner
//   (correct for convex polygons, which is what OBJ exporters write). `p` and
//   `l` elements are skipped and counted. v is flipped: v = 1 - v_obj.
// - Normals: `vn` where every corner of a face names one. Faces without them
//   get area-weighted vertex normals: the sum of the (unnormalized) normals of
//   every such face of the shape that uses the position, normalized
//   (smoothing groups are not read).
// - Tangents: generated (tangents.hpp) where the faces have UVs.
// - Draws: one per (shape, material) run, in file order.
// - Materials (MTL): Ns -> shininess, clamped into [1, 1024] (Ns = 0, which
//   some exporters write for "no highlight", becomes 1); Ks -> specular weight
//   = the mean of its three components; `d`, `Kd`, `Ka` are not used. Bump map,
//   first found of `norm` (a normal map), `map_Bump`, `bump`: options `-bm s`
//   (scale) and `-clamp on` (wrap clamp to edge; otherwise repeat). A
//   one-channel image is a height map, RGB(A) a normal map; `norm` must be
//   RGB(A). Faces without a material use "default" (specular 0, shininess 1).
#include <string>

#include "bm/scene/import_options.hpp"
#include "bm/scene/imported_scene.hpp"

namespace bm::scene {

ImportedScene import_obj(const std::string& path, const ImportOptions& options = {});

}  // namespace bm::scene
