// Resolving and reading the files a scene references, inside its folder.
#include "scene_paths.hpp"

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <system_error>

#include "bm/scene/import_error.hpp"

namespace bm::scene {

namespace fs = std::filesystem;

namespace {

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

std::string quoted(const std::string& s) { return "'" + one_line(s, 200) + "'"; }

}  // namespace

std::string percent_decode(const std::string& uri) {
  std::string out;
  for (std::size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] == '%' && i + 2 < uri.size()) {
      const int hi = hex_value(uri[i + 1]);
      const int lo = hex_value(uri[i + 2]);
      if (hi >= 0 && lo >= 0) {
        out += static_cast<char>(hi * 16 + lo);
        i += 2;
        continue;
      }
    }
    out += uri[i];
  }
  return out;
}

bool lies_inside(const fs::path& folder, const fs::path& path) {
  std::error_code ec;
  const fs::path root = fs::weakly_canonical(folder, ec);
  if (ec) return false;
  const fs::path real = fs::weakly_canonical(path, ec);
  if (ec) return false;
  auto r = root.begin();
  auto p = real.begin();
  for (; r != root.end(); ++r, ++p) {
    if (r->empty()) continue;  // a trailing separator
    if (p == real.end() || *r != *p) return false;
  }
  return true;
}

fs::path resolve_reference(const fs::path& folder, const std::string& reference, bool allow_outside,
                           const std::string& file, const std::string& element,
                           const std::string& what) {
  if (reference.empty()) throw ImportError(file, element, what + " is empty");
  if (reference.find('\0') != std::string::npos) {
    throw ImportError(file, element, what + " contains a NUL character");
  }
  const fs::path ref(reference);
  if (!allow_outside) {
    if (ref.is_absolute() || ref.has_root_name() || ref.has_root_directory()) {
      throw ImportError(file, element,
                        what + " " + quoted(reference) +
                            " is an absolute path; files must lie in the scene's folder "
                            "(ImportOptions::allow_outside_paths)");
    }
    int depth = 0;
    for (const auto& part : ref) {
      if (part == "..") {
        if (--depth < 0) {
          throw ImportError(file, element,
                            what + " " + quoted(reference) +
                                " leaves the scene's folder "
                                "(ImportOptions::allow_outside_paths)");
        }
      } else if (!part.empty() && part != ".") {
        ++depth;
      }
    }
  }
  const fs::path full = ref.is_absolute() ? ref : folder / ref;
  std::error_code ec;
  const auto status = fs::status(full, ec);
  if (ec || !fs::exists(status)) {
    throw ImportError(file, element, "file " + quoted(full.string()) + " not found");
  }
  if (!fs::is_regular_file(status)) {
    throw ImportError(file, element, quoted(full.string()) + " is not a regular file");
  }
  if (!allow_outside && !lies_inside(folder, full)) {
    throw ImportError(file, element,
                      what + " " + quoted(reference) +
                          " leads out of the scene's folder through a symbolic link "
                          "(ImportOptions::allow_outside_paths)");
  }
  return full;
}

FileRead read_file_bytes(const fs::path& path, std::vector<unsigned char>& bytes) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return FileRead::kCannotOpen;
  // Not a byte at a time through istreambuf_iterator: a regular file is read
  // in one block one byte longer than its size, so that one read finds the
  // end; anything else (or a file that grew) in 64 KiB blocks.
  constexpr std::size_t kBlock = std::size_t{1} << 16;
  std::error_code no_size;
  const std::uintmax_t size = fs::file_size(path, no_size);
  std::size_t block = !no_size && size < kBlock ? static_cast<std::size_t>(size) + 1 : kBlock;
  bytes.clear();
  for (;;) {
    const std::size_t old = bytes.size();
    bytes.resize(old + block);
    in.read(reinterpret_cast<char*>(bytes.data() + old), static_cast<std::streamsize>(block));
    bytes.resize(old + static_cast<std::size_t>(in.gcount()));
    if (!in) break;
    block = kBlock;
  }
  return in.bad() ? FileRead::kCannotRead : FileRead::kOk;
}

std::vector<unsigned char> read_whole_file(const fs::path& path, const std::string& file,
                                           const std::string& element) {
  std::vector<unsigned char> bytes;
  switch (read_file_bytes(path, bytes)) {
    case FileRead::kCannotOpen:
      throw ImportError(file, element, "cannot open " + quoted(path.string()));
    case FileRead::kCannotRead:
      throw ImportError(file, element, "cannot read " + quoted(path.string()));
    case FileRead::kOk:
      break;
  }
  return bytes;
}

fs::path folder_of(const std::string& path) {
  const fs::path parent = fs::path(path).parent_path();
  return parent.empty() ? fs::path(".") : parent;
}

}  // namespace bm::scene
