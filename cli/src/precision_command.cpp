#include "bm/cli/precision_command.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <ostream>
#include <sstream>

#include "bm/cli/atomic_file.hpp"
#include "bm/cli/image_io.hpp"
#include "bm/cli/input_output_paths.hpp"
#include "bm/cli/option_values.hpp"
#include "bm/cli/output_set.hpp"
#include "bm/cli/parallel.hpp"
#include "bm/cli/params_file.hpp"
#include "bm/cli/svg_plot.hpp"
#include "bm/cli/sweep.hpp"
#include "bm/model/filter_study.hpp"
#include "bm/model/params_json.hpp"
#include "bm/model/precision.hpp"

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

// A PSNR is infinite when the images are identical; JSON has no infinity.
ordered_json psnr_json(double db) {
  if (std::isinf(db)) return "inf";
  return db;
}

ordered_json error_json(const model::CodeError& e) {
  ordered_json j;
  j["pixels"] = e.pixels;
  j["max_abs_lsb"] = e.max_abs;
  j["mean_abs_lsb"] = e.mean_abs;
  j["exact_percent"] = e.exact_percent;
  j["within_one_lsb_percent"] = e.within_one_percent;
  j["psnr_db"] = psnr_json(e.psnr_db);
  return j;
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
  s << ",table_bytes,quant_max_lsb,quant_mean_lsb,quant_exact_pct,quant_within1_pct,"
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
      << "," << r.quantization.exact_percent << "," << r.quantization.within_one_percent << ","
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
      "SVG plots");
  cmd->add_option("--params", o.params, "Base parameter file (JSON); default: the defaults");
  cmd->add_option("--sweep", o.sweeps,
                  "key=A:B[:STEP] or key=v1,v2,... (repeatable; the points are the Cartesian "
                  "product), e.g. angular_unit.angle_bits=8:14");
  cmd->add_option("--size", o.size, "Image size WxH of each scene")->capture_default_str();
  cmd->add_option("--out-dir", o.out_dir, "Directory for precision.csv, precision.json, *.svg")
      ->capture_default_str();
  cmd->add_option("--threads", o.threads, "Worker threads (0: one per core)")
      ->check(CLI::Range(0, 256))
      ->capture_default_str();
  return cmd;
}

void run_precision(const PrecisionOptions& o, std::ostream& out, std::ostream& err) {
  const Size size = parse_size("--size", o.size, kMaxStudySize);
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
  // A study can take minutes: an output in the way is reported before it.
  std::vector<NamedPath> outputs;
  for (const std::string& f : files) {
    require_writable_directory("--out-dir", f);
    outputs.push_back({"--out-dir", f});
  }
  refuse_overwriting_inputs(outputs, {{"--params", o.params}});

  const model::Targets targets;
  const std::vector<model::StudyScene> scenes = model::standard_scenes(size.width, size.height);
  Progress progress(err, "precision", points.size(), stderr_is_interactive(), "points");
  run_parallel(
      points.size(), o.threads,
      [&](std::size_t k) {
        points[k].result = model::evaluate_point(points[k].params, scenes, targets);
      },
      &progress);
  progress.finish();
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
  write_text(written, files[1],
             report_json(o, axes, points, scenes, targets, cheapest, filters).dump(2) + "\n");
  if (plot_bits) write_svg(written, files[2], plot_against_bits(axes, points, targets));
  write_svg(written, files.back(), plot_against_bytes(points, targets));
  written.commit();

  out << "bumpsim precision: " << points.size() << " points x " << scenes.size() << " scenes at "
      << o.size << "; targets: >= " << targets.within_one_percent
      << "% within 1 LSB, PSNR >= " << targets.psnr_db << " dB, tables <= " << targets.table_bytes
      << " bytes\n";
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
      << std::setw(9) << "max LSB" << std::setw(10) << "within1%" << std::setw(10) << "PSNR"
      << std::setw(8) << "meets"
      << "\n";
  for (const Point& p : points) {
    const model::CodeError& q = p.result.quantization;
    out << std::left << std::setw(44) << p.label << std::right << std::setw(10) << std::fixed
        << std::setprecision(0) << p.result.table_bytes << std::setw(9) << q.max_abs
        << std::setw(10) << std::setprecision(2) << q.within_one_percent << std::setw(10)
        << psnr_text(q.psnr_db) << std::setw(8) << (p.result.meets_targets ? "yes" : "no") << "\n";
  }
  out << "cheapest point meeting the targets: "
      << (cheapest
              ? cheapest->label + " (" +
                    std::to_string(static_cast<long long>(cheapest->result.table_bytes)) + " bytes)"
              : std::string("none"))
      << "\n";
  for (const std::string& f : files) out << "wrote " << f << "\n";
}

}  // namespace bm::cli
