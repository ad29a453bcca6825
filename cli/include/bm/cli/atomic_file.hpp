#pragma once
// Output files appear whole or not at all: the content is written to a
// temporary name in the same directory and renamed over the target only when
// every byte is written. A failed or interrupted write leaves no file behind.
#include <functional>
#include <string>
#include <vector>

#include "bm/model/rtl_build.hpp"

namespace bm::cli {

// Calls write(temp_path) and renames temp_path to path on success. If write
// throws, or the rename fails, the temporary is removed and the error
// propagates (a std::runtime_error naming the file).
void write_atomically(const std::string& path,
                      const std::function<void(const std::string&)>& write);

// A run can take minutes; an output that cannot be written should say so
// before it starts rather than after. FileError "'<path>': cannot write
// (<option>): <reason>" when path's directory is not writable; nothing for
// an empty path.
void require_writable_directory(const std::string& option, const std::string& path);

// A whole text file, atomically; std::runtime_error "'<path>': cannot write".
void write_text_atomically(const std::string& path, const std::string& text);

// A set of text files in `dir` (created if missing), all or none: each is
// written atomically, and if one fails the ones already written are removed
// and the error propagates. With `skip_unchanged`, a file whose content is
// already there is left untouched (its time stamp too). Returns the paths
// written.
std::vector<std::string> write_file_set(const std::string& dir,
                                        const std::vector<model::GeneratedFile>& files,
                                        bool skip_unchanged = false);

}  // namespace bm::cli
