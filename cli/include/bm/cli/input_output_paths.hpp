#pragma once
// An output must never replace a file the same run reads: the rename of the
// output would destroy the input (`render --height-map m.png --out m.png`).
#include <string>
#include <vector>

namespace bm::cli {

struct NamedPath {
  std::string option;  // "--out", "--height-map", ...
  std::string path;    // empty: the option was not given
};

// UsageError "<output option>: '<path>' is the input of <input option>" when
// an output names an existing input file: the same file by any spelling
// (./m.png, a symbolic link, a hard link), judged by device and inode.
void refuse_overwriting_inputs(const std::vector<NamedPath>& outputs,
                               const std::vector<NamedPath>& inputs);

}  // namespace bm::cli
