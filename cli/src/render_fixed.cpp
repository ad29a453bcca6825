// `bumpsim render --impl fixed`: the datapath's image beside the float
// references it is judged against.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <ostream>
#include <string>
#include <vector>

#include "bm/cli/image_io.hpp"
#include "bm/cli/intensity_image.hpp"
#include "bm/cli/output_set.hpp"
#include "bm/cli/params_file.hpp"
#include "bm/cli/render_command.hpp"
#include "bm/model/fixed_render.hpp"
#include "bm/model/metrics.hpp"

namespace bm::cli {

namespace {

void print_error_row(std::ostream& out, const std::string& name, const model::CodeError& e) {
  out << "  " << std::left << std::setw(32) << name << std::right << std::fixed
      << std::setprecision(0) << "max " << std::setw(3) << e.max_abs << " LSB, mean "
      << std::setprecision(3) << e.mean_abs << ", exact " << std::setprecision(2) << e.exact_percent
      << "%, within 1 LSB " << e.within_one_percent << "%, PSNR ";
  if (std::isinf(e.psnr_db)) {
    out << "inf";
  } else {
    out << std::setprecision(2) << e.psnr_db << " dB";
  }
  out << "\n";
}

// One frame: the datapath's image written to `path`, and its figures.
void render_fixed_frame(const RenderJob& job, const model::Params& p, OutputSet& files,
                        const std::string& path, const std::string& label, std::ostream& out) {
  const int bits = p.angular_unit.output_bits;
  golden::RenderSettings s = job.settings;
  // The float references sample as the hardware does.
  s.sampler = p.angular_unit.sampler;
  s.blend = golden::BlendDomain::kVector;
  const auto start = std::chrono::steady_clock::now();
  const model::FixedRenderResult fixed = model::render_fixed(job.scene, job.texture, s, p);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  s.method = golden::Method::kAngular;
  s.light_vector = golden::LightVector::kInterpolated;
  const golden::RenderResult angular = golden::render(job.scene, job.texture, s);
  s.method = golden::Method::kBlinn;
  const golden::RenderResult blinn = golden::render(job.scene, job.texture, s);
  write_code_image(files, "--out", path, fixed.codes, bits);

  const model::DatapathCounters& c = fixed.counters;
  out << " " << label << (label.empty() ? " " : ": ") << "wrote " << path << ": " << c.fragments
      << " fragments, " << c.triangles << " triangles, " << std::fixed << std::setprecision(1)
      << ms << " ms; tables " << std::setprecision(0) << model::total_table_bytes(p)
      << " bytes\n"
      << "  " << describe_visibility(fixed.raster, s.depth) << "\n";
  print_error_row(out, "quantization (vs float angular)",
                  model::compare_codes(fixed.codes, model::reference_codes(angular.image, bits),
                                       angular.covered, bits));
  print_error_row(out, "total (vs Blinn)",
                  model::compare_codes(fixed.codes, model::reference_codes(blinn.image, bits),
                                       blinn.covered, bits));
  print_error_row(
      out, "algorithmic (angular vs Blinn)",
      model::compare_codes(model::reference_codes(angular.image, bits),
                           model::reference_codes(blinn.image, bits), blinn.covered, bits));
  out << "  saturations: L1 " << c.l1_saturated << ", L2 " << c.l2_saturated << ", renormalize "
      << c.renorm_saturated << ", A3 " << c.a3_saturated << "; output clipped at full scale "
      << c.output_clipped << "\n";
}

}  // namespace

void run_render_fixed(const RenderOptions& o, std::ostream& out) {
  if (o.method != "all" && o.method != "angular") {
    throw UsageError("--impl fixed implements the angular method, not --method " + o.method);
  }
  // The datapath's A1 takes the interpolated light vector's direction, which
  // is the renormalized treatment; it samples the nearest texel.
  if (o.light_vector != "renormalized") {
    throw UsageError("--light-vector " + o.light_vector +
                     ": --impl fixed takes the interpolated vector's direction (renormalized); "
                     "the other treatments are golden's");
  }
  // The hardware blends texel vectors (DATAPATH.md 5a); --sampler, when
  // given, replaces the parameter set's angular_unit.sampler.
  if (o.blend != "vector") {
    throw UsageError("--blend " + o.blend +
                     ": the datapath blends texel vectors (DATAPATH.md 5a); angle blending is "
                     "golden's");
  }
  if (o.supersample != 1) throw UsageError("--supersample applies to golden's blinn");
  model::Params p = load_params(o.params);
  if (!o.sampler.empty()) p.angular_unit.sampler = *golden::parse_sampler_mode(o.sampler);
  const int bits = p.angular_unit.output_bits;
  if (bits > 8 && image_format_of("--out", o.out) == ImageFormat::kPng) {
    throw UsageError("--out: an 8-bit PNG cannot hold " + std::to_string(bits) +
                     "-bit output codes; write .pfm");
  }
  RenderJob job = prepare_render(o);
  const std::vector<golden::Camera> cameras = frame_cameras(job.scene, o.view);
  const int frames = static_cast<int>(cameras.size());
  print_import_summary(out, "bumpsim render --impl fixed", job);
  out << "bumpsim render --impl fixed: " << describe(job, o);
  if (frames > 1) out << ", " << frames << " frames";
  out << "\n";
  std::vector<NamedPath> outputs;
  for (int k = 0; k < frames; ++k) outputs.push_back({"--out", frame_path(o.out, k, frames)});
  refuse_overwriting_inputs(outputs, render_inputs(o, "--params", o.params));
  // All frames or none: they appear together when the last one is written.
  OutputSet files;
  for (int k = 0; k < frames; ++k) {
    job.scene.camera = cameras[static_cast<std::size_t>(k)];
    render_fixed_frame(job, p, files, frame_path(o.out, k, frames), frame_label(k, frames), out);
  }
  files.commit();
}

}  // namespace bm::cli
