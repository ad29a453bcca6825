#include "bm/cli/random_hardware_regress.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstring>
#include <deque>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <thread>

#include "bm/cli/atomic_file.hpp"
#include "bm/cli/hardware_build.hpp"
#include "bm/cli/number_text.hpp"
#include "bm/cli/option_values.hpp"
#include "bm/cli/random_hardware.hpp"
#include "bm/cli/shell_command.hpp"
#include "bm/cli/slurm_array.hpp"
#include "bm/model/params_json.hpp"

extern char** environ;

namespace bm::cli {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// The options of this command that a configuration's regression does not
// take: the draw's, the engines', and those it is given per configuration.
const std::vector<std::string> kOwnOptions = {
    "--random-hardware", "--seed",       "--engine", "--jobs",   "--out-dir",
    "--partition",       "--time",       "--mem",    "--report", "--wave-dir",
    "--build-cache",     "--build-jobs", "--params"};
const std::vector<std::string> kOwnFlags = {"--verilate"};

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

std::string this_program() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find this program (/proc/self/exe)");
  return p.string();
}

// Starts args with stdout and stderr into `log`.
pid_t start_logged(const std::vector<std::string>& args, const std::string& log) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) throw std::runtime_error("cannot start " + args[0] + ": " + std::strerror(rc));
  return pid;
}

struct Config {
  RandomHardware drawn;
  std::string hash;
  std::string dir;     // <out>/config-<k>
  std::string params;  // dir/params.json: hardware and environment
  std::string report;  // dir/report.json, the regression's
  std::string log;     // dir/regress.log
  // Results.
  bool built = false;
  bool verilated = false;
  double build_seconds = 0.0;
  double regress_seconds = 0.0;
  std::string error;  // the build's or the run's failure
  int exit_status = -1;
  bool clean = false;
  std::int64_t frames = 0, compared = 0, value_mismatches = 0, cycle_mismatches = 0;
};

std::string label(const Config& c, int count) {
  return "config " + std::to_string(c.drawn.index) + "/" + std::to_string(count) + " hw_" + c.hash;
}

// Reads a configuration's report (written whole or not at all).
void read_report(Config& c) {
  std::ifstream in(c.report);
  if (!in) {
    if (c.error.empty()) {
      c.error = "no report (exit " + std::to_string(c.exit_status) + "; log " + c.log + ")";
    }
    return;
  }
  const nlohmann::json r = nlohmann::json::parse(in, nullptr, false);
  if (r.is_discarded() || !r.contains("frames")) {
    c.error = "damaged report " + c.report;
    return;
  }
  c.frames = static_cast<std::int64_t>(r["frames"].size());
  for (const auto& f : r["frames"]) {
    for (const auto& s : f["seeds"]) {
      c.compared += s["compared"].get<std::int64_t>();
      c.value_mismatches += s["value_mismatches"].get<std::int64_t>();
      c.cycle_mismatches += s["cycle_mismatches"].get<std::int64_t>();
    }
  }
  c.clean = r.value("clean", false) && c.exit_status == 0;
  if (!c.clean && c.error.empty()) {
    c.error = std::to_string(c.value_mismatches) + " value and " +
              std::to_string(c.cycle_mismatches) + " cycle mismatches (log " + c.log + ")";
  }
}

// The regression arguments every configuration shares (frames, seeds, size,
// ...): this command line's, without the options of the draw and engines.
std::vector<std::string> shared_arguments(const RegressOptions& o) {
  std::vector<std::string> args(o.command_line.begin() + (o.command_line.empty() ? 0 : 1),
                                o.command_line.end());
  return without_options(args, kOwnOptions, kOwnFlags);
}

std::string shell_words(const std::vector<std::string>& args) {
  std::string s;
  for (const std::string& a : args) {
    const bool plain = a.find_first_not_of(
                           "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                           "0123456789-_./=:,+@") == std::string::npos;
    s += (s.empty() ? "" : " ") + (plain && !a.empty() ? a : shell_quote(a));
  }
  return s;
}

// The command that reruns configuration c on its own.
std::string rerun_command(const RegressOptions& o, const Config& c, const std::string& cache) {
  std::vector<std::string> args = shared_arguments(o);
  args.erase(args.begin());  // "regress"
  std::vector<std::string> words = {"bumpsim", "regress", "--params", c.params, "--verilate"};
  if (cache != default_hardware_cache()) {
    words.push_back("--build-cache");
    words.push_back(cache);
  }
  words.insert(words.end(), args.begin(), args.end());
  return shell_words(words);
}

// A configuration's regression, by its own program.
std::vector<std::string> regression_arguments(const RegressOptions& o, const Config& c,
                                              const std::string& runner) {
  std::vector<std::string> args = {runner};
  const std::vector<std::string> shared = shared_arguments(o);
  args.insert(args.end(), shared.begin(), shared.end());
  for (const std::string& a : {std::string("--params"), c.params, std::string("--report"), c.report,
                               std::string("--wave-dir"), c.dir}) {
    args.push_back(a);
  }
  return args;
}

void run_local(const RegressOptions& o, std::vector<Config>& configs, const std::string& cache,
               std::ostream& err) {
  const int count = static_cast<int>(configs.size());
  std::mutex mutex;
  std::condition_variable changed;
  std::deque<std::size_t> built;  // configurations ready to regress
  bool building_done = false;
  // One verilation at a time: each compiles on every core.
  std::thread builder([&] {
    for (std::size_t i = 0; i < configs.size(); ++i) {
      Config& c = configs[i];
      {
        const std::lock_guard<std::mutex> lock(mutex);
        err << "regress: " << label(c, count) << ": building (" << cache << "/" << c.hash << ")\n"
            << std::flush;
      }
      std::string error;
      HardwareBuild b;
      try {
        b = build_hardware(c.drawn.params, cache, o.build_jobs);
      } catch (const std::exception& e) {
        error = e.what();
      }
      const std::lock_guard<std::mutex> lock(mutex);
      c.built = error.empty();
      c.error = error;
      c.verilated = b.verilated;
      c.build_seconds = b.seconds;
      if (c.built) {
        err << "regress: " << label(c, count) << ": "
            << (b.verilated ? "verilated in " : "in the cache, checked in ") << fixed(b.seconds, 0)
            << " s\n";
        built.push_back(i);
      } else {
        err << "regress: " << label(c, count) << ": build failed: " << error << "\n";
      }
      err.flush();
      changed.notify_all();
    }
    const std::lock_guard<std::mutex> lock(mutex);
    building_done = true;
    changed.notify_all();
  });

  struct Running {
    std::size_t config;
    pid_t pid;
    Clock::time_point start;
  };
  std::vector<Running> running;
  for (;;) {
    std::unique_lock<std::mutex> lock(mutex);
    // Reap finished regressions.
    for (auto it = running.begin(); it != running.end();) {
      int status = 0;
      if (waitpid(it->pid, &status, WNOHANG) == it->pid) {
        Config& c = configs[it->config];
        c.exit_status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
        c.regress_seconds = seconds_since(it->start);
        read_report(c);
        err << "regress: " << label(c, count) << ": " << (c.clean ? "PASS" : "FAIL") << ", "
            << c.frames << " frames, " << c.compared << " fragments compared, "
            << c.value_mismatches + c.cycle_mismatches << " mismatches, in "
            << fixed(c.regress_seconds, 0) << " s\n"
            << std::flush;
        it = running.erase(it);
      } else {
        ++it;
      }
    }
    // Start what may start.
    while (!built.empty() && static_cast<int>(running.size()) < std::max(1, o.jobs)) {
      const std::size_t i = built.front();
      built.pop_front();
      Config& c = configs[i];
      const std::string runner = cache + "/" + c.hash + "/build/bumpsim-regress";
      err << "regress: " << label(c, count) << ": regressing (log " << c.log << ")\n" << std::flush;
      try {
        running.push_back(
            {i, start_logged(regression_arguments(o, c, runner), c.log), Clock::now()});
      } catch (const std::exception& e) {
        c.error = e.what();
      }
    }
    if (building_done && built.empty() && running.empty()) break;
    changed.wait_for(lock, std::chrono::milliseconds(200));
  }
  builder.join();
}

void run_slurm(const RegressOptions& o, std::vector<Config>& configs, const std::string& cache,
               const std::string& out_dir, std::ostream& out, std::ostream& err) {
  // Each task verilates (or finds in the cache) its configuration and runs
  // it: `regress --params <config-k>/params.json --verilate`.
  std::vector<std::string> shared = shared_arguments(o);
  shared.erase(shared.begin());  // "regress"
  const std::string dir = shell_quote(out_dir + "/config-") + "\"$SLURM_ARRAY_TASK_ID\"";
  SlurmArraySpec spec;
  spec.what = "regress";
  spec.job_name = "bumpsim-regress";
  spec.folder = out_dir;
  spec.script_name = "regress.sbatch";
  spec.tasks = configs.size();
  spec.time = o.time;
  spec.mem = o.mem;
  spec.partition = o.partition;
  spec.comment =
      "Task k verilates random hardware configuration k (once: the build cache) and regresses "
      "it; its report goes to config-<k>/report.json.";
  spec.command = shell_quote(this_program()) + " regress --verilate --build-cache " +
                 shell_quote(cache) + " --params " + dir + "/params.json --report " + dir +
                 "/report.json --wave-dir " + dir + (shared.empty() ? "" : " ") +
                 shell_words(shared);
  const SlurmJob job = submit_slurm_array(spec);
  out << "  submitted slurm job " << job.id << " (" << job.tasks << " tasks, script " << out_dir
      << "/regress.sbatch)\n"
      << std::flush;
  wait_slurm_array(
      job, "regress", configs.size(), "configurations",
      [&] {
        std::size_t n = 0;
        for (const Config& c : configs) n += fs::exists(c.report) ? 1 : 0;
        return n;
      },
      err);
  for (Config& c : configs) {
    c.log = out_dir + "/logs/task-" + std::to_string(c.drawn.index) + ".out";
    c.exit_status = fs::exists(c.report) ? 0 : -1;
    read_report(c);
  }
}

}  // namespace

std::vector<std::string> without_options(const std::vector<std::string>& args,
                                         const std::vector<std::string>& with_value,
                                         const std::vector<std::string>& flags) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const std::string name = a.substr(0, a.find('='));
    if (std::find(flags.begin(), flags.end(), a) != flags.end()) continue;
    if (std::find(with_value.begin(), with_value.end(), name) != with_value.end()) {
      if (name == a) ++i;  // the value is the next argument
      continue;
    }
    out.push_back(a);
  }
  return out;
}

bool run_random_hardware_regress(const RegressOptions& o, std::ostream& out, std::ostream& err) {
  const Clock::time_point start = Clock::now();
  const std::string cache =
      fs::absolute(o.build_cache.empty() ? default_hardware_cache() : o.build_cache)
          .lexically_normal()
          .string();
  fs::path out_path = fs::absolute(o.out_dir).lexically_normal();
  if (out_path.filename().empty()) out_path = out_path.parent_path();
  const std::string out_dir = out_path.string();
  // A folder that exists (a rerun writes over its configurations), or a new
  // one in a writable folder.
  require_writable_directory("--out-dir",
                             fs::is_directory(out_path) ? out_dir + "/regress.sbatch" : out_dir);
  require_writable_directory("--report", o.report);
  if (o.command_line.empty()) throw std::logic_error("regress: no command line to hand on");
  if (o.engine == "slurm") {
    // Before anything is written: a cluster that does not answer.
    std::string output;
    const int status = run_command("sinfo -h -o %P", output);
    if (status != 0) {
      throw std::runtime_error(
          "regress: the Slurm cluster does not answer (`sinfo -h -o %P`, exit " +
          std::to_string(status) + "): " + first_line(output));
    }
  }

  std::vector<Config> configs;
  int redraws = 0;
  for (const RandomHardware& r : draw_random_hardware_set(o.seed, o.random_hardware)) {
    Config c;
    c.drawn = r;
    c.hash = hardware_hash(r.params);
    c.dir = out_dir + "/config-" + std::to_string(r.index);
    c.params = c.dir + "/params.json";
    c.report = c.dir + "/report.json";
    c.log = c.dir + "/regress.log";
    redraws += r.redraws;
    configs.push_back(std::move(c));
  }
  out << "RTL regression of " << configs.size() << " random hardware configurations (seed "
      << o.seed << ", engine " << o.engine << ", build cache " << cache << ")";
  if (redraws > 0) out << "; " << redraws << " draws refused by the validation and redrawn";
  out << "\n";
  for (Config& c : configs) {
    fs::create_directories(c.dir);
    fs::remove(c.report);
    write_text_atomically(c.params, model::to_json(c.drawn.params).dump(2) + "\n");
    const model::Params& p = c.drawn.params;
    out << "  config " << c.drawn.index << " hw_" << c.hash << ": " << p.microarchitecture.pipes
        << " pipe(s), " << model::to_string(p.light_unit.domain) << " domain, renormalize "
        << model::to_string(p.light_unit.renormalize) << ", "
        << golden::to_string(p.angular_unit.sampler) << ", angle_bits " << p.angular_unit.angle_bits
        << ", sink ready " << fixed(p.microarchitecture.sink_ready_probability, 2) << ", bubbles "
        << fixed(p.microarchitecture.source_bubble_probability, 2);
    if (c.drawn.redraws > 0) {
      out << " (after " << c.drawn.redraws
          << " refused draw(s), first: " << c.drawn.refusals.front() << ")";
    }
    out << "\n";
  }
  out << std::flush;

  if (o.engine == "slurm") {
    run_slurm(o, configs, cache, out_dir, out, err);
  } else {
    run_local(o, configs, cache, err);
  }

  const double wall = seconds_since(start);
  std::int64_t frames = 0, compared = 0, mismatches = 0;
  int passed = 0;
  double build_seconds = 0.0, regress_seconds = 0.0;
  int verilated = 0;
  for (const Config& c : configs) {
    frames += c.frames;
    compared += c.compared;
    mismatches += c.value_mismatches + c.cycle_mismatches;
    passed += c.clean ? 1 : 0;
    build_seconds += c.build_seconds;
    regress_seconds += c.regress_seconds;
    verilated += c.verilated ? 1 : 0;
  }
  for (const Config& c : configs) {
    out << "  config " << c.drawn.index << " hw_" << c.hash << ": " << (c.clean ? "PASS" : "FAIL")
        << ", " << c.frames << " frames, " << c.compared << " fragments compared, "
        << c.value_mismatches << " value and " << c.cycle_mismatches << " cycle mismatches";
    if (o.engine == "local") {
      out << "; " << (c.verilated ? "verilated" : "cached") << " " << fixed(c.build_seconds, 0)
          << " s, regressed " << fixed(c.regress_seconds, 0) << " s";
    }
    out << "\n";
    if (!c.clean) {
      out << "    " << c.error << "\n"
          << "    reproducer: " << c.params << "\n"
          << "    rerun: " << rerun_command(o, c, cache) << "\n";
    }
  }
  const double per_hour = wall > 0 ? static_cast<double>(compared) / wall * 3600.0 : 0.0;
  const bool clean = passed == static_cast<int>(configs.size());
  out << (clean ? "PASS" : "FAIL") << ": " << configs.size() << " configurations (" << passed
      << " passed, " << verilated << " verilated, " << configs.size() - verilated
      << " from the cache), " << frames << " frames, " << compared << " fragments compared, "
      << mismatches << " mismatches; wall " << fixed(wall, 0) << " s, " << si(per_hour, 2)
      << "fragments compared per hour";
  if (o.engine == "local") {
    out << " (verilation " << fixed(build_seconds, 0) << " s, regression "
        << fixed(regress_seconds, 0) << " s in all)";
  }
  out << "\n";
  if (!o.report.empty()) {
    nlohmann::ordered_json report;
    report["seed"] = o.seed;
    report["engine"] = o.engine;
    report["build_cache"] = cache;
    report["configurations"] = nlohmann::json::array();
    for (const Config& c : configs) {
      report["configurations"].push_back({{"index", c.drawn.index},
                                          {"hardware", "hw_" + c.hash},
                                          {"params", c.params},
                                          {"redraws", c.drawn.redraws},
                                          {"clean", c.clean},
                                          {"error", c.error},
                                          {"frames", c.frames},
                                          {"compared", c.compared},
                                          {"value_mismatches", c.value_mismatches},
                                          {"cycle_mismatches", c.cycle_mismatches},
                                          {"verilated", c.verilated},
                                          {"build_seconds", c.build_seconds},
                                          {"regress_seconds", c.regress_seconds}});
    }
    report["frames"] = frames;
    report["compared"] = compared;
    report["mismatches"] = mismatches;
    report["wall_seconds"] = wall;
    report["fragments_compared_per_hour"] = per_hour;
    report["clean"] = clean;
    write_text_atomically(o.report, report.dump(2) + "\n");
  }
  return clean;
}

}  // namespace bm::cli
