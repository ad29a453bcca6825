#pragma once
// A Slurm job array: the batch script (one task per array index, each running
// one command line with its index in $SLURM_ARRAY_TASK_ID), its submission
// with sbatch, and the wait for it with squeue (progress) and sacct (the
// tasks that failed). `bumpsim sweep` and `bumpsim regress --random-hardware`
// run on a cluster through it.
#include <cstddef>
#include <functional>
#include <iosfwd>
#include <string>

namespace bm::cli {

struct SlurmArraySpec {
  std::string what;         // the command, for messages ("sweep")
  std::string job_name;     // sbatch --job-name
  std::string folder;       // the script goes here, the tasks' logs to logs/
  std::string script_name;  // the script's file name in folder
  std::size_t tasks = 1;    // array indices 0 .. tasks - 1
  std::string time;         // --time per task
  std::string mem;          // --mem per task
  std::string partition;    // empty: the cluster's default
  std::string comment;      // a line saying what a task does
  std::string command;      // a task's command line (shell text)
};

struct SlurmJob {
  std::string id;
  std::size_t tasks = 0;
};

// Writes the script and submits it. Throws std::runtime_error naming the
// sbatch command and Slurm's first line of output when sbatch fails.
SlurmJob submit_slurm_array(const SlurmArraySpec& spec);

// Waits until the job has left the queue, with progress on err counting
// done() of todo units; then names the tasks sacct does not call COMPLETED.
void wait_slurm_array(const SlurmJob& job, const std::string& what, std::size_t todo,
                      const std::string& unit, const std::function<std::size_t()>& done,
                      std::ostream& err);

}  // namespace bm::cli
