// Checked reads of glTF accessors (the checks are listed in gltf_accessor.hpp).
#include "gltf_accessor.hpp"

#include <cmath>
#include <cstring>

#include "bm/scene/import_error.hpp"

namespace bm::scene {

namespace {

std::string accessor_name(int index) { return "accessors[" + std::to_string(index) + "]"; }

int component_count(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR:
      return 1;
    case TINYGLTF_TYPE_VEC2:
      return 2;
    case TINYGLTF_TYPE_VEC3:
      return 3;
    case TINYGLTF_TYPE_VEC4:
      return 4;
    case TINYGLTF_TYPE_MAT2:
      return 4;
    case TINYGLTF_TYPE_MAT3:
      return 9;
    case TINYGLTF_TYPE_MAT4:
      return 16;
    default:
      return 0;
  }
}

std::string type_name(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR:
      return "SCALAR";
    case TINYGLTF_TYPE_VEC2:
      return "VEC2";
    case TINYGLTF_TYPE_VEC3:
      return "VEC3";
    case TINYGLTF_TYPE_VEC4:
      return "VEC4";
    case TINYGLTF_TYPE_MAT2:
      return "MAT2";
    case TINYGLTF_TYPE_MAT3:
      return "MAT3";
    case TINYGLTF_TYPE_MAT4:
      return "MAT4";
    default:
      return "type " + std::to_string(type);
  }
}

int component_size(int component_type) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return 2;
    case TINYGLTF_COMPONENT_TYPE_INT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return 4;
    case TINYGLTF_COMPONENT_TYPE_DOUBLE:
      return 8;
    default:
      return 0;
  }
}

std::string component_name(int component_type, bool normalized) {
  std::string name;
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
      name = "BYTE";
      break;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      name = "UNSIGNED_BYTE";
      break;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
      name = "SHORT";
      break;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      name = "UNSIGNED_SHORT";
      break;
    case TINYGLTF_COMPONENT_TYPE_INT:
      name = "INT";
      break;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
      name = "UNSIGNED_INT";
      break;
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      name = "FLOAT";
      break;
    case TINYGLTF_COMPONENT_TYPE_DOUBLE:
      name = "DOUBLE";
      break;
    default:
      name = "componentType " + std::to_string(component_type);
  }
  return normalized ? "normalized " + name : name;
}

// The accessor's bytes: base pointer (null when it has no bufferView: all
// zeros), stride and count, every range checked.
struct AccessorBytes {
  const unsigned char* base = nullptr;
  std::size_t stride = 0;
  std::size_t count = 0;
  int components = 0;
  int component_type = 0;
  bool normalized = false;
};

const tinygltf::Accessor& checked_accessor(const tinygltf::Model& model, int index,
                                           const AccessorUse& use) {
  if (index < 0 || static_cast<std::size_t>(index) >= model.accessors.size()) {
    throw ImportError(use.file, use.user,
                      use.semantic + " names accessor " + std::to_string(index) +
                          ", but there are " + std::to_string(model.accessors.size()) +
                          " accessors");
  }
  return model.accessors[static_cast<std::size_t>(index)];
}

AccessorBytes locate(const tinygltf::Model& model, int index, const AccessorUse& use) {
  const tinygltf::Accessor& a = checked_accessor(model, index, use);
  const std::string name = accessor_name(index);
  if (a.sparse.isSparse) {
    throw ImportError(use.file, name, "sparse accessors are not supported");
  }
  AccessorBytes out;
  out.components = component_count(a.type);
  out.component_type = a.componentType;
  out.normalized = a.normalized;
  out.count = a.count;
  const int csize = component_size(a.componentType);
  if (out.components == 0 || csize == 0) {
    throw ImportError(
        use.file, name,
        "unknown type " + type_name(a.type) + " or " + component_name(a.componentType, false));
  }
  if (a.count > use.max_count) {
    throw ImportError(use.file, name,
                      "count " + std::to_string(a.count) + " is over the limit of " +
                          std::to_string(use.max_count) +
                          " elements (3 x ImportOptions::max_triangles)");
  }
  const std::size_t element_size =
      static_cast<std::size_t>(out.components) * static_cast<std::size_t>(csize);
  if (a.bufferView < 0) {
    out.stride = element_size;
    return out;  // all zeros, as the specification says for an accessor without bufferView
  }
  if (static_cast<std::size_t>(a.bufferView) >= model.bufferViews.size()) {
    throw ImportError(use.file, name,
                      "bufferView " + std::to_string(a.bufferView) + " does not exist (" +
                          std::to_string(model.bufferViews.size()) + " bufferViews)");
  }
  const std::string view_name = "bufferViews[" + std::to_string(a.bufferView) + "]";
  const tinygltf::BufferView& view = model.bufferViews[static_cast<std::size_t>(a.bufferView)];
  if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= model.buffers.size()) {
    throw ImportError(use.file, view_name,
                      "buffer " + std::to_string(view.buffer) + " does not exist (" +
                          std::to_string(model.buffers.size()) + " buffers)");
  }
  const tinygltf::Buffer& buffer = model.buffers[static_cast<std::size_t>(view.buffer)];
  const std::size_t buffer_size = buffer.data.size();
  if (view.byteOffset > buffer_size || view.byteLength > buffer_size - view.byteOffset) {
    throw ImportError(use.file, view_name,
                      "bytes " + std::to_string(view.byteOffset) + " to " +
                          std::to_string(view.byteOffset) + "+" + std::to_string(view.byteLength) +
                          " lie beyond the end of buffers[" + std::to_string(view.buffer) + "] (" +
                          std::to_string(buffer_size) + " bytes)");
  }
  out.stride = view.byteStride == 0 ? element_size : view.byteStride;
  if (view.byteStride > 252) {
    throw ImportError(use.file, view_name,
                      "byteStride " + std::to_string(view.byteStride) +
                          " is over the specification's maximum of 252");
  }
  if (out.stride < element_size) {
    throw ImportError(use.file, view_name,
                      "byteStride " + std::to_string(view.byteStride) +
                          " is smaller than an element of " + name + " (" +
                          std::to_string(element_size) + " bytes)");
  }
  if (out.count > 0) {
    // count <= max_count and stride <= 252 keep (count - 1) * stride far below 2^64,
    // and byteOffset is compared with byteLength before it is added.
    const unsigned long long need =
        a.byteOffset > view.byteLength
            ? ~0ULL
            : static_cast<unsigned long long>(a.byteOffset) +
                  static_cast<unsigned long long>(out.count - 1) * out.stride + element_size;
    if (need > view.byteLength) {
      throw ImportError(use.file, name,
                        "needs " + (need == ~0ULL ? std::string("more") : std::to_string(need)) +
                            " bytes of " + view_name + ", which has " +
                            std::to_string(view.byteLength) + " (byteOffset " +
                            std::to_string(a.byteOffset) + ", count " + std::to_string(out.count) +
                            ", stride " + std::to_string(out.stride) + ")");
    }
  }
  out.base = buffer.data.data() + view.byteOffset + a.byteOffset;
  return out;
}

double read_component(const unsigned char* p, int component_type, bool normalized) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      std::int8_t v;
      std::memcpy(&v, p, 1);
      return normalized ? std::max(v / 127.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: {
      std::uint8_t v;
      std::memcpy(&v, p, 1);
      return normalized ? v / 255.0 : v;
    }
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      std::int16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? std::max(v / 32767.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      std::uint16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? v / 65535.0 : v;
    }
    case TINYGLTF_COMPONENT_TYPE_INT: {
      std::int32_t v;
      std::memcpy(&v, p, 4);
      return v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
      std::uint32_t v;
      std::memcpy(&v, p, 4);
      return v;
    }
    case TINYGLTF_COMPONENT_TYPE_FLOAT: {
      float v;
      std::memcpy(&v, p, 4);
      return v;
    }
    default: {
      double v;
      std::memcpy(&v, p, 8);
      return v;
    }
  }
}

}  // namespace

std::size_t accessor_count(const tinygltf::Model& model, int index, const AccessorUse& use) {
  return checked_accessor(model, index, use).count;
}

std::vector<std::array<double, 4>> read_float_accessor(const tinygltf::Model& model, int index,
                                                       const AccessorUse& use) {
  const AccessorBytes bytes = locate(model, index, use);
  const std::string name = accessor_name(index);
  const bool is_float = bytes.component_type == TINYGLTF_COMPONENT_TYPE_FLOAT && !bytes.normalized;
  const bool is_unorm =
      bytes.normalized && (bytes.component_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                           bytes.component_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
  if (bytes.components != component_count(use.type) ||
      !(is_float || (use.allow_normalized_unsigned && is_unorm))) {
    const std::string wanted = use.allow_normalized_unsigned
                                   ? "FLOAT, normalized UNSIGNED_BYTE or normalized UNSIGNED_SHORT"
                                   : "FLOAT";
    throw ImportError(use.file, name,
                      use.semantic + " of " + use.user + " must be " + type_name(use.type) +
                          " of " + wanted + ", not " +
                          type_name(model.accessors[static_cast<std::size_t>(index)].type) +
                          " of " + component_name(bytes.component_type, bytes.normalized));
  }
  const int csize = component_size(bytes.component_type);
  std::vector<std::array<double, 4>> out(bytes.count, std::array<double, 4>{0, 0, 0, 0});
  if (bytes.base == nullptr) return out;
  for (std::size_t i = 0; i < bytes.count; ++i) {
    const unsigned char* element = bytes.base + i * bytes.stride;
    for (int c = 0; c < bytes.components; ++c) {
      const double v = read_component(element + c * csize, bytes.component_type, bytes.normalized);
      if (!std::isfinite(v)) {
        throw ImportError(use.file, name,
                          use.semantic + " element " + std::to_string(i) + " is not finite");
      }
      out[i][static_cast<std::size_t>(c)] = v;
    }
  }
  return out;
}

std::vector<std::uint32_t> read_index_accessor(const tinygltf::Model& model, int index,
                                               const AccessorUse& use, std::size_t vertex_count) {
  const AccessorBytes bytes = locate(model, index, use);
  const std::string name = accessor_name(index);
  const int ct = bytes.component_type;
  if (bytes.components != 1 || bytes.normalized ||
      (ct != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
       ct != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
       ct != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)) {
    throw ImportError(use.file, name,
                      "indices of " + use.user +
                          " must be SCALAR of UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT, not " +
                          type_name(model.accessors[static_cast<std::size_t>(index)].type) +
                          " of " + component_name(ct, bytes.normalized));
  }
  std::vector<std::uint32_t> out(bytes.count, 0);
  for (std::size_t i = 0; i < bytes.count; ++i) {
    if (bytes.base != nullptr) {
      out[i] = static_cast<std::uint32_t>(read_component(bytes.base + i * bytes.stride, ct, false));
    }
    if (out[i] >= vertex_count) {
      throw ImportError(use.file, name,
                        "index " + std::to_string(out[i]) + " at element " + std::to_string(i) +
                            " is out of range: " + use.user + " has " +
                            std::to_string(vertex_count) + " vertices");
    }
  }
  return out;
}

}  // namespace bm::scene
