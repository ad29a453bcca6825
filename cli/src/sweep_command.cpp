#include "bm/cli/sweep_command.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <map>
#include <sstream>
#include <thread>

#include "bm/cli/atomic_file.hpp"
#include "bm/cli/image_io.hpp"
#include "bm/cli/number_text.hpp"
#include "bm/cli/option_values.hpp"
#include "bm/cli/output_set.hpp"
#include "bm/cli/parallel.hpp"
#include "bm/cli/params_file.hpp"
#include "bm/cli/shell_command.hpp"
#include "bm/cli/slurm_array.hpp"
#include "bm/cli/study.hpp"
#include "bm/cli/study_area.hpp"
#include "bm/cli/study_db.hpp"
#include "bm/cli/svg_plot.hpp"
#include "bm/model/params_json.hpp"

extern char** environ;

namespace bm::cli {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using nlohmann::ordered_json;

// The non-empty parts of s between the separators.
std::vector<std::string> non_empty_parts(const std::string& s, char by) {
  std::vector<std::string> out;
  for (std::string& item : split(s, by)) {
    if (!item.empty()) out.push_back(std::move(item));
  }
  return out;
}

fs::path spec_path(const std::string& study) { return fs::path(study) / "study.json"; }
fs::path db_path(const std::string& study) { return fs::path(study) / "study.db"; }
fs::path results_dir(const std::string& study) { return fs::path(study) / "results"; }
fs::path todo_path(const std::string& study) { return fs::path(study) / "todo.json"; }

StudySpec load_spec(const std::string& study) {
  std::ifstream in(spec_path(study));
  if (!in)
    throw FileError("'" + spec_path(study).string() + "': not a study folder (no study.json)");
  try {
    return study_spec_from_json(json::parse(in));
  } catch (const json::exception& e) {
    throw FileError("'" + spec_path(study).string() + "': damaged study description: " + e.what());
  }
}

// The results the tasks wrote: one JSON object per line per point; a line
// cut short by a killed task is ignored (its point is run again).
std::vector<PointResult> read_results(const std::string& study) {
  std::vector<PointResult> out;
  if (!fs::exists(results_dir(study))) return out;
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(results_dir(study))) {
    if (e.path().extension() == ".jsonl") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  for (const fs::path& f : files) {
    std::ifstream in(f);
    std::string line;
    while (std::getline(in, line)) {
      try {
        out.push_back(point_result_from_json(json::parse(line)));
      } catch (const json::exception&) {
      }
    }
  }
  return out;
}

std::size_t count_result_lines(const std::string& study) {
  std::size_t n = 0;
  if (!fs::exists(results_dir(study))) return 0;
  for (const auto& e : fs::directory_iterator(results_dir(study))) {
    if (e.path().extension() != ".jsonl") continue;
    std::ifstream in(e.path());
    n += static_cast<std::size_t>(
        std::count(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>(), '\n'));
  }
  return n;
}

// Merges the tasks' result files into the database, with their area
// figures, then removes them.
std::size_t collect(const std::string& study, const StudySpec& spec, StudyDb& db,
                    const StudyAreaOptions& area, std::ostream& log) {
  const std::vector<StudyPoint> points = study_points(spec);
  std::vector<PointResult> results = read_results(study);
  add_area_figures(points, results, area, log);
  db.store(points, results);
  if (fs::exists(results_dir(study))) {
    for (const auto& e : fs::directory_iterator(results_dir(study))) {
      if (e.path().extension() == ".jsonl") fs::remove(e.path());
    }
  }
  return results.size();
}

std::string self_path() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find the bumpsim executable (/proc/self/exe)");
  return p.string();
}

pid_t spawn(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ);
  if (rc != 0) throw std::runtime_error("cannot start " + args[0] + ": " + std::strerror(rc));
  return pid;
}

void run_local(const std::string& study, std::size_t todo, int jobs, std::ostream& err) {
  const std::string self = self_path();
  std::vector<pid_t> workers;
  const std::size_t baseline = count_result_lines(study);
  for (int k = 0; k < jobs; ++k) {
    workers.push_back(spawn({self, "sweep", "task", "--study", study, "--task", std::to_string(k),
                             "--tasks", std::to_string(jobs)}));
  }
  Progress progress(err, "sweep", todo, stderr_is_interactive(), "points");
  std::size_t shown = 0;
  std::vector<bool> running(workers.size(), true);
  std::size_t alive = workers.size();
  int failures = 0;
  while (alive > 0) {
    for (std::size_t i = 0; i < workers.size(); ++i) {
      if (!running[i]) continue;
      int status = 0;
      if (waitpid(workers[i], &status, WNOHANG) == workers[i]) {
        running[i] = false;
        --alive;
        if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) ++failures;
      }
    }
    const std::size_t now = count_result_lines(study) - baseline;
    while (shown < std::min(now, todo)) {
      progress.advance();
      ++shown;
    }
    if (alive > 0) std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  progress.finish();
  if (failures > 0) {
    err << "sweep: " << failures
        << " worker(s) stopped early; their unfinished points stay to do\n";
  }
}

SlurmJob submit_slurm(const std::string& study, const SweepOptions& o, std::size_t todo) {
  SlurmArraySpec spec;
  spec.what = "sweep";
  spec.job_name = "bumpsim-sweep";
  spec.folder = fs::absolute(study).string();
  spec.script_name = "sweep.sbatch";
  spec.tasks =
      o.tasks > 0 ? static_cast<std::size_t>(o.tasks) : std::max<std::size_t>(1, (todo + 7) / 8);
  spec.time = o.time;
  spec.mem = o.mem;
  spec.partition = o.partition;
  spec.comment = "Each task runs the study's points k with k mod " + std::to_string(spec.tasks) +
                 " = its array index; the results go to results/task-<index>.jsonl.";
  spec.command = shell_quote(self_path()) + " sweep task --study " + shell_quote(spec.folder) +
                 " --task \"$SLURM_ARRAY_TASK_ID\" --tasks " + std::to_string(spec.tasks);
  return submit_slurm_array(spec);
}

// Waits for the array to leave the queue, with progress; then reports the
// tasks sacct says failed.
void wait_slurm(const std::string& study, const SlurmJob& job, std::size_t todo,
                std::ostream& err) {
  const std::size_t baseline = count_result_lines(study);
  wait_slurm_array(
      job, "sweep", todo, "points", [&] { return count_result_lines(study) - baseline; }, err);
}

// A figure or swept column of a row as a number, if it has one.
std::optional<double> number_of(const ordered_json& row, const std::string& key) {
  const std::string column = [&] {
    std::string c = key;
    for (char& ch : c) {
      if (ch == '.') ch = '_';
    }
    return c;
  }();
  if (!row.contains(column) || !row[column].is_number()) return std::nullopt;
  return row[column].get<double>();
}

std::pair<std::string, std::string> parse_xy(const std::string& option, const std::string& spec) {
  std::string x, y;
  for (const std::string& part : non_empty_parts(spec, ',')) {
    if (part.rfind("x=", 0) == 0) x = part.substr(2);
    if (part.rfind("y=", 0) == 0) y = part.substr(2);
  }
  if (x.empty() || y.empty()) {
    throw UsageError(option + ": '" + spec + "' is not x=KEY,y=FIGURE");
  }
  return {x, y};
}

void require_column(const std::string& option, const std::string& key,
                    const std::vector<ordered_json>& rows) {
  for (const ordered_json& r : rows) {
    if (number_of(r, key)) return;
  }
  std::string known;
  if (!rows.empty()) {
    for (const auto& [k, v] : rows[0].items()) {
      if (v.is_number()) known += (known.empty() ? "" : ", ") + k;
    }
  }
  throw UsageError(option + ": no point has a number '" + key + "' (numeric columns: " + known +
                   ")");
}

}  // namespace

std::vector<std::size_t> pareto_front(const std::vector<double>& cost,
                                      const std::vector<double>& figure) {
  std::vector<std::size_t> front;
  for (std::size_t i = 0; i < cost.size(); ++i) {
    if (!std::isfinite(cost[i]) || !std::isfinite(figure[i])) continue;
    bool dominated = false;
    for (std::size_t j = 0; j < cost.size() && !dominated; ++j) {
      if (j == i || !std::isfinite(cost[j]) || !std::isfinite(figure[j])) continue;
      dominated = cost[j] <= cost[i] && figure[j] >= figure[i] &&
                  (cost[j] < cost[i] || figure[j] > figure[i]);
    }
    if (!dominated) front.push_back(i);
  }
  std::sort(front.begin(), front.end(), [&](std::size_t a, std::size_t b) {
    return cost[a] < cost[b] || (cost[a] == cost[b] && a < b);
  });
  return front;
}

SweepCommands add_sweep_command(CLI::App& app, SweepOptions& o) {
  SweepCommands c;
  c.sweep = app.add_subcommand(
      "sweep",
      "Design-space study: simulate every point of a sweep over any parameter key and scene, "
      "locally or on a Slurm cluster; results in a SQLite database (resumable), CSV, JSON, "
      "plots and the Pareto-optimal points");
  c.sweep->add_option("--study", o.study, "The study's folder (created; a rerun resumes it)");
  c.sweep->add_option("--config", o.config, "Base parameter file (default: the defaults)");
  c.sweep->add_option("--sweep", o.sweeps,
                      "KEY=A:B[:STEP] or KEY=v1,v2 over any parameter key (repeatable)");
  c.sweep->add_option("--scenes", o.scenes, "Scenes, comma-separated (built-in or files)")
      ->capture_default_str();
  c.sweep->add_option("--size", o.size, "Frame size WxH")->capture_default_str();
  c.sweep->add_option("--samples", o.samples,
                      "Latin hypercube sample of N points of the axes instead of all");
  c.sweep->add_option("--seed", o.seed, "Seed of the sample")->capture_default_str();
  c.sweep->add_option("--engine", o.engine, "local (the cores) or slurm (a job array)")
      ->check(CLI::IsMember({"local", "slurm"}))
      ->capture_default_str();
  c.sweep->add_option("--jobs", o.jobs, "Local worker processes (default: the cores)")
      ->check(CLI::Range(1, 256));
  c.sweep->add_option("--tasks", o.tasks, "Slurm array tasks (default: one per 8 points)")
      ->check(CLI::Range(1, 100000));
  c.sweep->add_option("--partition", o.partition, "Slurm partition");
  c.sweep->add_option("--time", o.time, "Slurm time limit per task")->capture_default_str();
  c.sweep->add_option("--mem", o.mem, "Slurm memory per task")->capture_default_str();
  c.sweep->add_flag("--no-wait", o.no_wait,
                    "With slurm: return after submitting; `bumpsim sweep collect DIR` later");
  c.sweep->add_flag("--yes", o.yes, "Run a study of more than 2000 points");
  c.sweep->add_flag("--force", o.force, "Empty a database that holds another study");
  c.sweep->add_flag("--retry-failed", o.retry_failed, "Rerun only the points that failed");
  c.sweep->add_option("--csv", o.csv, "Write every stored point as CSV");
  c.sweep->add_option("--json", o.json, "Write every stored point as JSON");
  c.sweep->add_option("--plot", o.plots, "x=KEY,y=FIGURE: plot a figure against a key, per scene");
  c.sweep->add_option("--plot-out", o.plot_out, "The --plot file (.svg)")->capture_default_str();
  c.sweep->add_option("--pareto", o.pareto,
                      "x=COST,y=FIGURE: the points no other beats on both (less cost, more "
                      "figure), plotted and listed");
  c.sweep->add_option("--pareto-out", o.pareto_out, "The --pareto file (.svg)")
      ->capture_default_str();
  const auto area_options = [&o](CLI::App* app) {
    app->add_option("--area", o.area.mode,
                    "Area figures (area_cells, area_ffs, area_levels) of every point: model (the "
                    "fitted per-unit model), synth (the whole pipe through scripts/synth, once per "
                    "hardware configuration, cached) or off")
        ->check(CLI::IsMember(area_modes()))
        ->capture_default_str();
    app->add_option("--area-cache", o.area.synthesis.cache_dir,
                    "Folder of the synthesized configurations, one JSON file each (default: "
                    "$XDG_CACHE_HOME/bumpsim/area or ~/.cache/bumpsim/area); the command is "
                    "$BM_SYNTH, else the source tree's scripts/synth");
  };
  area_options(c.sweep);
  c.task = c.sweep->add_subcommand("task", "Run one task's share of a study (the engines run it)");
  c.task->add_option("--study", o.study, "The study's folder")->required();
  c.task->add_option("--task", o.task, "This task's number, 0 .. tasks - 1")->required();
  c.task->add_option("--tasks", o.task_count, "Tasks in all")
      ->required()
      ->check(CLI::PositiveNumber);
  c.collect = c.sweep->add_subcommand(
      "collect", "Merge the results a Slurm job wrote into the study's database");
  c.collect->add_option("study", o.collect_study, "The study's folder")->required();
  area_options(c.collect);
  return c;
}

namespace {

void run_task(const SweepOptions& o) {
  if (o.task >= o.task_count) {
    throw UsageError("--task " + std::to_string(o.task) + " of --tasks " +
                     std::to_string(o.task_count));
  }
  const StudySpec spec = load_spec(o.study);
  const std::vector<StudyPoint> all = study_points(spec);
  std::vector<std::size_t> todo;
  {
    std::ifstream in(todo_path(o.study));
    if (!in) throw FileError("'" + todo_path(o.study).string() + "': no points to do");
    todo = json::parse(in).get<std::vector<std::size_t>>();
  }
  std::vector<StudyPoint> mine;
  for (std::size_t k = 0; k < todo.size(); ++k) {
    if (k % o.task_count == o.task) {
      StudyPoint p = all.at(todo[k]);
      mine.push_back(p);
    }
  }
  fs::create_directories(results_dir(o.study));
  const fs::path file = results_dir(o.study) / ("task-" + std::to_string(o.task) + ".jsonl");
  std::ofstream out(file, std::ios::app);
  if (!out) throw FileError("'" + file.string() + "': cannot write");
  // Every point of `mine` is this task's: run them all (task 0 of 1).
  run_study_points(mine, spec.size, 0, 1, [&](const PointResult& r) {
    out << to_json(r).dump() << "\n" << std::flush;
  });
}

void export_and_report(const SweepOptions& o, StudyDb& db, std::ostream& out) {
  const std::vector<ordered_json> rows = db.rows();
  const std::size_t ok = db.done().size();
  const std::size_t failed = db.failed().size();
  out << "bumpsim sweep: " << ok << " points done, " << failed << " failed, in "
      << db_path(o.study).string() << "\n";
  for (const ordered_json& r : rows) {
    if (r["status"] == "failed") {
      out << "  failed: point " << r["idx"].get<std::int64_t>() << " ("
          << r["label"].get<std::string>() << "): " << r["error"].get<std::string>() << "\n";
    }
  }
  OutputSet files;
  if (!o.csv.empty()) write_text(files, o.csv, rows_csv(rows));
  if (!o.json.empty()) {
    ordered_json j = ordered_json::array();
    for (const ordered_json& r : rows) j.push_back(r);
    write_text(files, o.json, j.dump(2) + "\n");
  }
  for (const std::string& plot : o.plots) {
    const auto [x, y] = parse_xy("--plot", plot);
    require_column("--plot", x, rows);
    require_column("--plot", y, rows);
    PlotSpec spec;
    spec.title = "bumpsim sweep: " + y + " against " + x;
    spec.x_label = x;
    spec.y_label = y;
    std::map<std::string, PlotSeries> by_scene;
    for (const ordered_json& r : rows) {
      const auto vx = number_of(r, x), vy = number_of(r, y);
      if (!vx || !vy) continue;
      PlotSeries& s = by_scene[r["scene"].get<std::string>()];
      s.name = r["scene"].get<std::string>();
      s.points.push_back({*vx, *vy});
    }
    for (auto& [name, s] : by_scene) {
      std::sort(s.points.begin(), s.points.end());
      spec.series.push_back(s);
    }
    write_svg(files, o.plot_out, spec);
  }
  if (!o.pareto.empty()) {
    const auto [x, y] = parse_xy("--pareto", o.pareto);
    require_column("--pareto", x, rows);
    require_column("--pareto", y, rows);
    std::vector<double> cost, figure;
    for (const ordered_json& r : rows) {
      cost.push_back(number_of(r, x).value_or(std::numeric_limits<double>::quiet_NaN()));
      figure.push_back(number_of(r, y).value_or(std::numeric_limits<double>::quiet_NaN()));
    }
    const std::vector<std::size_t> front = pareto_front(cost, figure);
    out << "  Pareto-optimal (least " << x << ", most " << y << "): " << front.size() << " of "
        << rows.size() << " points\n";
    PlotSpec spec;
    spec.title = "bumpsim sweep: " + y + " against " + x + ", Pareto front";
    spec.x_label = x;
    spec.y_label = y;
    PlotSeries all{"points", {}}, best{"Pareto front", {}};
    for (std::size_t i = 0; i < rows.size(); ++i) {
      if (std::isfinite(cost[i]) && std::isfinite(figure[i]))
        all.points.push_back({cost[i], figure[i]});
    }
    std::sort(all.points.begin(), all.points.end());
    for (std::size_t i : front) {
      best.points.push_back({cost[i], figure[i]});
      out << "    " << x << " " << significant(cost[i], 6) << ", " << y << " "
          << significant(figure[i], 6) << ": point "
          << rows[i]["idx"].get<std::int64_t>() << " (" << rows[i]["label"].get<std::string>()
          << ")\n";
    }
    spec.series = {all, best};
    write_svg(files, o.pareto_out, spec);
  }
  const std::vector<std::string> written = files.paths();
  files.commit();
  if (!written.empty()) {
    out << "  wrote";
    for (const std::string& w : written) out << " " << w;
    out << "\n";
  }
}

}  // namespace

void run_sweep(const SweepCommands& c, const SweepOptions& o, std::ostream& out,
               std::ostream& err) {
  if (*c.task) {
    run_task(o);
    return;
  }
  if (*c.collect) {
    const StudySpec spec = load_spec(o.collect_study);
    StudyDb db(db_path(o.collect_study).string(), spec, false);
    if (o.area.mode == "synth") prepare_area_cache(o.area.synthesis);
    const std::size_t n = collect(o.collect_study, spec, db, o.area, out);
    SweepOptions report = o;
    report.study = o.collect_study;
    out << "bumpsim sweep collect: merged " << n << " results\n";
    export_and_report(report, db, out);
    return;
  }
  if (o.study.empty()) throw UsageError("--study: the study's folder is required");
  StudySpec spec;
  const bool resume = fs::exists(spec_path(o.study));
  spec.base = model::to_json(load_params(o.config));
  for (const std::string& s : o.sweeps) spec.axes.push_back(parse_sweep(s));
  spec.scenes = non_empty_parts(o.scenes, ',');
  if (spec.scenes.empty()) throw UsageError("--scenes: no scene");
  spec.size = o.size;
  (void)parse_size("--size", o.size, kMaxImageDimension);
  if (o.samples > 0) spec.samples = o.samples;
  spec.seed = o.seed;
  const std::vector<StudyPoint> points = study_points(spec);
  if (points.size() > kSweepConfirmPoints && !o.yes) {
    throw UsageError("the study has " + std::to_string(points.size()) +
                     " points; pass --yes to run more than " + std::to_string(kSweepConfirmPoints));
  }
  if (o.area.mode == "synth") prepare_area_cache(o.area.synthesis);
  fs::create_directories(o.study);
  StudyDb db(db_path(o.study).string(), spec, o.force);
  if (!resume || o.force)
    write_text_atomically(spec_path(o.study).string(), to_json(spec).dump(2) + "\n");
  // Results a killed run left behind count before choosing what to do.
  collect(o.study, spec, db, o.area, out);
  const std::set<std::size_t> done = db.done();
  const std::set<std::size_t> failed = db.failed();
  std::vector<std::size_t> todo;
  for (const StudyPoint& p : points) {
    const bool is_done = done.count(p.index) > 0;
    const bool is_failed = failed.count(p.index) > 0;
    if (o.retry_failed ? is_failed : (!is_done && !is_failed)) todo.push_back(p.index);
  }
  out << "bumpsim sweep: " << points.size() << " points (" << spec.scenes.size() << " scene(s) x "
      << points.size() / spec.scenes.size() << "), " << done.size() << " done, " << failed.size()
      << " failed, " << todo.size() << " to run on " << o.engine << "\n";
  if (!todo.empty()) {
    write_text_atomically(todo_path(o.study).string(), json(todo).dump() + "\n");
    if (o.engine == "local") {
      const int jobs =
          o.jobs > 0 ? o.jobs : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
      run_local(o.study, todo.size(), std::min<int>(jobs, static_cast<int>(todo.size())), err);
    } else {
      const SlurmJob job = submit_slurm(o.study, o, todo.size());
      out << "  submitted slurm job " << job.id << " (" << job.tasks << " tasks, script "
          << (fs::path(o.study) / "sweep.sbatch").string() << ")\n";
      if (o.no_wait) {
        out << "  when it has run: bumpsim sweep collect " << o.study << "\n";
        return;
      }
      wait_slurm(o.study, job, todo.size(), err);
    }
    collect(o.study, spec, db, o.area, out);
  }
  export_and_report(o, db, out);
}

}  // namespace bm::cli
