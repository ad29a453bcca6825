// Image decoding for bump maps through stb_image (PNG, JPEG, TGA), keeping
// 16-bit PNG samples at 16 bits. Debian's libstb holds stb_image's
// implementation, so no STB_IMAGE_IMPLEMENTATION is defined here: a second
// copy of its functions would clash with the one libtinygltf already links.
#include "bm/scene/texture_image.hpp"

#include <stb_image.h>

#include <limits>
#include <memory>

#include "bm/scene/import_error.hpp"

namespace bm::scene {

namespace {

struct StbFree {
  void operator()(void* p) const { stbi_image_free(p); }
};

std::string stb_reason() {
  const char* reason = stbi_failure_reason();
  return reason != nullptr ? reason : "unknown reason";
}

}  // namespace

TextureImage decode_texture_image(const std::vector<unsigned char>& bytes, const std::string& file,
                                  const std::string& element, const ImportOptions& options) {
  if (bytes.empty()) throw ImportError(file, element, "image is empty");
  if (bytes.size() > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
    throw ImportError(file, element, "image file is larger than 2 GiB");
  }
  const int size = static_cast<int>(bytes.size());
  int width = 0;
  int height = 0;
  int channels = 0;
  // The header first: a hostile file must not make stb allocate a huge image.
  if (stbi_info_from_memory(bytes.data(), size, &width, &height, &channels) == 0) {
    throw ImportError(file, element,
                      "not a PNG, JPEG or TGA image stb can read (" + stb_reason() + ")");
  }
  if (width <= 0 || height <= 0) throw ImportError(file, element, "image has zero size");
  if (width > options.max_texture_side || height > options.max_texture_side) {
    throw ImportError(file, element,
                      "image is " + std::to_string(width) + "x" + std::to_string(height) +
                          ", over the limit of " + std::to_string(options.max_texture_side) +
                          " texels a side (ImportOptions::max_texture_side)");
  }
  if (channels < 1 || channels > 4) {
    throw ImportError(file, element, std::to_string(channels) + " channels are not supported");
  }

  TextureImage image;
  image.width = width;
  image.height = height;
  image.channels = channels;
  const std::size_t count = static_cast<std::size_t>(width) * static_cast<std::size_t>(height) *
                            static_cast<std::size_t>(channels);
  int w = 0;
  int h = 0;
  int c = 0;
  if (stbi_is_16_bit_from_memory(bytes.data(), size) != 0) {
    std::unique_ptr<stbi_us, StbFree> pixels(
        stbi_load_16_from_memory(bytes.data(), size, &w, &h, &c, 0));
    if (!pixels || w != width || h != height || c != channels) {
      throw ImportError(file, element, "corrupt or truncated image (" + stb_reason() + ")");
    }
    image.source_bits = 16;
    image.samples.assign(pixels.get(), pixels.get() + count);
  } else {
    std::unique_ptr<stbi_uc, StbFree> pixels(
        stbi_load_from_memory(bytes.data(), size, &w, &h, &c, 0));
    if (!pixels || w != width || h != height || c != channels) {
      throw ImportError(file, element, "corrupt or truncated image (" + stb_reason() + ")");
    }
    image.source_bits = 8;
    image.samples.resize(count);
    for (std::size_t i = 0; i < count; ++i) {
      image.samples[i] = static_cast<std::uint16_t>(pixels.get()[i] * 257);
    }
  }
  return image;
}

}  // namespace bm::scene
