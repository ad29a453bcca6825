#pragma once
// Running a command line through the shell for the commands that drive other
// programs (Slurm's, the synthesis script), and quoting for it.
#include <string>

namespace bm::cli {

// Runs `command` (through /bin/sh) and returns its exit status (-1 when it
// did not exit normally) and its output, stdout and stderr together.
int run_command(const std::string& command, std::string& output);

// `s` as one shell word, in single quotes.
std::string shell_quote(const std::string& s);

// The first line of a command's output, with " ..." when more follow.
std::string first_line(std::string s);

}  // namespace bm::cli
