#include "bm/cli/bump_source.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <memory>
#include <sstream>
#include <utility>

#include "bm/cli/image_io.hpp"
#include "bm/golden/error.hpp"
#include "bm/golden/gradient_source.hpp"
#include "bm/golden/normal_map.hpp"
#include "bm/golden/parallel_for.hpp"
#include "bm/golden/procedural.hpp"

namespace bm::cli {

namespace {

// Heights are in [0, 1], so the scale is the steepest possible gradient per
// texel; beyond 1000 the normals are all but horizontal.
constexpr double kMaxBumpScale = 1000.0;

std::string join(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : "|") + n;
  return s;
}

std::string format_scale(double s) {
  std::ostringstream out;
  out << s;
  return out.str();
}

}  // namespace

void add_bump_source_options(CLI::App& command, BumpSourceOptions& o) {
  auto* hm = command.add_option("--height-map", o.height_map,
                                "Height map: grayscale PNG (8 or 16 bit) or PGM (P2/P5)");
  auto* nm = command.add_option("--normal-map", o.normal_map,
                                "Normal map: RGB8 PNG, OpenGL convention (green is +v)");
  auto* bi = command
                 .add_option("--bump", o.builtin,
                             "Built-in height map: " + join(golden::builtin_height_map_names()))
                 ->check(CLI::IsMember(golden::builtin_height_map_names()))
                 ->each([&o](const std::string&) { o.builtin_given = true; })
                 ->capture_default_str();
  hm->excludes(nm)->excludes(bi);
  nm->excludes(bi);
  command.add_option("--filter", o.filter, "Gradient filter for height maps")
      ->check(CLI::IsMember({"forward", "central", "prewitt", "sobel"}))
      ->capture_default_str();
  command
      .add_option("--edge", o.edge,
                  "Texture edges: clamp or wrap (a scene file's map: its sampler's unless given)")
      ->check(CLI::IsMember({"clamp", "wrap"}))
      ->each([&o](const std::string&) { o.edge_given = true; })
      ->capture_default_str();
  command.add_option("--bump-scale", o.bump_scale,
                     "Heights in [0, 1] times this are texel units (default 4; for normal maps "
                     "it multiplies the decoded gradients, default 1)");
  command.add_option("--map-size", o.map_size, "Size WxH of a built-in map (default 256x256)");
}

bool bump_source_is_file(const BumpSourceOptions& o) {
  return !o.height_map.empty() || !o.normal_map.empty();
}

bool bump_source_given(const BumpSourceOptions& o) {
  return bump_source_is_file(o) || o.builtin_given;
}

namespace {

std::string wrap_name(scene::TextureWrap w) {
  switch (w) {
    case scene::TextureWrap::kRepeat:
      return "repeat";
    case scene::TextureWrap::kClampToEdge:
      return "clamp";
    case scene::TextureWrap::kMirroredRepeat:
      return "mirrored repeat";
  }
  return "?";
}

// The edge mode golden has for the map's two wrap modes; note says what was
// approximated.
golden::Edge map_edge(const scene::BumpMap& map, std::string& note) {
  const bool clamp_s = map.wrap_s == scene::TextureWrap::kClampToEdge;
  const bool clamp_t = map.wrap_t == scene::TextureWrap::kClampToEdge;
  if (clamp_s && clamp_t) return golden::Edge::kClamp;
  const bool repeat_s = map.wrap_s == scene::TextureWrap::kRepeat;
  const bool repeat_t = map.wrap_t == scene::TextureWrap::kRepeat;
  if (!(repeat_s && repeat_t)) {
    note = " (sampler " + wrap_name(map.wrap_s) + "/" + wrap_name(map.wrap_t) + " drawn as wrap)";
  }
  return golden::Edge::kWrap;
}

// The normal a texel of a normal map encodes, before the map's scale.
golden::Vec3 texel_normal(const scene::TextureImage& image, int x, int y) {
  const std::size_t base = (static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) +
                            static_cast<std::size_t>(x)) *
                           static_cast<std::size_t>(image.channels);
  if (image.source_bits == 8) {
    // c * 257 back to c, decoded as an RGB8 PNG's texel is.
    auto code = [&](int c) {
      return static_cast<std::uint8_t>(image.samples[base + static_cast<std::size_t>(c)] / 257);
    };
    return golden::decode_rgb8({code(0), code(1), code(2)});
  }
  return {2.0 * image.at(x, y, 0) - 1.0, 2.0 * image.at(x, y, 1) - 1.0,
          2.0 * image.at(x, y, 2) - 1.0};
}

}  // namespace

BumpSource bump_source_from_map(const scene::BumpMap& map, const std::string& material,
                                const BumpSourceOptions& o) {
  if (!o.map_size.empty()) {
    throw UsageError("--map-size applies to built-in maps; a scene's map has its own size");
  }
  const scene::TextureImage& image = map.image;
  if (image.width < 1 || image.height < 1 || image.width > kMaxImageDimension ||
      image.height > kMaxImageDimension) {
    throw golden::InputError("material '" + material + "': bump map " + map.source + " is " +
                             std::to_string(image.width) + "x" + std::to_string(image.height) +
                             ", not within 1x1 to " + std::to_string(kMaxImageDimension) + "x" +
                             std::to_string(kMaxImageDimension));
  }
  BumpSource b;
  std::string note;
  b.edge = o.edge_given ? *golden::parse_edge(o.edge) : map_edge(map, note);
  const bool normal_map = map.kind == scene::BumpKind::kNormal;
  double scale = normal_map ? 1.0 : 4.0;
  if (!o.bump_scale.empty()) {
    scale = require_range("--bump-scale", parse_number("--bump-scale", o.bump_scale),
                          -kMaxBumpScale, kMaxBumpScale);
  }
  if (normal_map) {
    if (image.channels < 3) {
      throw golden::InputError("material '" + material + "': normal map " + map.source + " has " +
                               std::to_string(image.channels) + " channel(s), not RGB");
    }
    b.gradients = golden::GradientMap(image.width, image.height);
    // Row blocks on every core; the first bad texel in row-major order is
    // the one reported, as with one thread.
    golden::parallel_rows(image.height, [&](int first, int end) {
      for (int y = first; y < end; ++y) {
        for (int x = 0; x < image.width; ++x) {
          golden::Vec3 n = texel_normal(image, x, y);
          if (!(n.z > 0.0)) {
            throw golden::InputError("material '" + material + "': normal map " + map.source +
                                     " texel (" + std::to_string(x) + ", " + std::to_string(y) +
                                     ") points into the surface (blue <= half)");
          }
          n = {map.scale * n.x, map.scale * n.y, n.z};
          const golden::Gradient g = golden::gradient_from_normal(n);
          b.gradients.at(x, y) = {scale * g.fu, scale * g.fv};
        }
      }
    });
    b.description = "material '" + material + "' normal map " + map.source;
    if (map.scale != 1.0) b.description += " (normal scale " + format_scale(map.scale) + ")";
  } else {
    golden::HeightMap h(image.width, image.height);
    for (int y = 0; y < image.height; ++y) {
      for (int x = 0; x < image.width; ++x) h.at(x, y) = map.scale * image.at(x, y, 0);
    }
    b.gradients = golden::gradients(h, *golden::parse_filter(o.filter), b.edge, scale);
    b.description = "material '" + material + "' height map " + map.source;
    if (map.scale != 1.0) b.description += " (height scale " + format_scale(map.scale) + ")";
    b.description += ", " + o.filter;
  }
  b.description += " " + std::to_string(b.gradients.width) + "x" +
                   std::to_string(b.gradients.height) + ", scale " + format_scale(scale) + ", " +
                   golden::to_string(b.edge) + note;
  return b;
}

namespace {

// A source that notes whether any gradient it hands out is not 0, for the
// flat warning: the warning needs every gradient, which a streamed map never
// holds at once.
class ReliefWatch : public golden::GradientSource {
 public:
  explicit ReliefWatch(std::unique_ptr<golden::GradientSource> inner) : inner_(std::move(inner)) {}
  int width() const override { return inner_->width(); }
  int height() const override { return inner_->height(); }
  void rows(int first, int end, golden::Gradient* out) const override {
    inner_->rows(first, end, out);
    if (relief_.load(std::memory_order_relaxed)) return;
    const std::size_t n =
        static_cast<std::size_t>(end - first) * static_cast<std::size_t>(inner_->width());
    if (std::any_of(out, out + n,
                    [](const golden::Gradient& g) { return g.fu != 0.0 || g.fv != 0.0; })) {
      relief_.store(true, std::memory_order_relaxed);
    }
  }
  bool relief() const { return relief_.load(std::memory_order_relaxed); }

 private:
  std::unique_ptr<golden::GradientSource> inner_;
  mutable std::atomic<bool> relief_{false};
};

}  // namespace

BumpPlan::BumpPlan(std::unique_ptr<golden::GradientSource> gradients, golden::Edge edge,
                   std::string description, std::string flat_warning)
    : watch_(std::make_shared<ReliefWatch>(std::move(gradients))),
      edge_(edge),
      description_(std::move(description)),
      flat_warning_(std::move(flat_warning)) {}

const golden::GradientSource& BumpPlan::gradients() const { return *watch_; }

std::string BumpPlan::description() const {
  const auto& watch = static_cast<const ReliefWatch&>(*watch_);
  return watch.relief() ? description_ : description_ + flat_warning_;
}

BumpPlan plan_bump_source(const BumpSourceOptions& o, Size default_size) {
  const golden::Edge edge = *golden::parse_edge(o.edge);
  const golden::Filter filter = *golden::parse_filter(o.filter);
  const bool normal_map = !o.normal_map.empty();
  double scale = normal_map ? 1.0 : 4.0;
  if (!o.bump_scale.empty()) {
    scale = require_range("--bump-scale", parse_number("--bump-scale", o.bump_scale),
                          -kMaxBumpScale, kMaxBumpScale);
  }
  if (!o.map_size.empty() && bump_source_is_file(o)) {
    throw UsageError("--map-size applies to built-in maps; a file has its own size");
  }
  std::unique_ptr<golden::GradientSource> gradients;
  std::string description;
  if (normal_map) {
    const Rgb8Image rgb = load_rgb8_png(o.normal_map);
    golden::Grid<golden::Rgb8> texels(rgb.width, rgb.height);
    for (std::size_t k = 0; k < rgb.data.size(); ++k) {
      texels.data[k] = {rgb.data[k].r, rgb.data[k].g, rgb.data[k].b};
    }
    golden::GradientMap map;
    try {
      map = golden::gradients_from_rgb8(texels);
    } catch (const golden::InputError& e) {
      throw FileError("'" + o.normal_map + "': " + e.what());
    }
    for (auto& g : map.data) g = {scale * g.fu, scale * g.fv};
    gradients = std::make_unique<golden::GradientMapSource>(std::move(map));
    description = "normal map " + o.normal_map;
  } else {
    std::shared_ptr<const golden::HeightRows> heights;
    if (!o.height_map.empty()) {
      heights = std::make_shared<golden::HeightMapRows>(load_height_map(o.height_map));
      description = "height map " + o.height_map;
    } else {
      const Size size = o.map_size.empty()
                            ? default_size
                            : parse_size("--map-size", o.map_size, kMaxImageDimension);
      heights = golden::builtin_height_rows(o.builtin, size.width, size.height);
      if (!heights) throw UsageError("--bump: no built-in map named '" + o.builtin + "'");
      description = o.builtin;
    }
    gradients =
        std::make_unique<golden::HeightGradientSource>(std::move(heights), filter, edge, scale);
    description += ", " + o.filter;
  }
  description += " " + std::to_string(gradients->width()) + "x" +
                 std::to_string(gradients->height()) + ", scale " + format_scale(scale) + ", " +
                 o.edge;
  // A built-in pattern smaller than its features comes out without relief
  // (bricks at 8x8: all mortar); the summaries say so.
  std::string warning;
  if (scale != 0.0) {
    warning = " (warning: flat, every gradient is 0";
    if (!bump_source_is_file(o)) warning += "; a larger --map-size gives the pattern relief";
    warning += ")";
  }
  return BumpPlan(std::move(gradients), edge, std::move(description), std::move(warning));
}

BumpSource load_bump_source(const BumpSourceOptions& o, Size default_size) {
  const BumpPlan plan = plan_bump_source(o, default_size);
  BumpSource b;
  b.gradients = golden::gradient_map(plan.gradients());
  b.edge = plan.edge();
  b.description = plan.description();
  return b;
}

}  // namespace bm::cli
