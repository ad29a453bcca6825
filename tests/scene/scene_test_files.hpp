#pragma once
// Helpers of the scene tests: a temporary folder per test, files written into
// it, PNG images encoded with libpng, base64 data: URIs, and little-endian
// binary buffers built value by value.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace bm::scene::testing {

class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  // Writes `contents` to path() / name (folders created) and returns the path.
  std::string write(const std::string& name, const std::string& contents) const;
  std::string write(const std::string& name, const std::vector<unsigned char>& contents) const;

 private:
  std::filesystem::path path_;
};

// A PNG of width x height with `channels` (1 gray, 2 gray+alpha, 3 RGB, 4 RGBA)
// and `bits` (8 or 16) per sample; samples row by row from the top.
std::vector<unsigned char> png_bytes(int width, int height, int channels, int bits,
                                     const std::vector<std::uint16_t>& samples);

std::string base64(const std::vector<unsigned char>& bytes);
std::string data_uri(const std::string& mime, const std::vector<unsigned char>& bytes);

// A binary buffer assembled from floats and unsigned integers.
class Bytes {
 public:
  Bytes& f32(float v);
  Bytes& f32s(std::initializer_list<float> values);
  Bytes& u16(std::uint16_t v);
  Bytes& u16s(std::initializer_list<std::uint16_t> values);
  Bytes& u32(std::uint32_t v);
  Bytes& pad4();  // zeros up to a multiple of 4 bytes
  std::size_t size() const { return data_.size(); }
  const std::vector<unsigned char>& data() const { return data_; }

 private:
  std::vector<unsigned char> data_;
};

// A .glb of the JSON text and the binary chunk (both padded as GLB requires).
std::vector<unsigned char> glb_bytes(const std::string& json,
                                     const std::vector<unsigned char>& bin);

}  // namespace bm::scene::testing
