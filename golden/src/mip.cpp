#include "bm/golden/mip.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <utility>

#include "bm/golden/error.hpp"
#include "bm/golden/tolerance.hpp"

namespace bm::golden {

namespace {

// One texel above and the length of its overlap with a footprint, in units
// of 1 / (size of the level below): exact integers.
struct Overlap {
  int index;
  std::int64_t length;
};

// Per texel of the level below (size `below`), the texels of the level above
// (size `above`) its footprint [i above / below, (i + 1) above / below)
// covers. Measured in units of 1 / below texel, the footprint is [i above,
// (i + 1) above) and texel c above is [c below, (c + 1) below).
std::vector<std::vector<Overlap>> footprints(int above, int below) {
  std::vector<std::vector<Overlap>> out(static_cast<std::size_t>(below));
  const std::int64_t a = above, b = below;
  for (std::int64_t i = 0; i < b; ++i) {
    const std::int64_t start = i * a, end = (i + 1) * a;
    for (std::int64_t c = start / b; c * b < end; ++c) {
      const std::int64_t length = std::min(end, (c + 1) * b) - std::max(start, c * b);
      if (length > 0) out[static_cast<std::size_t>(i)].push_back({static_cast<int>(c), length});
    }
  }
  return out;
}

std::string texel_name(int i, int j) {
  return "(" + std::to_string(i) + ", " + std::to_string(j) + ")";
}

void validate_base(const NormalMap& base) {
  if (base.empty() || base.width < 1 || base.height < 1) {
    throw InputError("normal map is empty: it has no mip chain");
  }
  for (int j = 0; j < base.height; ++j) {
    for (int i = 0; i < base.width; ++i) {
      const Vec3 n = base.at(i, j);
      if (!is_finite(n)) {
        throw InputError("normal map texel " + texel_name(i, j) + " is not finite");
      }
      if (length(n) < tol::kZeroLength) {
        throw InputError("normal map texel " + texel_name(i, j) + " has zero length");
      }
    }
  }
}

// Texels above are averaged as unit vectors, so that level 0 texels that
// are not quite unit (decoded from 8 bits) do not weigh by their length.
NormalMap next_level(const NormalMap& above, int level) {
  const int w = next_mip_size(above.width), h = next_mip_size(above.height);
  const auto columns = footprints(above.width, w);
  const auto rows = footprints(above.height, h);
  NormalMap below(w, h);
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      Vec3 sum;
      for (const Overlap& r : rows[static_cast<std::size_t>(j)]) {
        for (const Overlap& c : columns[static_cast<std::size_t>(i)]) {
          const double weight = static_cast<double>(r.length * c.length);
          sum = sum + weight * normalize(above.at(c.index, r.index));
        }
      }
      // The weights sum to above.width * above.height; scale so that the
      // cancellation test compares a mean of unit vectors with zero.
      const double total = static_cast<double>(above.width) * static_cast<double>(above.height);
      const Vec3 mean = sum / total;
      if (length(mean) < tol::kZeroLength) {
        throw InputError("mip level " + std::to_string(level) + " texel " + texel_name(i, j) +
                         ": the normals it averages cancel out");
      }
      below.at(i, j) = normalize(mean);
    }
  }
  return below;
}

}  // namespace

int next_mip_size(int size) { return std::max(1, size / 2); }

int mip_level_count(int width, int height) {
  if (width < 1 || height < 1) throw InputError("a mip chain needs a map of at least 1x1");
  int count = 1;
  for (int size = std::max(width, height); size > 1; size /= 2) ++count;
  return count;
}

MipChain build_mip_chain(NormalMap base) {
  validate_base(base);
  const int count = mip_level_count(base.width, base.height);
  MipChain chain;
  chain.levels.reserve(static_cast<std::size_t>(count));
  chain.levels.push_back(std::move(base));
  for (int k = 1; k < count; ++k) chain.levels.push_back(next_level(chain.levels.back(), k));
  return chain;
}

double level_of_detail(const UvDerivatives& d, int width, int height) {
  if (width < 1 || height < 1) throw InputError("level of detail needs a texture of at least 1x1");
  if (!(std::isfinite(d.dx.x) && std::isfinite(d.dx.y) && std::isfinite(d.dy.x) &&
        std::isfinite(d.dy.y))) {
    throw InputError("level of detail needs finite UV derivatives");
  }
  const double rho = std::max(std::hypot(d.dx.x * width, d.dx.y * height),
                              std::hypot(d.dy.x * width, d.dy.y * height));
  return std::log2(rho);  // log2(0) = -infinity
}

}  // namespace bm::golden
