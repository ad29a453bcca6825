#include "bm/cli/atomic_file.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "bm/cli/image_io.hpp"

namespace bm::cli {

void write_atomically(const std::string& path,
                      const std::function<void(const std::string&)>& write) {
  // The suffix matches .gitignore's *.tmp.* and stays in the target directory,
  // so rename() is atomic and never crosses a file system.
  const std::string temp = path + ".tmp." + std::to_string(::getpid());
  try {
    write(temp);
  } catch (...) {
    std::remove(temp.c_str());
    throw;
  }
  if (std::rename(temp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    std::remove(temp.c_str());
    throw std::runtime_error("cannot write '" + path + "': " + std::strerror(err));
  }
}

void write_text_atomically(const std::string& path, const std::string& text) {
  write_atomically(path, [&](const std::string& temp) {
    std::ofstream f(temp, std::ios::binary);
    f << text;
    f.close();
    if (!f) throw std::runtime_error("'" + path + "': cannot write");
  });
}

std::vector<std::string> write_file_set(const std::string& dir,
                                        const std::vector<model::GeneratedFile>& files,
                                        bool skip_unchanged) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::runtime_error("'" + dir + "': cannot create: " + ec.message());
  std::vector<std::string> written;
  try {
    for (const model::GeneratedFile& f : files) {
      const std::string path = (std::filesystem::path(dir) / f.name).string();
      if (skip_unchanged) {
        std::ifstream in(path, std::ios::binary);
        const std::string old{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
        if (in.is_open() && old == f.content) continue;
      }
      write_text_atomically(path, f.content);
      written.push_back(path);
    }
  } catch (...) {
    for (const std::string& path : written) std::remove(path.c_str());
    throw;
  }
  return written;
}

void require_writable_directory(const std::string& option, const std::string& path) {
  if (path.empty()) return;
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  const std::string d = dir.empty() ? "." : dir.string();
  if (::access(d.c_str(), W_OK | X_OK) != 0) {
    throw FileError("'" + path + "': cannot write (" + option + "): " + std::strerror(errno));
  }
}

}  // namespace bm::cli
