#include "bm/cli/normal_map_command.hpp"

#include <CLI/CLI.hpp>
#include <ostream>

#include "bm/cli/image_io.hpp"
#include "bm/cli/input_output_paths.hpp"
#include "bm/cli/intensity_image.hpp"
#include "bm/golden/normal_map.hpp"

namespace bm::cli {

CLI::App* add_normal_map_command(CLI::App& app, NormalMapOptions& o) {
  CLI::App* cmd = app.add_subcommand(
      "normal-map", "Bake a height map (file or built-in) into an RGB8 normal-map PNG");
  add_bump_source_options(*cmd, o.bump);
  cmd->add_option("--out", o.out, "Output RGB8 .png")->required();
  return cmd;
}

void run_normal_map(const NormalMapOptions& o, std::ostream& out) {
  if (!o.bump.normal_map.empty()) {
    throw UsageError("normal-map: the input must be a height map, not --normal-map");
  }
  // The bytes are PNG whatever the name says; a name that says otherwise
  // would mislead every later reader.
  if (lower_extension(o.out) != ".png") {
    throw UsageError("--out: '" + o.out + "' must end in .png; normal-map writes an RGB8 PNG");
  }
  refuse_overwriting_inputs({{"--out", o.out}}, {{"--height-map", o.bump.height_map}});
  const BumpSource bump = load_bump_source(o.bump, {256, 256});
  const golden::NormalMap normals = golden::normal_map_from_gradients(bump.gradients);
  Rgb8Image rgb(normals.width, normals.height);
  for (std::size_t k = 0; k < normals.data.size(); ++k) {
    const golden::Rgb8 c = golden::encode_rgb8(normals.data[k]);
    rgb.data[k] = {c[0], c[1], c[2]};
  }
  write_png(o.out, rgb);
  out << "bumpsim normal-map: " << bump.description << " -> " << o.out << "\n";
}

}  // namespace bm::cli
