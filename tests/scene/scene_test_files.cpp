// Helpers of the scene tests (see scene_test_files.hpp).
#include "scene_test_files.hpp"

#include <png.h>
#include <unistd.h>

#include <atomic>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace bm::scene::testing {

namespace fs = std::filesystem;

TempDir::TempDir() {
  static std::atomic<int> counter{0};
  path_ = fs::temp_directory_path() /
          ("bm_scene_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  fs::remove_all(path_);
  fs::create_directories(path_);
}

TempDir::~TempDir() {
  std::error_code ec;
  fs::remove_all(path_, ec);
}

std::string TempDir::write(const std::string& name, const std::string& contents) const {
  return write(name, std::vector<unsigned char>(contents.begin(), contents.end()));
}

std::string TempDir::write(const std::string& name,
                           const std::vector<unsigned char>& contents) const {
  const fs::path file = path_ / name;
  fs::create_directories(file.parent_path());
  std::ofstream out(file, std::ios::binary);
  out.write(reinterpret_cast<const char*>(contents.data()),
            static_cast<std::streamsize>(contents.size()));
  if (!out) throw std::runtime_error("cannot write " + file.string());
  return file.string();
}

namespace {

void append_png(png_structp png, png_bytep data, png_size_t size) {
  auto* out = static_cast<std::vector<unsigned char>*>(png_get_io_ptr(png));
  out->insert(out->end(), data, data + size);
}

void flush_png(png_structp) {}

}  // namespace

std::vector<unsigned char> png_bytes(int width, int height, int channels, int bits,
                                     const std::vector<std::uint16_t>& samples) {
  std::vector<unsigned char> out;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw std::runtime_error("libpng failed");
  }
  png_set_write_fn(png, &out, append_png, flush_png);
  const int type = channels == 1   ? PNG_COLOR_TYPE_GRAY
                   : channels == 2 ? PNG_COLOR_TYPE_GRAY_ALPHA
                   : channels == 3 ? PNG_COLOR_TYPE_RGB
                                   : PNG_COLOR_TYPE_RGBA;
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), bits,
               type, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  const std::size_t row_samples =
      static_cast<std::size_t>(width) * static_cast<std::size_t>(channels);
  std::vector<unsigned char> row(row_samples * static_cast<std::size_t>(bits / 8));
  for (int y = 0; y < height; ++y) {
    for (std::size_t i = 0; i < row_samples; ++i) {
      const std::uint16_t v = samples[static_cast<std::size_t>(y) * row_samples + i];
      if (bits == 16) {
        row[2 * i] = static_cast<unsigned char>(v >> 8);  // PNG is big-endian
        row[2 * i + 1] = static_cast<unsigned char>(v & 0xff);
      } else {
        row[i] = static_cast<unsigned char>(v);
      }
    }
    png_write_row(png, row.data());
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return out;
}

std::string base64(const std::vector<unsigned char>& bytes) {
  static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = bytes[i] << 16 | bytes[i + 1] << 8 | bytes[i + 2];
    out += digits[v >> 18];
    out += digits[(v >> 12) & 63];
    out += digits[(v >> 6) & 63];
    out += digits[v & 63];
  }
  if (i + 1 == bytes.size()) {
    const unsigned v = bytes[i] << 16;
    out += digits[v >> 18];
    out += digits[(v >> 12) & 63];
    out += "==";
  } else if (i + 2 == bytes.size()) {
    const unsigned v = bytes[i] << 16 | bytes[i + 1] << 8;
    out += digits[v >> 18];
    out += digits[(v >> 12) & 63];
    out += digits[(v >> 6) & 63];
    out += '=';
  }
  return out;
}

std::string data_uri(const std::string& mime, const std::vector<unsigned char>& bytes) {
  return "data:" + mime + ";base64," + base64(bytes);
}

Bytes& Bytes::f32(float v) {
  unsigned char b[4];
  std::memcpy(b, &v, 4);  // the test machine is little-endian, as glTF
  data_.insert(data_.end(), b, b + 4);
  return *this;
}

Bytes& Bytes::f32s(std::initializer_list<float> values) {
  for (const float v : values) f32(v);
  return *this;
}

Bytes& Bytes::u16(std::uint16_t v) {
  data_.push_back(static_cast<unsigned char>(v & 0xff));
  data_.push_back(static_cast<unsigned char>(v >> 8));
  return *this;
}

Bytes& Bytes::u16s(std::initializer_list<std::uint16_t> values) {
  for (const auto v : values) u16(v);
  return *this;
}

Bytes& Bytes::u32(std::uint32_t v) {
  for (int i = 0; i < 4; ++i) data_.push_back(static_cast<unsigned char>(v >> (8 * i)));
  return *this;
}

Bytes& Bytes::pad4() {
  while (data_.size() % 4 != 0) data_.push_back(0);
  return *this;
}

std::vector<unsigned char> glb_bytes(const std::string& json,
                                     const std::vector<unsigned char>& bin) {
  std::string text = json;
  while (text.size() % 4 != 0) text += ' ';
  std::vector<unsigned char> payload = bin;
  while (payload.size() % 4 != 0) payload.push_back(0);
  Bytes out;
  const auto total = static_cast<std::uint32_t>(12 + 8 + text.size() + 8 + payload.size());
  out.u32(0x46546C67u).u32(2).u32(total);
  out.u32(static_cast<std::uint32_t>(text.size())).u32(0x4E4F534Au);
  std::vector<unsigned char> bytes = out.data();
  bytes.insert(bytes.end(), text.begin(), text.end());
  Bytes chunk;
  chunk.u32(static_cast<std::uint32_t>(payload.size())).u32(0x004E4942u);
  bytes.insert(bytes.end(), chunk.data().begin(), chunk.data().end());
  bytes.insert(bytes.end(), payload.begin(), payload.end());
  return bytes;
}

}  // namespace bm::scene::testing
