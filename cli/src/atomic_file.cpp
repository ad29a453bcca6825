#include "bm/cli/atomic_file.hpp"

#include <sys/stat.h>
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
  OutputSet outputs;
  outputs.write(path, write);
  outputs.commit();
}

void write_text(OutputSet& outputs, const std::string& path, const std::string& text) {
  outputs.write(path, [&](const std::string& temp) {
    const auto fail = [&](int error) {
      throw FileError("'" + path + "': cannot write: " + std::strerror(error != 0 ? error : EIO));
    };
    std::FILE* f = std::fopen(temp.c_str(), "wb");
    if (f == nullptr) fail(errno);
    errno = 0;
    const bool written = std::fwrite(text.data(), 1, text.size(), f) == text.size();
    int error = written ? 0 : errno;
    // Buffered bytes meet a full disk only here.
    errno = 0;
    if (std::fclose(f) != 0 && error == 0) error = errno != 0 ? errno : EIO;
    if (!written || error != 0) fail(error);
  });
}

void write_text_atomically(const std::string& path, const std::string& text) {
  OutputSet outputs;
  write_text(outputs, path, text);
  outputs.commit();
}

std::vector<std::string> write_file_set(const std::string& dir,
                                        const std::vector<model::GeneratedFile>& files,
                                        bool skip_unchanged) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw FileError("'" + dir + "': cannot create: " + ec.message());
  OutputSet outputs;
  for (const model::GeneratedFile& f : files) {
    const std::string path = (std::filesystem::path(dir) / f.name).string();
    if (skip_unchanged) {
      std::ifstream in(path, std::ios::binary);
      const std::string old{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
      if (in.is_open() && old == f.content) continue;
    }
    write_text(outputs, path, f.content);
  }
  std::vector<std::string> written = outputs.paths();
  outputs.commit();
  return written;
}

void require_writable_directory(const std::string& option, const std::string& path) {
  if (path.empty()) return;
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) {
    throw FileError("'" + path + "': cannot write (" + option + "): " + std::strerror(EISDIR));
  }
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  const std::string d = dir.empty() ? "." : dir.string();
  if (::access(d.c_str(), W_OK | X_OK) != 0) {
    throw FileError("'" + path + "': cannot write (" + option + "): " + std::strerror(errno));
  }
}

}  // namespace bm::cli
