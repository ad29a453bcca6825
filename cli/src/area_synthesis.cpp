#include "bm/cli/area_synthesis.hpp"

#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <regex>
#include <stdexcept>

#include "bm/cli/atomic_file.hpp"
#include "bm/cli/image_io.hpp"
#include "bm/cli/shell_command.hpp"
#include "bm/cli/text_hash.hpp"
#include "bm/model/params_json.hpp"

namespace bm::cli {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string cache_dir_of(const AreaSynthesisOptions& o) {
  return o.cache_dir.empty() ? default_area_cache() : o.cache_dir;
}

std::string command_of(const AreaSynthesisOptions& o) {
  if (!o.command.empty()) return o.command;
  if (const char* env = std::getenv("BM_SYNTH"); env != nullptr && *env != '\0') return env;
  return shell_quote(std::string(BM_SOURCE_DIR) + "/scripts/synth");
}

// The cached figures of `hardware`, if the file holds them (a damaged file or
// another configuration under the same name counts as absent).
std::optional<model::AreaFigures> read_cached(const fs::path& file, const json& hardware) {
  std::ifstream in(file);
  if (!in) return std::nullopt;
  try {
    const json j = json::parse(in);
    if (j.at("hardware") != hardware) return std::nullopt;
    model::AreaFigures f;
    f.cells = j.at("cells").get<double>();
    f.ffs = j.at("ffs").get<double>();
    f.levels = j.at("levels").get<double>();
    return f;
  } catch (const json::exception&) {
    return std::nullopt;
  }
}

}  // namespace

std::string default_area_cache() {
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg != nullptr && *xdg != '\0') {
    return (fs::path(xdg) / "bumpsim" / "area").string();
  }
  const char* home = std::getenv("HOME");
  return (fs::path(home != nullptr ? home : ".") / ".cache" / "bumpsim" / "area").string();
}

void prepare_area_cache(const AreaSynthesisOptions& o) {
  const std::string dir = cache_dir_of(o);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw FileError("'" + dir + "': cannot write (--area-cache): " + ec.message());
  if (::access(dir.c_str(), W_OK | X_OK) != 0) {
    throw FileError("'" + dir + "': cannot write (--area-cache): " + std::strerror(errno));
  }
}

AreaSynthesis::AreaSynthesis(AreaSynthesisOptions o) : options_(std::move(o)) {}

model::AreaFigures AreaSynthesis::figures(const model::Params& p) {
  const fs::path dir = cache_dir_of(options_);
  const std::string hash = hardware_hash(p);
  const json hardware = model::hardware_json(p);
  const fs::path file = dir / (hash + ".json");
  if (const auto cached = read_cached(file, hardware)) {
    ++cached_;
    return *cached;
  }
  std::error_code made;
  fs::create_directories(dir, made);
  const fs::path params = dir / (hash + ".params.json");
  const fs::path keep = dir / (hash + ".synth");
  write_text_atomically(params.string(), model::to_json(p).dump(2) + "\n");
  const std::string command = command_of(options_) + " --params " + shell_quote(params.string()) +
                              " --keep " + shell_quote(keep.string()) + " bm_top";
  const auto start = std::chrono::steady_clock::now();
  std::string output;
  const int status = run_command(command, output);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::error_code ec;
  fs::remove(params, ec);
  if (status != 0) {
    throw std::runtime_error("area synthesis: `" + command + "` failed (exit " +
                             std::to_string(status) + "): " + first_line(output));
  }
  static const std::regex line(R"((^|\n)bm_top\s+([0-9]+)\s+([0-9]+)\s+([0-9]+))");
  std::smatch m;
  if (!std::regex_search(output, m, line)) {
    throw std::runtime_error(
        "area synthesis: `" + command +
        "` printed no line 'bm_top <cells> <flip-flops> <levels>': " + first_line(output));
  }
  model::AreaFigures f;
  f.cells = std::stod(m[2]);
  f.ffs = std::stod(m[3]);
  f.levels = std::stod(m[4]);
  const json entry = {{"hash", hash},       {"cells", f.cells},   {"ffs", f.ffs},
                      {"levels", f.levels}, {"seconds", seconds}, {"hardware", hardware}};
  write_text_atomically(file.string(), entry.dump(2) + "\n");
  ++synthesized_;
  return f;
}

}  // namespace bm::cli
