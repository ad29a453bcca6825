#pragma once
// The outputs of one run as a transaction: every file appears, or none does
// and the files that were there before are left as they were. Each output is
// written to a temporary in its target's directory (so that the rename stays
// on one file system and is atomic) and registered with InterruptCleanup;
// commit() renames them over their targets only once every one is written.
// A set destroyed without commit() (an error, an exception) removes its
// temporaries, and SIGINT, SIGTERM or SIGHUP at any moment removes them too.
//
// Temporary names are "<target>.tmp.<pid>" plus an optional suffix; the
// repository's .gitignore matches them with *.tmp.*.
#include <functional>
#include <string>
#include <vector>

namespace bm::cli {

class OutputSet {
 public:
  OutputSet() = default;
  ~OutputSet();
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;

  // Calls write(temporary) to fill the temporary of `path`. If it throws,
  // that temporary is removed and the exception propagates (the set stays
  // usable; its other outputs are kept until commit or destruction).
  // temp_suffix is for writers that insist on an extension (SystemC's VCD
  // writer appends ".vcd"). A path already in the set is a logic error
  // (std::invalid_argument): the commands check their outputs apart first.
  void write(const std::string& path, const std::function<void(const std::string&)>& write,
             const std::string& temp_suffix = {});

  // Renames every temporary over its target, in the order written. Targets
  // that are directories are refused before the first rename. An existing
  // target is kept as a hard link until the end, so that if a rename fails
  // the targets renamed before it get their old files back (where the file
  // system has hard links). SIGINT and SIGTERM wait for the renames to end.
  // FileError "'<path>': cannot write: <reason>"; afterwards the set is empty
  // either way.
  void commit();

  // The targets, in the order written.
  std::vector<std::string> paths() const;
  bool empty() const { return entries_.empty(); }

 private:
  struct Entry {
    std::string path;
    std::string temp;
    int slot = -1;  // in InterruptCleanup
  };
  void discard();

  std::vector<Entry> entries_;
};

}  // namespace bm::cli
