#pragma once
// Output files appear whole or not at all: the content is written to a
// temporary name in the same directory and renamed over the target only when
// every byte is written. A failed or interrupted write leaves no file behind.
// The functions here are the one-file and text cases of OutputSet
// (output_set.hpp), which does the same for a set of files.
#include <functional>
#include <string>
#include <vector>

#include "bm/cli/output_set.hpp"
#include "bm/model/rtl_build.hpp"

namespace bm::cli {

// Calls write(temp_path) and renames temp_path to path on success. If write
// throws, or the rename fails, the temporary is removed and the error
// propagates (a rename failure as FileError "'<path>': cannot write: <reason>").
void write_atomically(const std::string& path,
                      const std::function<void(const std::string&)>& write);

// A run can take minutes; an output that cannot be written should say so
// before it starts rather than after. FileError "'<path>': cannot write
// (<option>): <reason>" when path's directory is not writable or path is a
// directory; nothing for an empty path.
void require_writable_directory(const std::string& option, const std::string& path);

// A whole text file into `outputs`; FileError "'<path>': cannot write:
// <reason>" with the system's reason (a full disk, a quota, a file size
// limit).
void write_text(OutputSet& outputs, const std::string& path, const std::string& text);

// write_text as a set of one file.
void write_text_atomically(const std::string& path, const std::string& text);

// A set of text files in `dir` (created if missing), all or none (an
// OutputSet). With `skip_unchanged`, a file whose content is already there
// is left untouched (its time stamp too). Returns the paths written.
std::vector<std::string> write_file_set(const std::string& dir,
                                        const std::vector<model::GeneratedFile>& files,
                                        bool skip_unchanged = false);

}  // namespace bm::cli
