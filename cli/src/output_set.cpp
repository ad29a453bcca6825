#include "bm/cli/output_set.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "bm/cli/image_io.hpp"
#include "bm/cli/interrupt_cleanup.hpp"

namespace bm::cli {

namespace {

[[noreturn]] void cannot_write(const std::string& path, int error) {
  throw FileError("'" + path + "': cannot write: " + std::strerror(error));
}

}  // namespace

OutputSet::~OutputSet() { discard(); }

void OutputSet::discard() {
  for (const Entry& e : entries_) {
    ::unlink(e.temp.c_str());
    InterruptCleanup::release(e.slot);
  }
  entries_.clear();
}

void OutputSet::write(const std::string& path, const std::function<void(const std::string&)>& write,
                      const std::string& temp_suffix) {
  for (const Entry& e : entries_) {
    if (e.path == path) throw std::invalid_argument("OutputSet: '" + path + "' written twice");
  }
  Entry e;
  e.path = path;
  e.temp = path + ".tmp." + std::to_string(::getpid()) + temp_suffix;
  // Registered before the file exists, so that no moment leaves it unknown
  // to the handler.
  e.slot = InterruptCleanup::add(e.temp);
  try {
    write(e.temp);
  } catch (...) {
    ::unlink(e.temp.c_str());
    InterruptCleanup::release(e.slot);
    throw;
  }
  entries_.push_back(std::move(e));
}

void OutputSet::commit() {
  // rename() onto a directory fails; found here, it fails before any target
  // has changed.
  for (const Entry& e : entries_) {
    struct stat st {};
    if (::stat(e.path.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) {
      const std::string path = e.path;
      discard();
      cannot_write(path, EISDIR);
    }
  }
  InterruptCleanup::Hold hold;
  // The old files, kept under a second temporary name until every rename
  // has succeeded.
  std::vector<std::string> backups(entries_.size());
  for (std::size_t k = 0; k < entries_.size(); ++k) {
    const std::string backup = entries_[k].temp + ".old";
    if (::link(entries_[k].path.c_str(), backup.c_str()) == 0) backups[k] = backup;
  }
  for (std::size_t k = 0; k < entries_.size(); ++k) {
    if (std::rename(entries_[k].temp.c_str(), entries_[k].path.c_str()) == 0) continue;
    const int error = errno;
    for (std::size_t j = 0; j < k; ++j) {
      if (backups[j].empty()) {
        ::unlink(entries_[j].path.c_str());
      } else {
        std::rename(backups[j].c_str(), entries_[j].path.c_str());
      }
    }
    for (const std::string& b : backups) {
      if (!b.empty()) ::unlink(b.c_str());
    }
    const std::string path = entries_[k].path;
    discard();
    cannot_write(path, error);
  }
  for (const std::string& b : backups) {
    if (!b.empty()) ::unlink(b.c_str());
  }
  for (const Entry& e : entries_) InterruptCleanup::release(e.slot);
  entries_.clear();
}

std::vector<std::string> OutputSet::paths() const {
  std::vector<std::string> p;
  p.reserve(entries_.size());
  for (const Entry& e : entries_) p.push_back(e.path);
  return p;
}

}  // namespace bm::cli
