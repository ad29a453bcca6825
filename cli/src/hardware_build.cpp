#include "bm/cli/hardware_build.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <thread>

#include "bm/cli/atomic_file.hpp"
#include "bm/cli/random_hardware.hpp"
#include "bm/cli/shell_command.hpp"
#include "bm/cli/slurm_array.hpp"
#include "bm/model/params_json.hpp"

// BM_SOURCE_DIR, BM_BINARY_DIR, BM_CMAKE_COMMAND, BM_CMAKE_GENERATOR,
// BM_CXX_COMPILER and BM_BUILD_TYPE: this build's, from cli/CMakeLists.txt.

namespace bm::cli {

namespace {

namespace fs = std::filesystem;

// Holds an exclusive lock on a file for its lifetime.
class FileLock {
 public:
  explicit FileLock(const std::string& path)
      : fd_(::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644)) {
    if (fd_ < 0 || ::flock(fd_, LOCK_EX) != 0) {
      throw std::runtime_error("'" + path + "': cannot lock: " + std::strerror(errno));
    }
  }
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;
  ~FileLock() {
    if (fd_ >= 0) ::close(fd_);
  }

 private:
  int fd_;
};

// The last line of the log that names an error, else its last line.
std::string log_error(const std::string& log) {
  std::ifstream in(log);
  std::string line, last, error;
  while (std::getline(in, line)) {
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    last = line;
    if (error.empty() && (line.find("rror") != std::string::npos)) error = line;
  }
  return error.empty() ? last : error;
}

void run_logged(const std::string& command, const HardwareBuild& b, const char* step) {
  std::string output;
  const int status = run_command(command + " >>" + shell_quote(b.log), output);
  if (status != 0) {
    throw std::runtime_error("hardware " + b.name + ": " + step + " failed (exit " +
                             std::to_string(status) + "; log " + b.log + "): " + log_error(b.log));
  }
}

}  // namespace

std::string default_hardware_cache() { return std::string(BM_BINARY_DIR) + "/hardware"; }

HardwareBuild build_hardware(const model::Params& p, const std::string& cache, int jobs) {
  const auto start = std::chrono::steady_clock::now();
  const std::string hash = hardware_hash(p);
  HardwareBuild b;
  b.name = "hw_" + hash;
  b.dir = fs::absolute(fs::path(cache) / hash).lexically_normal().string();
  const std::string build = b.dir + "/build";
  b.runner = build + "/bumpsim-regress";
  b.log = b.dir + "/build.log";
  fs::create_directories(b.dir);
  FileLock lock(b.dir + "/lock");
  // The hardware part only: the build does not depend on the environment.
  const std::string params = b.dir + "/hardware.json";
  const std::string text = model::hardware_json(p).dump(2) + "\n";
  {
    std::ifstream in(params);
    const std::string old((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (old != text) write_text_atomically(params, text);
  }
  b.verilated = !fs::exists(b.runner);
  if (!fs::exists(build + "/CMakeCache.txt")) {
    run_logged(shell_quote(BM_CMAKE_COMMAND) + " -S " +
                   shell_quote(std::string(BM_SOURCE_DIR) + "/tb/hardware") + " -B " +
                   shell_quote(build) + " -G " + shell_quote(BM_CMAKE_GENERATOR) +
                   " -DCMAKE_BUILD_TYPE=" + shell_quote(BM_BUILD_TYPE) + " -DCMAKE_CXX_COMPILER=" +
                   shell_quote(BM_CXX_COMPILER) + " -DBM_MAIN_BUILD=" + shell_quote(BM_BINARY_DIR) +
                   " -DBM_HARDWARE=" + shell_quote(params) + " -DBM_HARDWARE_NAME=" + b.name,
               b, "configuring its build");
  }
  run_logged(
      shell_quote(BM_CMAKE_COMMAND) + " --build " + shell_quote(build) + " -j " +
          std::to_string(
              jobs > 0 ? jobs : std::max(1, static_cast<int>(std::thread::hardware_concurrency()))),
      b, "building its Verilated pipeline");
  b.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return b;
}

}  // namespace bm::cli
