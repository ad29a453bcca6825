#include "bm/cli/precision_command.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <optional>
#include <ostream>
#include <sstream>

#include "bm/cli/atomic_file.hpp"
#include "bm/cli/error_maps.hpp"
#include "bm/cli/image_io.hpp"
#include "bm/cli/input_output_paths.hpp"
#include "bm/cli/number_text.hpp"
#include "bm/cli/option_values.hpp"
#include "bm/cli/output_set.hpp"
#include "bm/cli/parallel.hpp"
#include "bm/cli/params_file.hpp"
#include "bm/cli/svg_plot.hpp"
#include "bm/cli/sweep.hpp"
#include "bm/model/filter_study.hpp"
#include "bm/model/params_json.hpp"
#include "bm/model/precision.hpp"
#include "bm/model/width_proposal.hpp"

namespace bm::cli {

namespace {

using nlohmann::json;
using nlohmann::ordered_json;

constexpr int kMaxStudySize = 1024;

struct Point {
  std::string label;
  json values;  // the swept keys and their values at this point
  model::Params params;
  model::PointResult result;
};

// A PSNR is infinite when the images are identical; JSON has no infinity:
// psnr_db is then null and exact true.
ordered_json error_json(const model::CodeError& e) {
  ordered_json j;
  j["pixels"] = e.pixels;
  j["max_abs_lsb"] = e.max_abs;
  j["mean_abs_lsb"] = e.mean_abs;
  j["mean_signed_lsb"] = e.mean_signed;
  j["exact_percent"] = e.exact_percent;
  j["within_one_lsb_percent"] = e.within_one_percent;
  j["exact"] = std::isinf(e.psnr_db);
  j["psnr_db"] = std::isinf(e.psnr_db) ? ordered_json(nullptr) : ordered_json(e.psnr_db);
  j["histogram"] = {{"min_lsb", e.histogram_min}, {"pixels", e.histogram}};
  return j;
}

// "-1:480 0:60000 +1:510": the pixels of each signed error.
std::string histogram_text(const model::CodeError& e) {
  std::ostringstream s;
  for (std::size_t i = 0; i < e.histogram.size(); ++i) {
    if (e.histogram[i] == 0) continue;
    const int lsb = e.histogram_min + static_cast<int>(i);
    s << (s.tellp() > 0 ? " " : "") << (lsb > 0 ? "+" : "") << lsb << ":" << e.histogram[i];
  }
  return s.str();
}

std::string psnr_text(double db) {
  if (std::isinf(db)) return "inf";
  std::ostringstream s;
  s << std::fixed << std::setprecision(2) << db;
  return s.str();
}

std::int64_t saturations(const model::SceneResult& s) {
  return s.counters.l1_saturated + s.counters.l2_saturated + s.counters.renorm_saturated +
         s.counters.a3_saturated;
}

std::vector<Point> make_points(const PrecisionOptions& o, std::vector<SweepAxis>& axes) {
  const json base = model::to_json(load_params(o.params));
  for (const std::string& spec : o.sweeps) axes.push_back(parse_sweep(spec));
  const std::vector<json> expanded = expand_points(base, axes);
  std::vector<Point> points(expanded.size());
  for (std::size_t k = 0; k < expanded.size(); ++k) {
    Point& p = points[k];
    p.label = axes.empty() ? "base" : point_label(axes, expanded[k]);
    for (const SweepAxis& a : axes) {
      p.values[a.key] = expanded[k].at(json::json_pointer("/" + a.key.substr(0, a.key.find('.')) +
                                                          "/" + a.key.substr(a.key.find('.') + 1)));
    }
    // Every point is checked before any work starts.
    try {
      p.params = model::params_from_json(expanded[k]);
    } catch (const model::ParamError& e) {
      throw model::ParamError("sweep point " + p.label + ": " + e.what());
    }
  }
  return points;
}

std::string csv(const std::vector<SweepAxis>& axes, const std::vector<Point>& points) {
  std::ostringstream s;
  s << "point";
  for (const SweepAxis& a : axes) s << "," << a.key;
  s << ",table_bytes,quant_max_lsb,quant_mean_lsb,quant_bias_lsb,quant_exact_pct,quant_within1_pct,"
       "quant_psnr_db,total_max_lsb,total_mean_lsb,total_within1_pct,total_psnr_db,"
       "normal_err_max_deg,normal_err_p99_deg,light_length_min,saturations,output_clipped,"
       "meets_targets\n";
  for (const Point& p : points) {
    const model::PointResult& r = p.result;
    std::int64_t sat = 0, clipped = 0;
    for (const model::SceneResult& sr : r.scenes) {
      sat += saturations(sr);
      clipped += sr.counters.output_clipped;
    }
    s << '"' << p.label << '"';
    for (const SweepAxis& a : axes) {
      const json& v = p.values.at(a.key);
      s << "," << (v.is_string() ? v.get<std::string>() : v.dump());
    }
    s << "," << r.table_bytes << "," << r.quantization.max_abs << "," << r.quantization.mean_abs
      << "," << r.quantization.mean_signed << "," << r.quantization.exact_percent << "," << r.quantization.within_one_percent << ","
      << psnr_text(r.quantization.psnr_db) << "," << r.total.max_abs << "," << r.total.mean_abs
      << "," << r.total.within_one_percent << "," << psnr_text(r.total.psnr_db) << ","
      << r.normal.max_degrees << "," << r.normal.p99_degrees << "," << r.min_light_length << ","
      << sat << "," << clipped << "," << (r.meets_targets ? "yes" : "no") << "\n";
  }
  return s.str();
}

ordered_json report_json(const PrecisionOptions& o, const std::vector<SweepAxis>& axes,
                         const std::vector<Point>& points,
                         const std::vector<model::StudyScene>& scenes, const model::Targets& t,
                         const Point* cheapest, const std::vector<model::FilterError>& filters) {
  ordered_json j;
  j["targets"] = {{"within_one_lsb_percent", t.within_one_percent},
                  {"psnr_db", t.psnr_db},
                  {"table_bytes", t.table_bytes}};
  j["size"] = o.size;
  for (const SweepAxis& a : axes) j["sweep"].push_back({{"key", a.key}, {"values", a.values}});
  for (const model::StudyScene& s : scenes) {
    j["scenes"].push_back(
        {{"name", s.name}, {"algorithmic_error_8bit", error_json(model::algorithmic_error(s, 8))}});
  }
  for (const Point& p : points) {
    ordered_json jp;
    jp["label"] = p.label;
    jp["values"] = p.values;
    jp["params"] = model::to_json(p.params);
    jp["table_bytes"] = p.result.table_bytes;
    jp["meets_targets"] = p.result.meets_targets;
    jp["quantization_error"] = error_json(p.result.quantization);
    jp["total_error"] = error_json(p.result.total);
    jp["normal_angle_error_deg"] = {{"max", p.result.normal.max_degrees},
                                    {"p99", p.result.normal.p99_degrees}};
    jp["light_length_min"] = p.result.min_light_length;
    for (std::size_t k = 0; k < scenes.size(); ++k) {
      const model::SceneResult& sr = p.result.scenes[k];
      jp["scenes"].push_back({{"name", scenes[k].name},
                              {"quantization_error", error_json(sr.quantization)},
                              {"total_error", error_json(sr.total)},
                              {"light_length_min", sr.min_light_length},
                              {"saturations", saturations(sr)},
                              {"output_clipped", sr.counters.output_clipped}});
    }
    j["points"].push_back(jp);
  }
  j["cheapest_meeting_targets"] = cheapest ? ordered_json(cheapest->label) : ordered_json(nullptr);
  ordered_json jf;
  jf["reference"] = "blinn, bilinear gradients, " + std::to_string(model::kFilterReferenceSupersample) + "x" +
                    std::to_string(model::kFilterReferenceSupersample) + " supersampled";
  jf["method"] = "float angular";
  jf["output_bits"] = 8;
  for (const model::FilterError& f : filters) {
    ordered_json jv;
    jv["filter"] = model::to_string(f.variant);
    jv["error"] = error_json(f.pooled);
    for (std::size_t k = 0; k < scenes.size(); ++k) {
      jv["scenes"].push_back({{"name", scenes[k].name}, {"error", error_json(f.scenes[k])}});
    }
    jf["variants"].push_back(jv);
  }
  j["texture_filtering"] = jf;
  return j;
}

// PSNR against the first swept key (when it is numeric), one series per
// combination of the other keys.
PlotSpec plot_against_bits(const std::vector<SweepAxis>& axes, const std::vector<Point>& points,
                           const model::Targets& t) {
  PlotSpec spec;
  spec.title = "Quantization error against " + axes.front().key;
  spec.x_label = axes.front().key;
  spec.y_label = "PSNR against float angular (dB)";
  spec.y_reference_lines = {t.psnr_db};
  std::map<std::string, PlotSeries> series;
  for (const Point& p : points) {
    std::string rest;
    for (std::size_t a = 1; a < axes.size(); ++a) {
      const json& v = p.values.at(axes[a].key);
      rest += (rest.empty() ? "" : " ") + axes[a].key.substr(axes[a].key.find('.') + 1) + "=" +
              (v.is_string() ? v.get<std::string>() : v.dump());
    }
    PlotSeries& s = series[rest];
    s.name = rest.empty() ? "all scenes" : rest;
    s.points.emplace_back(p.values.at(axes.front().key).get<double>(),
                          p.result.quantization.psnr_db);
  }
  for (auto& [name, s] : series) spec.series.push_back(std::move(s));
  return spec;
}

PlotSpec plot_against_bytes(const std::vector<Point>& points, const model::Targets& t) {
  PlotSpec spec;
  spec.title = "Quantization error against table memory";
  spec.x_label = "total table bytes";
  spec.y_label = "PSNR against float angular (dB)";
  spec.y_reference_lines = {t.psnr_db};
  PlotSeries meets{"meets the targets", {}}, misses{"misses a target", {}};
  std::vector<const Point*> sorted;
  for (const Point& p : points) sorted.push_back(&p);
  std::sort(sorted.begin(), sorted.end(), [](const Point* a, const Point* b) {
    return a->result.table_bytes < b->result.table_bytes;
  });
  for (const Point* p : sorted) {
    (p->result.meets_targets ? meets : misses)
        .points.emplace_back(p->result.table_bytes, p->result.quantization.psnr_db);
  }
  spec.series = {meets, misses};
  return spec;
}

}  // namespace

CLI::App* add_precision_command(CLI::App& app, PrecisionOptions& o) {
  CLI::App* cmd = app.add_subcommand(
      "precision",
      "Fixed-point precision study: evaluate a parameter set over a sweep on the standard "
      "scenes (flat/bricks, plane/ripples, sphere/bricks, torus/noise); write CSV, JSON and "
      "SVG plots; or propose the narrowest widths that meet the targets");
  cmd->add_option("--params", o.params, "Base parameter file (JSON); default: the defaults");
  cmd->add_option("--sweep", o.sweeps,
                  "key=A:B[:STEP] or key=v1,v2,... (repeatable; the points are the Cartesian "
                  "product), e.g. angular_unit.angle_bits=8:14");
  cmd->add_option("--size", o.size, "Image size WxH of each scene")->capture_default_str();
  cmd->add_option("--scenes", o.scenes, "Standard scenes to study, comma-separated")
      ->capture_default_str();
  cmd->add_option("--weights", o.weights,
                  "Weight of each scene in the pooled figures, comma-separated in --scenes order "
                  "(default: every pixel alike, so larger scenes count more)");
  cmd->add_option("--target", o.targets,
                  "within1=PERCENT, psnr=DB or bytes=N (repeatable; defaults within1=99, "
                  "psnr=45, bytes=17152): what a point must meet");
  cmd->add_option("--ambient", o.ambient, "The scenes' ambient weight")->capture_default_str();
  cmd->add_option("--specular", o.specular, "The scenes' specular weight")->capture_default_str();
  cmd->add_option("--shininess", o.shininess, "The scenes' specular exponent")
      ->capture_default_str();
  cmd->add_option("--maps", o.maps,
                  "Folder for error maps: per point and scene the signed error fixed - float "
                  "(PNG in diverging colours, PFM in LSBs), the coverage mask, and an SVG with "
                  "the legend and the error histogram");
  cmd->add_flag("--propose", o.propose,
                "Narrow the --params widths key by key while the targets hold; write the "
                "proposal to --out-dir/proposal.json and render it");
  cmd->add_option("--out-dir", o.out_dir, "Directory for precision.csv, precision.json, *.svg")
      ->capture_default_str();
  cmd->add_option("--threads", o.threads, "Worker threads (0: one per core)")
      ->check(CLI::Range(0, 256))
      ->capture_default_str();
  return cmd;
}

namespace {

// The study scenes: the standard ones named, in the order given, with the
// material of the options.
std::vector<model::SceneSetup> chosen_scenes(const PrecisionOptions& o, const Size& size) {
  std::vector<model::SceneSetup> all = model::standard_scene_setups(size.width, size.height);
  std::vector<model::SceneSetup> chosen;
  std::string known;
  for (const model::SceneSetup& s : all) known += (known.empty() ? "" : ", ") + s.name.substr(0, s.name.find('/'));
  for (const std::string& name : split(o.scenes, ',')) {
    auto it = std::find_if(all.begin(), all.end(), [&](const model::SceneSetup& s) {
      return s.name.substr(0, s.name.find('/')) == name;
    });
    if (it == all.end()) {
      throw UsageError("--scenes: '" + name + "' is not a standard scene (" + known + ")");
    }
    for (const model::SceneSetup& c : chosen) {
      if (c.name == it->name) throw UsageError("--scenes: '" + name + "' is named twice");
    }
    chosen.push_back(*it);
  }
  if (chosen.empty()) throw UsageError("--scenes: no scene named");
  const golden::Material m{o.ambient, o.specular, o.shininess};
  try {
    golden::validate(m);
  } catch (const std::exception& e) {
    throw UsageError(std::string("--ambient, --specular, --shininess: ") + e.what());
  }
  for (model::SceneSetup& s : chosen) s.settings.material = m;
  return chosen;
}

std::vector<double> chosen_weights(const PrecisionOptions& o, std::size_t scenes) {
  if (o.weights.empty()) return {};
  const std::vector<double> w = parse_number_list("--weights", o.weights);
  for (const double v : w) {
    if (v < 0.0) throw UsageError("--weights: " + significant(v, 6) + " is negative");
  }
  if (w.size() != scenes) {
    throw UsageError("--weights: " + std::to_string(w.size()) + " weights for " +
                     std::to_string(scenes) + " scenes (--scenes " + o.scenes + ")");
  }
  if (std::all_of(w.begin(), w.end(), [](double v) { return v == 0.0; })) {
    throw UsageError("--weights: every weight is 0");
  }
  return w;
}

model::Targets chosen_targets(const PrecisionOptions& o) {
  model::Targets t;
  for (const std::string& spec : o.targets) {
    const auto eq = spec.find('=');
    if (eq == std::string::npos) {
      throw UsageError("--target: '" + spec + "' is not NAME=VALUE (within1, psnr or bytes)");
    }
    const std::string name = spec.substr(0, eq);
    const double v = parse_number("--target " + name, spec.substr(eq + 1));
    if (name == "within1") {
      if (v < 0.0 || v > 100.0) throw UsageError("--target within1: " + spec.substr(eq + 1) + " is outside [0, 100] percent");
      t.within_one_percent = v;
    } else if (name == "psnr") {
      if (v < 0.0) throw UsageError("--target psnr: " + spec.substr(eq + 1) + " dB is negative");
      t.psnr_db = v;
    } else if (name == "bytes") {
      if (v <= 0.0) throw UsageError("--target bytes: " + spec.substr(eq + 1) + " is not positive");
      t.table_bytes = v;
    } else {
      throw UsageError("--target: unknown target '" + name + "' (within1, psnr or bytes)");
    }
  }
  return t;
}

std::string psnr_or_exact(double db) { return std::isinf(db) ? "exact" : psnr_text(db) + " dB"; }

void print_proposal(std::ostream& out, const model::WidthProposal& w) {
  const model::CodeError& b = w.base_result.quantization;
  const model::CodeError& q = w.result.quantization;
  out << "proposal (" << w.evaluations << " points rendered in " << w.passes << " pass(es)):\n";
  if (!w.base_meets_targets) {
    out << "  the base misses the targets (within 1 LSB " << std::fixed << std::setprecision(2)
        << b.within_one_percent << "%, PSNR " << psnr_or_exact(b.psnr_db) << ", "
        << std::setprecision(0) << w.base_result.table_bytes
        << " table bytes): nothing to narrow; widen it first\n";
    return;
  }
  if (w.changes.empty()) out << "  no width of the base can be narrowed\n";
  for (const model::WidthChange& c : w.changes) {
    out << "  " << std::left << std::setw(36) << c.key << std::right << c.from << " -> " << c.to
        << "\n";
  }
  out << "  rendered: within 1 LSB " << std::fixed << std::setprecision(2) << q.within_one_percent
      << "% (base " << b.within_one_percent << "%), PSNR " << psnr_or_exact(q.psnr_db) << " (base "
      << psnr_or_exact(b.psnr_db) << "), bias " << std::setprecision(3) << q.mean_signed
      << " LSB, tables " << std::setprecision(0) << w.result.table_bytes << " bytes (base "
      << w.base_result.table_bytes << "): " << (w.result.meets_targets ? "meets" : "misses")
      << " the targets\n";
}

}  // namespace

void run_precision(const PrecisionOptions& o, std::ostream& out, std::ostream& err) {
  const Size size = parse_size("--size", o.size, kMaxStudySize);
  if (o.propose && !o.sweeps.empty()) {
    throw UsageError("--propose narrows the --params widths itself; it takes no --sweep");
  }
  const std::vector<model::SceneSetup> setups = chosen_scenes(o, size);
  const model::Pooling pooling{chosen_weights(o, setups.size()), !o.maps.empty()};
  const model::Targets targets = chosen_targets(o);
  std::vector<SweepAxis> axes;
  std::vector<Point> points = make_points(o, axes);
  std::error_code ec;
  std::filesystem::create_directories(o.out_dir, ec);
  if (ec) throw FileError("'" + o.out_dir + "': cannot create: " + ec.message());
  const std::string dir = o.out_dir + "/";
  const bool plot_bits = !axes.empty() && points.front().values.at(axes.front().key).is_number();
  std::vector<std::string> files{dir + "precision.csv", dir + "precision.json"};
  if (plot_bits) files.push_back(dir + "precision_vs_bits.svg");
  files.push_back(dir + "precision_vs_table_bytes.svg");
  if (o.propose) files.push_back(dir + "proposal.json");
  // A study can take minutes: an output in the way is reported before it.
  std::vector<NamedPath> outputs;
  for (const std::string& f : files) {
    require_writable_directory("--out-dir", f);
    outputs.push_back({"--out-dir", f});
  }
  std::vector<std::string> map_files;
  if (!o.maps.empty()) {
    std::filesystem::create_directories(o.maps, ec);
    if (ec) throw FileError("'" + o.maps + "': cannot create: " + ec.message());
    std::vector<model::StudyScene> names;  // the paths need only the names
    for (const model::SceneSetup& s : setups) {
      model::StudyScene n;
      n.name = s.name;
      names.push_back(n);
    }
    for (const Point& p : points) {
      for (const std::string& f : error_map_paths(o.maps, p.label, names)) {
        std::filesystem::create_directories(std::filesystem::path(f).parent_path(), ec);
        if (ec) throw FileError("'" + f + "': cannot create its folder: " + ec.message());
        require_writable_directory("--maps", f);
        outputs.push_back({"--maps", f});
        map_files.push_back(f);
      }
    }
  }
  refuse_overwriting_inputs(outputs, {{"--params", o.params}});

  const std::vector<model::StudyScene> scenes = model::study_scenes(setups);
  Progress progress(err, "precision", points.size(), stderr_is_interactive(), "points");
  run_parallel(
      points.size(), o.threads,
      [&](std::size_t k) {
        points[k].result = model::evaluate_point(points[k].params, scenes, targets, pooling);
      },
      &progress);
  progress.finish();
  std::optional<model::WidthProposal> proposal;
  if (o.propose) {
    err << "precision: proposing widths (each narrower value of each key is rendered)\n";
    proposal = model::propose_widths(
        points.front().params, scenes, targets, {pooling.weights, false},
        [&](std::size_t n, const std::function<void(std::size_t)>& job) {
          run_parallel(n, o.threads, job, nullptr);
        });
  }
  const std::vector<model::FilterError> filters = model::filter_errors(scenes, 8);

  const Point* cheapest = nullptr;
  for (const Point& p : points) {
    if (p.result.meets_targets &&
        (cheapest == nullptr || p.result.table_bytes < cheapest->result.table_bytes)) {
      cheapest = &p;
    }
  }
  // All the files or none.
  OutputSet written;
  write_text(written, files[0], csv(axes, points));
  ordered_json report = report_json(o, axes, points, scenes, targets, cheapest, filters);
  report["material"] = {{"ambient", o.ambient}, {"specular", o.specular}, {"shininess", o.shininess}};
  report["weights"] = pooling.weights.empty() ? ordered_json("pixels") : ordered_json(pooling.weights);
  if (proposal) {
    ordered_json jp;
    jp["base_meets_targets"] = proposal->base_meets_targets;
    for (const model::WidthChange& c : proposal->changes) {
      jp["changes"].push_back({{"key", c.key}, {"from", c.from}, {"to", c.to}});
    }
    jp["params"] = model::to_json(proposal->params);
    jp["quantization_error"] = error_json(proposal->result.quantization);
    jp["table_bytes"] = proposal->result.table_bytes;
    jp["meets_targets"] = proposal->result.meets_targets;
    jp["evaluations"] = proposal->evaluations;
    report["proposal"] = jp;
  }
  write_text(written, files[1], report.dump(2) + "\n");
  if (plot_bits) write_svg(written, files[2], plot_against_bits(axes, points, targets));
  write_svg(written, files[plot_bits ? 3 : 2], plot_against_bytes(points, targets));
  if (proposal) write_text(written, files.back(), model::to_json(proposal->params).dump(2) + "\n");
  if (!o.maps.empty()) {
    for (const Point& p : points) {
      write_error_maps(written, o.maps, p.label, scenes, p.result, p.params.angular_unit.output_bits);
    }
  }
  written.commit();

  out << "bumpsim precision: " << points.size() << " points x " << scenes.size() << " scenes at "
      << o.size << "; targets: >= " << targets.within_one_percent
      << "% within 1 LSB, PSNR >= " << targets.psnr_db << " dB, tables <= " << targets.table_bytes
      << " bytes; pooled " << (pooling.weights.empty() ? "by pixels" : "with weights " + o.weights)
      << "; material ambient " << o.ambient << ", specular " << o.specular << ", shininess "
      << o.shininess << "\n";
  out << "algorithmic error (float angular vs Blinn, 8-bit):\n";
  for (const model::StudyScene& s : scenes) {
    const model::CodeError e = model::algorithmic_error(s, 8);
    out << "  " << std::left << std::setw(16) << s.name << std::right << std::fixed
        << std::setprecision(2) << "within 1 LSB " << e.within_one_percent << "%, PSNR "
        << psnr_text(e.psnr_db) << " dB\n";
  }
  out << "texture filtering (float angular vs Blinn with bilinear gradients, "
      << model::kFilterReferenceSupersample << "x"
      << model::kFilterReferenceSupersample << " supersampled, 8-bit, all scenes):\n";
  for (const model::FilterError& f : filters) {
    out << "  " << std::left << std::setw(18) << model::to_string(f.variant) << std::right
        << std::fixed << std::setprecision(3) << "mean " << f.pooled.mean_abs << " LSB, max "
        << std::setprecision(0) << f.pooled.max_abs << ", within 1 LSB " << std::setprecision(2)
        << f.pooled.within_one_percent << "%, PSNR " << psnr_text(f.pooled.psnr_db) << " dB\n";
  }
  out << std::left << std::setw(44) << "point" << std::right << std::setw(10) << "bytes"
      << std::setw(9) << "max LSB" << std::setw(9) << "bias" << std::setw(10) << "within1%"
      << std::setw(10) << "PSNR" << std::setw(8) << "meets"
      << "\n";
  for (const Point& p : points) {
    const model::CodeError& q = p.result.quantization;
    out << std::left << std::setw(44) << p.label << std::right << std::setw(10) << std::fixed
        << std::setprecision(0) << p.result.table_bytes << std::setw(9) << q.max_abs
        << std::setw(9) << std::setprecision(3) << q.mean_signed << std::setw(10)
        << std::setprecision(2) << q.within_one_percent << std::setw(10) << psnr_text(q.psnr_db)
        << std::setw(8) << (p.result.meets_targets ? "yes" : "no") << "\n";
  }
  out << "signed error histogram (LSB:pixels, all scenes):\n";
  for (const Point& p : points) {
    out << "  " << std::left << std::setw(42) << p.label << std::right << " "
        << histogram_text(p.result.quantization) << "\n";
  }
  out << "cheapest point meeting the targets: "
      << (cheapest
              ? cheapest->label + " (" +
                    std::to_string(std::llround(cheapest->result.table_bytes)) + " bytes)"
              : std::string("none"))
      << "\n";
  if (proposal) print_proposal(out, *proposal);
  for (const std::string& f : files) out << "wrote " << f << "\n";
  if (!map_files.empty()) {
    out << "wrote " << map_files.size() << " error-map files under " << o.maps << " (per point: "
        << map_folder_name(points.front().label) << "/maps.svg and its images)\n";
  }
}

}  // namespace bm::cli
