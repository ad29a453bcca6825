#include "bm/model/angular_texture.hpp"

namespace bm::model {

TexelWordFormat texel_word_format(const Params& p) {
  return {p.host.texel_theta_bits, p.host.texel_phi_bits, angular_texel_bytes(p)};
}

AngularTexture::AngularTexture(int w, int h, const TexelWordFormat& format)
    : width(w),
      height(h),
      format_(format),
      texels_(static_cast<std::size_t>(w) * static_cast<std::size_t>(h)),
      bytes_(texels_ * static_cast<std::size_t>(format.bytes), 0) {}

}  // namespace bm::model
