// Runs a command and fails unless it succeeds within a peak resident set
// size: bm_peak_rss <limit-bytes> <program> [arguments...]. The peak is the
// child's ru_maxrss (wait4), so nothing of this wrapper counts.
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

extern char** environ;

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: bm_peak_rss <limit-bytes> <program> [arguments...]\n");
    return 2;
  }
  char* end = nullptr;
  errno = 0;
  const unsigned long long limit = std::strtoull(argv[1], &end, 10);
  if (errno != 0 || end == argv[1] || *end != '\0' || limit == 0) {
    std::fprintf(stderr, "bm_peak_rss: limit '%s' is not a positive number of bytes\n", argv[1]);
    return 2;
  }
  pid_t child = 0;
  const int spawned = posix_spawnp(&child, argv[2], nullptr, nullptr, argv + 2, environ);
  if (spawned != 0) {
    std::fprintf(stderr, "bm_peak_rss: cannot run '%s': %s\n", argv[2], std::strerror(spawned));
    return 2;
  }
  int status = 0;
  rusage usage{};
  if (wait4(child, &status, 0, &usage) != child) {
    std::fprintf(stderr, "bm_peak_rss: wait4: %s\n", std::strerror(errno));
    return 2;
  }
  const unsigned long long peak = static_cast<unsigned long long>(usage.ru_maxrss) * 1024;  // KiB
  std::printf("bm_peak_rss: peak resident set %.1f MB, limit %.1f MB\n", peak / 1e6, limit / 1e6);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::fprintf(stderr, "bm_peak_rss: '%s' did not succeed (status %d)\n", argv[2], status);
    return 1;
  }
  if (peak > limit) {
    std::fprintf(stderr, "bm_peak_rss: peak resident set %llu bytes exceeds the limit of %llu\n",
                 peak, limit);
    return 1;
  }
  return 0;
}
