#pragma once
// Files a scene references (buffers, images, MTL files, textures): URI
// decoding, the rule that they stay inside the scene's folder, and reading
// them whole.
#include <filesystem>
#include <string>
#include <vector>

namespace bm::scene {

// %XX escapes decoded (glTF URIs are URI references; OBJ names are taken as
// they are and do not go through this).
std::string percent_decode(const std::string& uri);

// The file `reference` names, relative to `folder`. Unless allow_outside, an
// absolute reference, a `..` that climbs above the folder, or a path whose
// real location (symbolic links resolved) is outside the folder's is refused,
// and so is a file that does not exist or is not a regular file. Errors are
// ImportError(file, element, ...) with `what` naming the reference ("uri",
// "map_Bump", "mtllib").
std::filesystem::path resolve_reference(const std::filesystem::path& folder,
                                        const std::string& reference, bool allow_outside,
                                        const std::string& file, const std::string& element,
                                        const std::string& what);

// Whether path, symbolic links resolved, lies inside folder (also resolved).
bool lies_inside(const std::filesystem::path& folder, const std::filesystem::path& path);

// The whole file into bytes (replaced), in blocks: one read for a regular
// file. kCannotOpen and kCannotRead leave bytes unspecified.
enum class FileRead { kOk, kCannotOpen, kCannotRead };
FileRead read_file_bytes(const std::filesystem::path& path, std::vector<unsigned char>& bytes);

// The whole file; ImportError(file, element, ...) when it cannot be read.
std::vector<unsigned char> read_whole_file(const std::filesystem::path& path,
                                           const std::string& file, const std::string& element);

// The folder of a scene file ("." for a bare name).
std::filesystem::path folder_of(const std::string& path);

}  // namespace bm::scene
