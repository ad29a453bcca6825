#pragma once
// The bump texture as texture memory holds it: one word per texel, theta
// code above phi code, in the word's bytes (1, 2 or 4: angular_texel_bytes),
// little-endian, row 0 first. The texel exists only as this word, decoded
// where it is read, as A2 decodes its fetch: a word is 4 bytes at the
// default widths against 16 for a Texel, and the texture memories serve
// these bytes as they are instead of a copy of their own.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "bm/model/angle.hpp"
#include "bm/model/angular_unit.hpp"
#include "bm/model/params.hpp"

namespace bm::model {

struct TexelWordFormat {
  int theta_bits = 0;  // host.texel_theta_bits
  int phi_bits = 0;    // host.texel_phi_bits
  int bytes = 0;       // angular_texel_bytes
  bool operator==(const TexelWordFormat& o) const {
    return theta_bits == o.theta_bits && phi_bits == o.phi_bits && bytes == o.bytes;
  }
};

TexelWordFormat texel_word_format(const Params& p);

// theta << P | (phi mod 2^P); theta is a code below 2^T.
inline std::uint64_t pack_texel(Texel t, const TexelWordFormat& f) {
  return (static_cast<std::uint64_t>(t.theta) << f.phi_bits) |
         (static_cast<std::uint64_t>(t.phi) & ((std::uint64_t{1} << f.phi_bits) - 1));
}

// The texel a word holds: theta its upper T bits, phi its lower P bits as a
// signed binary angle.
inline Texel unpack_texel(std::uint64_t word, const TexelWordFormat& f) {
  const std::uint64_t phi_mask = (std::uint64_t{1} << f.phi_bits) - 1;
  const std::uint64_t theta_mask = (std::uint64_t{1} << f.theta_bits) - 1;
  return {static_cast<std::int64_t>((word >> f.phi_bits) & theta_mask),
          wrap_angle(static_cast<std::int64_t>(word & phi_mask), f.phi_bits)};
}

class AngularTexture {
 public:
  AngularTexture() = default;
  // width x height texels of (theta, phi) = (0, 0).
  AngularTexture(int width, int height, const TexelWordFormat& format);

  // Fixed at construction, like a Grid's.
  int width = 0;
  int height = 0;

  const TexelWordFormat& format() const { return format_; }
  std::size_t texels() const { return texels_; }
  bool empty() const { return texels_ == 0; }

  Texel at(int i, int j) const { return unpack_texel(word(index(i, j)), format_); }
  // Stores the texel's word; texels of different rows may be set from
  // different threads at once.
  void set(int i, int j, Texel t) { set_word(index(i, j), pack_texel(t, format_)); }

  // The words as texture memory bytes: texels() * format().bytes of them.
  const unsigned char* bytes() const { return bytes_.data(); }
  std::size_t byte_count() const { return bytes_.size(); }

 private:
  std::size_t index(int i, int j) const {
    return static_cast<std::size_t>(j) * static_cast<std::size_t>(width) +
           static_cast<std::size_t>(i);
  }
  std::uint64_t word(std::size_t k) const {
    const unsigned char* at = bytes_.data() + k * static_cast<std::size_t>(format_.bytes);
    std::uint64_t w = 0;
    for (int b = 0; b < format_.bytes; ++b) w |= static_cast<std::uint64_t>(at[b]) << (8 * b);
    return w;
  }
  void set_word(std::size_t k, std::uint64_t w) {
    unsigned char* at = bytes_.data() + k * static_cast<std::size_t>(format_.bytes);
    for (int b = 0; b < format_.bytes; ++b) at[b] = static_cast<unsigned char>(w >> (8 * b));
  }

  TexelWordFormat format_;
  std::size_t texels_ = 0;
  std::vector<unsigned char> bytes_;
};

}  // namespace bm::model
