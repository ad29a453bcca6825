#include "bm/cli/angular_map_command.hpp"

#include <CLI/CLI.hpp>
#include <fstream>
#include <ostream>

#include "bm/cli/atomic_file.hpp"
#include "bm/cli/input_output_paths.hpp"
#include "bm/cli/intensity_image.hpp"
#include "bm/cli/option_values.hpp"
#include "bm/cli/params_file.hpp"
#include "bm/golden/normal_map.hpp"
#include "bm/model/host_interface.hpp"
#include "bm/model/metrics.hpp"
#include "bm/model/tables.hpp"

namespace bm::cli {

CLI::App* add_angular_map_command(CLI::App& app, AngularMapOptions& o) {
  CLI::App* cmd = app.add_subcommand(
      "angular-map",
      "Convert a height or normal map into the angular unit's bump texture (theta_n, phi_n "
      "codes) as a $readmemh file: word = theta << phi_bits | phi, row 0 first");
  add_bump_source_options(*cmd, o.bump);
  cmd->add_option("--params", o.params, "Parameter file (JSON): host.texel_theta_bits, ...");
  cmd->add_option("--out", o.out, "Output .memh file")->required();
  return cmd;
}

void run_angular_map(const AngularMapOptions& o, std::ostream& out) {
  // $readmemh text under an image's name would mislead every later reader.
  if (lower_extension(o.out) != ".memh") {
    throw UsageError("--out: '" + o.out + "' must end in .memh; angular-map writes $readmemh text");
  }
  refuse_overwriting_inputs({{"--out", o.out}}, {{"--height-map", o.bump.height_map},
                                                 {"--normal-map", o.bump.normal_map},
                                                 {"--params", o.params}});
  const model::Params p = load_params(o.params);
  const BumpSource bump = load_bump_source(o.bump, {256, 256});
  const golden::NormalMap normals = golden::normal_map_from_gradients(bump.gradients);
  const model::AngularTexture texture = model::quantize_texture(bump.gradients, p);
  const int tb = p.host.texel_theta_bits, pb = p.host.texel_phi_bits;
  std::vector<std::int64_t> words;
  words.reserve(texture.texels());
  for (int j = 0; j < texture.height; ++j) {
    for (int i = 0; i < texture.width; ++i) {
      words.push_back(
          static_cast<std::int64_t>(model::pack_texel(texture.at(i, j), texture.format())));
    }
  }
  const std::string text =
      model::readmemh(words, tb + pb,
                      "bumpsim angular texture " + std::to_string(texture.width) + "x" +
                          std::to_string(texture.height) + ", theta " + std::to_string(tb) +
                          " bits over [0, pi/2), phi " + std::to_string(pb) +
                          " bits over the circle; " + bump.description);
  write_text_atomically(o.out, text);
  const model::AngleError e = model::texel_normal_error(normals, p);
  out << "bumpsim angular-map: " << bump.description << " -> " << o.out << " (" << texture.width
      << "x" << texture.height << " texels of " << tb + pb << " bits); normal error max "
      << e.max_degrees << " deg, 99th percentile " << e.p99_degrees << " deg\n";
}

}  // namespace bm::cli
