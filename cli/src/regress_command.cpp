#include "bm/cli/regress_command.hpp"

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <ostream>

#include "bm/cli/atomic_file.hpp"
#include "bm/cli/hardware_build.hpp"
#include "bm/cli/number_text.hpp"
#include "bm/cli/option_values.hpp"
#include "bm/cli/params_file.hpp"
#include "bm/cli/random_hardware.hpp"
#include "bm/cli/random_hardware_regress.hpp"
#include "bm/cli/render_command.hpp"
#include "bm/model/params_json.hpp"
#include "bm/model/precision.hpp"
#include "bm/model/rtl_build.hpp"
#include "bm/model/texel_filter.hpp"
#include "bm/tb/regression.hpp"
#include "bm/tb/synthetic_frames.hpp"

namespace bm::cli {

namespace {

const std::vector<std::string> kSceneNames = {"flat",   "plane",   "sphere", "torus",
                                              "banded", "corners", "random", "all"};

struct Frame {
  std::string name;
  // Scenes' (shared by the frames of a camera path); synthetic frames own theirs.
  std::shared_ptr<const model::AngularTexture> texture;
  // A filtering sampler's vector mip chain of the same bump map.
  std::shared_ptr<const model::VectorMipChain> mips;
  model::HostStream host;
  std::unique_ptr<tb::SyntheticFrame> synthetic;
  const model::HostStream& stream() const { return synthetic ? synthetic->host : host; }
};

double probability(const std::string& option, const std::string& text) {
  const double v = parse_number(option, text);
  if (!(v >= 0.0 && v <= 1.0)) {
    throw UsageError(option + ": '" + text + "' is not a probability in [0, 1]");
  }
  return v;
}

// Builds p's hardware in the cache (or finds it there) and runs this command
// line in the program built for it, which has the build; does not return.
[[noreturn]] void hand_on_to_verilated_build(const RegressOptions& o, const model::Params& p,
                                             std::ostream& err) {
  const std::string cache = o.build_cache.empty() ? default_hardware_cache() : o.build_cache;
  err << "regress: no build here has this hardware; running hw_" << hardware_hash(p)
      << " of the build cache " << cache << " (verilated there the first time: minutes)\n"
      << std::flush;
  const HardwareBuild b = build_hardware(p, cache, o.build_jobs);
  if (b.verilated)
    err << "regress: " << b.name << " verilated in " << fixed(b.seconds, 0) << " s\n";
  err.flush();
  std::vector<std::string> args = o.command_line;
  if (args.empty()) throw std::logic_error("regress: no command line to hand on");
  args[0] = b.runner;
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::cout.flush();
  ::execv(b.runner.c_str(), argv.data());
  throw std::runtime_error("cannot run '" + b.runner + "': " + std::strerror(errno));
}

}  // namespace

CLI::App* add_regress_command(CLI::App& app, RegressOptions& o) {
  CLI::App* cmd = app.add_subcommand(
      "regress",
      "RTL regression: frames through the Verilated pipeline against the datapath's values and "
      "the TLM model's cycles (--verilate: of any hardware; --random-hardware N: of N random "
      "hardware configurations); exits 1 on any mismatch");
  cmd->add_option("--scene", o.scenes,
                  "flat, plane, sphere, torus (the standard scenes), banded (five draws with "
                  "their own materials, state changes between them), corners (directed corner "
                  "cases), random (constrained-random words and state changes), all, or a scene "
                  "file .gltf, .glb or .obj (drawn as render draws it, with its own materials, "
                  "ambient 0.05); repeatable (default all)")
      ->check(CLI::Validator(
          [](std::string& value) -> std::string {
            if (is_scene_file(value) ||
                std::find(kSceneNames.begin(), kSceneNames.end(), value) != kSceneNames.end()) {
              return {};
            }
            return "'" + value + "' is neither a frame name nor a scene file (.gltf, .glb, .obj)";
          },
          "SCENE", "scene"));
  cmd->add_option("--shininess", o.shininess,
                  "Specular exponent in [1, 1024] of the frames' first material, written "
                  "through the configuration port (banded brings its own)")
      ->capture_default_str();
  cmd->add_option("--size", o.size, "Image size WxH of the scenes, at most 4096x4096")
      ->capture_default_str();
  add_view_options(*cmd, o.view);
  CLI::Option* params =
      cmd->add_option("--params", o.params,
                      "Parameter file; its hardware (widths, tables, latencies, depths, pipes) "
                      "must be one the RTL was built for, or see --verilate (default: the "
                      "defaults)");
  cmd->add_option("--seeds", o.seeds,
                  "X seeds 1..N (registers without reset start random); their results must "
                  "agree")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  cmd->add_option("--backpressure", o.backpressure,
                  "Probability in [0, 1) that the sink is not ready on a cycle (default: the "
                  "parameter set's; at 1 it would never be)");
  cmd->add_option("--bubbles", o.bubbles,
                  "Probability in [0, 1) of a one-cycle source bubble before a fragment");
  cmd->add_option("--pattern-seed", o.pattern_seed,
                  "Seed of the source and sink patterns (microarchitecture.seed)")
      ->check(CLI::Range(0, 1 << 24));
  cmd->add_option("--random-triangles", o.random_triangles, "Triangles of the random frame")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  cmd->add_option("--reset-at", o.reset_at,
                  "Reset the pipeline on this cycle of a first pass, then run the whole frame")
      ->check(CLI::Range(0LL, 1LL << 40));
  cmd->add_option("--wave-dir", o.wave_dir,
                  "Directory for the FST waveform written around a frame's first mismatch")
      ->capture_default_str();
  cmd->add_option("--report", o.report, "Write the results as JSON");
  CLI::Option* coverage =
      cmd->add_option("--coverage", o.coverage_dir,
                      "Run the coverage build (configured with -DBM_RTL_COVERAGE=ON) and write "
                      "its line and toggle points to DIR/<frame>_seed<N>.dat for "
                      "verilator_coverage");
  cmd->add_flag("--verilate", o.verilate,
                "When no build here has the parameter set's hardware, verilate it into the "
                "build cache (once per hardware: minutes) and run the regression there");
  cmd->add_option("--build-cache", o.build_cache,
                  "The build cache of --verilate and --random-hardware, a folder per hardware "
                  "hash (default: <build>/hardware)");
  cmd->add_option("--build-jobs", o.build_jobs,
                  "Parallel compiles of a verilation (default: the cores)")
      ->check(CLI::Range(1, 256));
  CLI::Option* random =
      cmd->add_option("--random-hardware", o.random_hardware,
                      "Regress N random legal hardware configurations (every hardware key: "
                      "widths, roundings, tables, renormalization, domain, sampler, pipes, "
                      "latencies, intervals, depths, state buffers) under random backpressure, "
                      "bubbles and texture memory, each verilated once into the build cache; "
                      "each configuration's parameter file, log and report go to "
                      "--out-dir/config-<k>/, and a failing one's rerun command is printed")
          ->check(CLI::Range(1, 10000));
  random->excludes(params)->excludes(coverage);
  cmd->add_option("--seed", o.seed, "Seed of the --random-hardware draw")
      ->check(CLI::Range(0ULL, 1ULL << 62))
      ->capture_default_str();
  cmd->add_option("--engine", o.engine,
                  "--random-hardware on local (verilations one at a time, --jobs regressions "
                  "beside them) or slurm (a job-array task per configuration; the build "
                  "cache, --out-dir and this program must be on a file system the nodes share)")
      ->check(CLI::IsMember({"local", "slurm"}))
      ->capture_default_str();
  cmd->add_option("--jobs", o.jobs, "Local engine: regressions at once")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  cmd->add_option("--out-dir", o.out_dir, "Folder of the --random-hardware configurations")
      ->capture_default_str();
  cmd->add_option("--partition", o.partition, "Slurm partition");
  cmd->add_option("--time", o.time, "Slurm time limit per configuration")->capture_default_str();
  cmd->add_option("--mem", o.mem, "Slurm memory per configuration")->capture_default_str();
  return cmd;
}

bool run_regress(const RegressOptions& o, std::ostream& out, std::ostream& err) {
  if (o.random_hardware > 0) return run_random_hardware_regress(o, out, err);
  model::Params p = load_params(o.params);
  // Both patterns need a chance of a ready cycle: a probability of 1 would
  // hold the sink (or the source) for ever.
  const auto below_one = [](const char* option, const std::string& text) {
    const double q = probability(option, text);
    if (q >= 1.0) {
      throw UsageError(std::string(option) + ": " + text +
                       " is outside [0, 1): at 1 nothing would ever pass");
    }
    return q;
  };
  if (!o.backpressure.empty()) {
    p.microarchitecture.sink_ready_probability = 1.0 - below_one("--backpressure", o.backpressure);
  }
  if (!o.bubbles.empty()) {
    p.microarchitecture.source_bubble_probability = below_one("--bubbles", o.bubbles);
  }
  if (o.pattern_seed >= 0) p.microarchitecture.seed = o.pattern_seed;
  const double shininess =
      require_range("--shininess", parse_number("--shininess", o.shininess), 1, 1024);
  const golden::DepthTest depth = depth_test(o.view);
  model::validate(p);
  std::string why;
  const bool coverage = !o.coverage_dir.empty();
  const tb::RtlBuild* build = tb::find_rtl_build(p, why, coverage);
  const bool verilate =
      build == nullptr && o.verilate && !coverage && model::rtl_pipe_latency_error(p).empty();
  if (build == nullptr && !verilate) {
    throw UsageError((o.params.empty() ? "defaults" : o.params) + ": " + why +
                     (coverage || o.verilate ? "" : " (or pass --verilate)"));
  }
  const Size size = parse_size("--size", o.size, 4096);
  require_writable_directory("--report", o.report);
  if (coverage) require_writable_directory("--coverage", o.coverage_dir + "/points.dat");
  if (verilate) {
    hand_on_to_verilated_build(o, p, err);
    return false;  // not reached
  }

  std::vector<std::string> names = o.scenes.empty() ? std::vector<std::string>{"all"} : o.scenes;
  std::vector<std::string> wanted;
  for (const std::string& n : names) {
    if (n == "all") {
      for (const char* s : {"flat", "plane", "sphere", "torus", "banded", "corners", "random"}) {
        wanted.push_back(s);
      }
    } else {
      wanted.push_back(n);
    }
  }

  // Frames first, so that a bad option stops before any run.
  std::vector<std::unique_ptr<Frame>> frames;
  std::vector<model::SceneSetup> scenes;
  bool any_scene = false;
  for (const std::string& n : wanted) {
    any_scene |= n != "corners" && n != "random" && !is_scene_file(n);
  }
  if (any_scene) {
    scenes = model::standard_scene_setups(size.width, size.height);
    for (model::SceneSetup& s : scenes) s.settings.material.shininess = shininess;
    scenes.push_back(
        model::make_scene_setup(golden::SceneKind::kBanded, "bricks", size.width, size.height));
    for (model::SceneSetup& s : scenes) s.settings.depth = depth;
  }
  // A scene's frames: one per camera of --frames / --orbit / --camera.
  auto add_scene_frames = [&](const std::string& name, golden::Scene scene,
                              const golden::BumpTexture& bump,
                              const golden::RenderSettings& settings) {
    const auto texture =
        std::make_shared<const model::AngularTexture>(model::quantize_texture(bump.gradients, p));
    std::shared_ptr<const model::VectorMipChain> mips;
    if (p.angular_unit.sampler != golden::SamplerMode::kNearest) {
      mips = std::make_shared<const model::VectorMipChain>(model::texel_mip_chain(bump, p));
    }
    const std::vector<golden::Camera> cameras = frame_cameras(scene, o.view);
    const int count = static_cast<int>(cameras.size());
    for (int k = 0; k < count; ++k) {
      scene.camera = cameras[static_cast<std::size_t>(k)];
      auto f = std::make_unique<Frame>();
      f->name = name + (count > 1 ? "@" + std::to_string(k) : "");
      f->texture = texture;
      f->mips = mips;
      f->host = model::build_host_stream(scene, *texture, bump.edge, settings, p, mips.get());
      frames.push_back(std::move(f));
    }
  };
  for (const std::string& n : wanted) {
    if (is_scene_file(n)) {
      // The standard scenes' set-up (ambient 0.05, the angular method with
      // interpolated light vectors) with the file's materials, camera, light
      // and bump map.
      RenderOptions ro;
      ro.scene = n;
      ro.size = o.size;
      ro.ambient = "0.05";
      ro.light_vector = "interpolated";
      ro.view = o.view;
      RenderJob job = prepare_render(ro);
      job.settings.method = golden::Method::kAngular;
      print_import_summary(out, "regress", job);
      add_scene_frames(n, std::move(job.scene), job.texture, job.settings);
    } else if (n == "corners" || n == "random") {
      auto f = std::make_unique<Frame>();
      f->name = n;
      f->synthetic = n == "corners" ? tb::corner_frame(p, shininess)
                                    : tb::random_frame(p, shininess, 1, o.random_triangles);
      frames.push_back(std::move(f));
    } else {
      for (const model::SceneSetup& s : scenes) {
        if (s.name.rfind(n + "/", 0) == 0) add_scene_frames(s.name, s.scene, s.bump, s.settings);
      }
    }
  }

  out << "RTL regression: build " << build->name << ", " << p.microarchitecture.pipes
      << " pipe(s), sink ready " << fixed(p.microarchitecture.sink_ready_probability, 3)
      << ", source bubbles " << fixed(p.microarchitecture.source_bubble_probability, 3)
      << ", memory latency " << p.microarchitecture.memory_latency
      << (p.microarchitecture.cache_bytes > 0 ? ", cache" : "") << ", " << o.seeds
      << " X seed(s)\n";
  bool clean = true;
  std::int64_t compared = 0, values = 0, cycles = 0;
  nlohmann::ordered_json report;
  report["build"] = build->name;
  report["params"] = model::to_json(p);
  report["frames"] = nlohmann::json::array();
  for (const auto& f : frames) {
    tb::RegressionOptions ro;
    ro.x_seeds.clear();
    for (int s = 1; s <= o.seeds; ++s) ro.x_seeds.push_back(static_cast<std::uint32_t>(s));
    ro.reset_at = o.reset_at;
    std::string safe = f->name;
    for (char& c : safe) {
      if (c == '/') c = '_';
    }
    ro.wave_path = o.wave_dir + "/regress_" + safe + "_mismatch.fst";
    if (coverage) ro.coverage_prefix = o.coverage_dir + "/" + safe + "_";
    err << "regress: " << f->name << " (" << f->stream().fragments.size() << " fragments";
    if (!f->synthetic) err << "; " << describe_visibility(f->host.raster, depth);
    err << ")\n";
    const tb::RegressionResult r = tb::run_regression(*build, f->stream(), p, ro);
    nlohmann::ordered_json jf;
    jf["frame"] = f->name;
    jf["fragments"] = r.fragments;
    if (!f->synthetic) {
      jf["depth"] = golden::to_string(depth);
      jf["overdraw"] = golden::overdraw(f->host.raster);
    }
    jf["seeds_agree"] = r.seeds_agree;
    jf["seeds"] = nlohmann::json::array();
    for (const tb::SeedResult& s : r.seeds) {
      const double fps =
          s.wall_seconds > 0 ? static_cast<double>(s.board.compared) / s.wall_seconds : 0;
      const double cps =
          s.wall_seconds > 0 ? static_cast<double>(s.harness.cycles) / s.wall_seconds : 0;
      out << "  " << f->name << " seed " << s.x_seed << ": " << s.board.compared
          << " fragments compared, " << s.board.value_mismatches << " value mismatches, "
          << s.board.cycle_mismatches << " cycle mismatches";
      if (s.board.lost) out << ", " << s.board.lost << " lost";
      if (s.board.extra) out << ", " << s.board.extra << " extra";
      out << "; " << s.harness.cycles << " cycles, " << fixed(s.wall_seconds, 2) << " s ("
          << si(fps, 1) << "fragments/s, " << si(cps, 1) << "cycles/s)\n";
      for (const tb::Mismatch& m : s.board.first) out << "    " << tb::describe(m) << "\n";
      // Every stage's accepts against the TLM's stamps: the earliest
      // mismatching stage is where a timing error starts.
      nlohmann::json stage_json;
      std::int64_t stage_total = 0;
      for (int k = 0; k < tb::kComparedStages; ++k) {
        stage_json[tb::stage_name(static_cast<tb::Stage>(k))] = s.board.stage_mismatches[static_cast<std::size_t>(k)];
        stage_total += s.board.stage_mismatches[static_cast<std::size_t>(k)];
      }
      if (stage_total > 0) {
        out << "    stage accepts: " << stage_total << " of " << s.board.stage_accepts_compared
            << " differ from the TLM's stamps; first at\n";
        for (const tb::StageMismatch& m : s.board.first_stage) {
          out << "      " << tb::describe(m) << "\n";
        }
      }
      for (const std::string& e : s.harness.errors) out << "    error: " << e << "\n";
      values += s.board.value_mismatches;
      cycles += s.board.cycle_mismatches + stage_total;
      jf["seeds"].push_back({{"x_seed", s.x_seed},
                             {"compared", s.board.compared},
                             {"value_mismatches", s.board.value_mismatches},
                             {"cycle_mismatches", s.board.cycle_mismatches},
                             {"stage_accepts_compared", s.board.stage_accepts_compared},
                             {"stage_mismatches", stage_json},
                             {"lost", s.board.lost},
                             {"extra", s.board.extra},
                             {"errors", s.harness.errors},
                             {"cycles", s.harness.cycles},
                             {"wall_seconds", s.wall_seconds}});
    }
    if (!r.seeds_agree) out << "  " << f->name << ": the X seeds gave different results\n";
    if (!r.waveform.empty()) out << "  waveform around the first mismatch: " << r.waveform << "\n";
    compared += r.fragments;
    jf["clean"] = r.clean();
    report["frames"].push_back(jf);
    clean &= r.clean();
  }
  report["clean"] = clean;
  if (!o.report.empty()) write_text_atomically(o.report, report.dump(2) + "\n");
  out << (clean ? "PASS" : "FAIL") << ": " << compared << " fragments compared under " << o.seeds
      << " X seed(s), " << values << " value mismatches, " << cycles << " cycle mismatches\n";
  return clean;
}

}  // namespace bm::cli
