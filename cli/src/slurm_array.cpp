#include "bm/cli/slurm_array.hpp"

#include <sys/wait.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "bm/cli/atomic_file.hpp"
#include "bm/cli/parallel.hpp"
#include "bm/cli/shell_command.hpp"

namespace bm::cli {

namespace fs = std::filesystem;

SlurmJob submit_slurm_array(const SlurmArraySpec& spec) {
  const fs::path abs = fs::absolute(spec.folder);
  fs::create_directories(abs / "logs");
  std::ostringstream script;
  script << "#!/bin/bash\n"
         << "#SBATCH --job-name=" << spec.job_name << "\n"
         << "#SBATCH --array=0-" << spec.tasks - 1 << "\n"
         << "#SBATCH --output=" << (abs / "logs" / "task-%a.out").string() << "\n"
         << "#SBATCH --time=" << spec.time << "\n"
         << "#SBATCH --mem=" << spec.mem << "\n";
  if (!spec.partition.empty()) script << "#SBATCH --partition=" << spec.partition << "\n";
  script << "# " << spec.comment << "\n"
         << "exec " << spec.command << "\n";
  const fs::path path = abs / spec.script_name;
  write_text_atomically(path.string(), script.str());
  std::string output;
  const std::string command = "sbatch --parsable " + shell_quote(path.string());
  const int status = run_command(command, output);
  if (status != 0) {
    throw std::runtime_error(spec.what + ": `" + command + "` failed (exit " +
                             std::to_string(status) + "): " + first_line(output));
  }
  SlurmJob job;
  job.id = first_line(output);
  job.id = job.id.substr(0, job.id.find(';'));
  job.tasks = spec.tasks;
  return job;
}

void wait_slurm_array(const SlurmJob& job, const std::string& what, std::size_t todo,
                      const std::string& unit, const std::function<std::size_t()>& done,
                      std::ostream& err) {
  Progress progress(err, what + " (slurm job " + job.id + ")", todo, stderr_is_interactive(), unit);
  std::size_t shown = 0;
  for (;;) {
    std::string output;
    const int status = run_command("squeue -h -j " + job.id + " -o %i", output);
    if (status != 0) {
      throw std::runtime_error(what + ": `squeue -h -j " + job.id +
                               "` failed: " + first_line(output));
    }
    const std::size_t now = done();
    while (shown < std::min(now, todo)) {
      progress.advance();
      ++shown;
    }
    if (output.find_first_not_of(" \n") == std::string::npos) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
  }
  progress.finish();
  std::string output;
  if (run_command("sacct -n -P -X -j " + job.id + " -o JobID,State,ExitCode", output) == 0) {
    std::istringstream lines(output);
    std::string line;
    while (std::getline(lines, line)) {
      if (line.find("COMPLETED") == std::string::npos && line.find('|') != std::string::npos) {
        err << what << ": slurm task " << line << "\n";
      }
    }
  }
}

}  // namespace bm::cli
