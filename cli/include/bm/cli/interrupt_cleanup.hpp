#pragma once
// Temporaries that must not outlive the process: if SIGINT, SIGTERM or SIGHUP
// ends a run, the handler unlinks every registered path and then dies of the
// signal as the default action would (the shell sees 128 + n). The handler
// only reads a fixed table of C strings and calls unlink(), sigaction() and
// raise(), all async-signal-safe; the table's strings are copied and freed
// outside it.
#include <string>

namespace bm::cli {

// A registered path holds a slot until released. The first registration
// installs the handlers, for each signal whose disposition is still the
// default: a signal the caller ignores (nohup, a background job's SIGINT)
// stays ignored, and a handler installed by someone else is left alone.
class InterruptCleanup {
 public:
  // Enough for every output of the largest run (kMaxFrames frames of three
  // methods), with room to spare.
  static constexpr int kMaxPaths = 1 << 15;

  // Registers path; returns its slot. std::length_error when the table is
  // full, before anything is written.
  static int add(const std::string& path);
  // Forgets a slot (the file was renamed or removed); a negative slot is
  // ignored.
  static void release(int slot);

  // While a Hold lives, a signal is recorded instead of acted on, and acted
  // on when the last Hold ends: the renames of a commit run to completion,
  // so that a signal never splits a set of outputs.
  class Hold {
   public:
    Hold();
    ~Hold();
    Hold(const Hold&) = delete;
    Hold& operator=(const Hold&) = delete;
  };
};

}  // namespace bm::cli
