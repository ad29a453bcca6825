// The .gltf/.glb loader around tinygltf (see gltf_load.hpp). tinygltf comes as
// Debian's shared library (libtinygltf, built from the same header with its
// implementation, nlohmann-json and stb_image), so TINYGLTF_IMPLEMENTATION is
// defined nowhere in this project: a second copy would break the
// one-definition rule against the library. The JSON check uses nlohmann-json
// directly.
#include "gltf_load.hpp"

#include <cstdint>
#include <cstring>
#include <nlohmann/json.hpp>

#include "bm/scene/import_error.hpp"
#include "scene_paths.hpp"

namespace bm::scene {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

struct FsContext {
  fs::path folder;
  bool allow_outside = false;
};

bool allowed(const FsContext& context, const std::string& path) {
  return context.allow_outside || lies_inside(context.folder, fs::path(path));
}

bool file_exists(const std::string& path, void* user) {
  const auto& context = *static_cast<const FsContext*>(user);
  std::error_code ec;
  return allowed(context, path) && fs::is_regular_file(fs::path(path), ec);
}

// tinygltf joins every URI to the base folder (and to "."), absolute ones too;
// an absolute URI (only ever reached with allow_outside_paths, the check of
// the JSON refuses it otherwise) is taken back out of the join.
std::string expand_file_path(const std::string& path, void* user) {
  const auto& context = *static_cast<const FsContext*>(user);
  for (const std::string& base : {context.folder.string() + "/", std::string("./")}) {
    if (path.size() > base.size() && path.compare(0, base.size(), base) == 0 &&
        path[base.size()] == '/') {
      return path.substr(base.size());
    }
  }
  return path;
}

bool read_whole_file_callback(std::vector<unsigned char>* out, std::string* err,
                              const std::string& path, void* user) {
  const auto& context = *static_cast<const FsContext*>(user);
  if (!allowed(context, path)) {
    if (err != nullptr) *err += "outside the scene's folder";
    return false;
  }
  const FileRead read = read_file_bytes(path, *out);
  if (read == FileRead::kCannotOpen && err != nullptr) *err += "cannot open";
  return read == FileRead::kOk;
}

bool write_whole_file_callback(std::string* err, const std::string&,
                               const std::vector<unsigned char>&, void*) {
  if (err != nullptr) *err += "scene import never writes files";
  return false;
}

// Keeps the encoded bytes; decoding waits until a material uses the image.
bool keep_encoded_image(tinygltf::Image* image, const int, std::string*, std::string*, int, int,
                        const unsigned char* bytes, int size, void*) {
  if (size < 0) return false;
  image->image.assign(bytes, bytes + size);
  image->width = -1;
  image->height = -1;
  image->component = 0;
  return true;
}

std::uint32_t le32(const std::vector<unsigned char>& b, std::size_t at) {
  return static_cast<std::uint32_t>(b[at]) | static_cast<std::uint32_t>(b[at + 1]) << 8 |
         static_cast<std::uint32_t>(b[at + 2]) << 16 | static_cast<std::uint32_t>(b[at + 3]) << 24;
}

// The JSON chunk of a GLB, with the header checked.
std::string glb_json(const std::vector<unsigned char>& bytes, const std::string& file) {
  if (bytes.size() < 20) throw ImportError(file, "GLB header", "file is shorter than a GLB header");
  if (le32(bytes, 0) != 0x46546C67u) {
    throw ImportError(file, "GLB header", "magic is not 'glTF'");
  }
  if (le32(bytes, 4) != 2) {
    throw ImportError(file, "GLB header",
                      "version " + std::to_string(le32(bytes, 4)) + " is not 2");
  }
  const std::uint64_t length = le32(bytes, 8);
  if (length > bytes.size()) {
    throw ImportError(file, "GLB header",
                      "length " + std::to_string(length) + " is beyond the end of the file (" +
                          std::to_string(bytes.size()) + " bytes)");
  }
  const std::uint64_t chunk = le32(bytes, 12);
  if (le32(bytes, 16) != 0x4E4F534Au) {
    throw ImportError(file, "GLB JSON chunk", "the first chunk is not of type JSON");
  }
  if (20 + chunk > length) {
    throw ImportError(file, "GLB JSON chunk",
                      "length " + std::to_string(chunk) + " is beyond the end of the GLB");
  }
  return std::string(reinterpret_cast<const char*>(bytes.data()) + 20,
                     static_cast<std::size_t>(chunk));
}

// "line L, column C" of a byte offset into text (1-based).
std::string position_of(const std::string& text, std::size_t byte) {
  std::size_t line = 1;
  std::size_t column = 1;
  for (std::size_t i = 0; i + 1 < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

json parse_json(const std::string& text, const std::string& file) {
  try {
    return json::parse(text);
  } catch (const json::parse_error& e) {
    // nlohmann's text is "[json.exception.parse_error.101] parse error at line L,
    // column C: <reason>"; the position goes into the element.
    std::string reason = e.what();
    const auto colon = reason.find(": ", reason.find("column"));
    if (colon != std::string::npos) reason = reason.substr(colon + 2);
    throw ImportError(file, position_of(text, e.byte), "malformed JSON: " + one_line(reason));
  } catch (const json::out_of_range& e) {
    // A number beyond a double (1e400) is nlohmann's out_of_range.406, which
    // carries no position.
    std::string reason = e.what();
    const auto bracket = reason.find("] ");
    if (bracket != std::string::npos) reason = reason.substr(bracket + 2);
    throw ImportError(file, "", "malformed JSON: " + one_line(reason));
  }
}

const json* member(const json& object, const char* key) {
  if (!object.is_object()) return nullptr;
  const auto it = object.find(key);
  return it == object.end() ? nullptr : &*it;
}

// Non-negative integer member, or fallback when absent; an error when it is
// present and not one.
std::int64_t integer_member(const json& object, const char* key, std::int64_t fallback,
                            const std::string& file, const std::string& element) {
  const json* v = member(object, key);
  if (v == nullptr) return fallback;
  if (!v->is_number_integer() || v->get<std::int64_t>() < 0) {
    throw ImportError(file, element, std::string(key) + " is not a non-negative integer");
  }
  return v->get<std::int64_t>();
}

void check_uri(const json& object, const std::string& element, const FsContext& context,
               const std::string& file) {
  const json* uri = member(object, "uri");
  if (uri == nullptr) return;
  if (!uri->is_string()) throw ImportError(file, element, "uri is not a string");
  const std::string text = uri->get<std::string>();
  if (text.rfind("data:", 0) == 0) return;
  resolve_reference(context.folder, percent_decode(text), context.allow_outside, file, element,
                    "uri");
}

// What tinygltf would otherwise trust: file references, and embedded images
// inside the buffers they name (tinygltf reads them before any check).
void check_references(const json& root, const FsContext& context, const std::string& file) {
  if (!root.is_object()) throw ImportError(file, "", "the JSON root is not an object");
  static const json empty_array = json::array();
  const json* buffers = member(root, "buffers");
  const json* views = member(root, "bufferViews");
  const json* images = member(root, "images");
  if (buffers == nullptr) buffers = &empty_array;
  if (views == nullptr) views = &empty_array;
  if (images == nullptr) images = &empty_array;
  for (const auto* list : {buffers, views, images}) {
    if (!list->is_array())
      throw ImportError(file, "", "buffers, bufferViews and images must be arrays");
  }
  for (std::size_t i = 0; i < buffers->size(); ++i) {
    check_uri((*buffers)[i], "buffers[" + std::to_string(i) + "]", context, file);
  }
  for (std::size_t i = 0; i < images->size(); ++i) {
    const std::string element = "images[" + std::to_string(i) + "]";
    const json& image = (*images)[i];
    check_uri(image, element, context, file);
    const std::int64_t view_index = integer_member(image, "bufferView", -1, file, element);
    if (view_index < 0) continue;
    if (static_cast<std::size_t>(view_index) >= views->size()) {
      throw ImportError(file, element,
                        "bufferView " + std::to_string(view_index) + " does not exist (" +
                            std::to_string(views->size()) + " bufferViews)");
    }
    const std::string view_element = "bufferViews[" + std::to_string(view_index) + "]";
    const json& view = (*views)[static_cast<std::size_t>(view_index)];
    const std::int64_t buffer_index = integer_member(view, "buffer", -1, file, view_element);
    if (buffer_index < 0 || static_cast<std::size_t>(buffer_index) >= buffers->size()) {
      throw ImportError(file, view_element,
                        "buffer " + std::to_string(buffer_index) + " does not exist (" +
                            std::to_string(buffers->size()) + " buffers)");
    }
    const std::int64_t offset = integer_member(view, "byteOffset", 0, file, view_element);
    const std::int64_t length = integer_member(view, "byteLength", -1, file, view_element);
    const std::int64_t buffer_length =
        integer_member((*buffers)[static_cast<std::size_t>(buffer_index)], "byteLength", -1, file,
                       "buffers[" + std::to_string(buffer_index) + "]");
    if (length < 0 || buffer_length < 0 || offset > buffer_length ||
        length > buffer_length - offset) {
      throw ImportError(file, view_element,
                        "bytes " + std::to_string(offset) + "+" + std::to_string(length) +
                            " of image " + std::to_string(i) + " lie beyond the end of buffers[" +
                            std::to_string(buffer_index) + "] (" + std::to_string(buffer_length) +
                            " bytes)");
    }
  }
}

}  // namespace

tinygltf::Model load_gltf_model(const std::string& path, bool binary,
                                const ImportOptions& options) {
  std::error_code ec;
  if (!fs::is_regular_file(fs::path(path), ec)) {
    throw ImportError(path, "", "file not found or not a regular file");
  }
  const std::vector<unsigned char> bytes = read_whole_file(path, path, "");
  FsContext context{folder_of(path), options.allow_outside_paths};
  const std::string text = binary ? glb_json(bytes, path) : std::string(bytes.begin(), bytes.end());
  check_references(parse_json(text, path), context, path);

  tinygltf::TinyGLTF loader;
  loader.SetFsCallbacks(tinygltf::FsCallbacks{&file_exists, &expand_file_path,
                                              &read_whole_file_callback, &write_whole_file_callback,
                                              &context});
  loader.SetImageLoader(&keep_encoded_image, nullptr);
  tinygltf::Model model;
  std::string err;
  std::string warn;
  const std::string base_dir = context.folder.string();
  bool ok = false;
  if (bytes.size() > 0xFFFFFFFFu) throw ImportError(path, "", "file is larger than 4 GiB");
  if (binary) {
    ok = loader.LoadBinaryFromMemory(&model, &err, &warn, bytes.data(),
                                     static_cast<unsigned int>(bytes.size()), base_dir);
  } else {
    ok = loader.LoadASCIIFromString(&model, &err, &warn, text.data(),
                                    static_cast<unsigned int>(text.size()), base_dir);
  }
  if (!ok) {
    throw ImportError(path, "", "invalid glTF: " + one_line(err.empty() ? warn : err));
  }
  return model;
}

}  // namespace bm::scene
