// The OBJ pre-check (what it refuses is listed in obj_scan.hpp).
#include "obj_scan.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "bm/scene/import_error.hpp"

namespace bm::scene {

namespace {

std::vector<std::string> tokens_of(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream in(line);
  std::string token;
  while (in >> token) out.push_back(token);
  return out;
}

// A whole-token decimal number.
bool parse_number(const std::string& token, double* out) {
  if (token.empty()) return false;
  char* end = nullptr;
  errno = 0;
  *out = std::strtod(token.c_str(), &end);
  return end == token.c_str() + token.size();
}

bool parse_index(const std::string& text, long* out) {
  if (text.empty()) return false;
  char* end = nullptr;
  errno = 0;
  *out = std::strtol(text.c_str(), &end, 10);
  return end == text.c_str() + text.size() && errno == 0;
}

struct PendingIndex {
  long value;
  int line;
  int kind;  // 0 v, 1 vt, 2 vn
};

const char* kind_name(int kind) {
  return kind == 0 ? "vertex" : kind == 1 ? "texture coordinate" : "normal";
}

}  // namespace

ObjScan scan_obj(const std::string& text, const std::string& file) {
  ObjScan scan;
  std::vector<PendingIndex> positive;  // checked once every count is known
  std::istringstream in(text);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::string where = "line " + std::to_string(number);
    const auto hash = line.find('#');
    const std::vector<std::string> t = tokens_of(line.substr(0, hash));
    if (t.empty()) continue;
    if (line.substr(0, hash).find_last_not_of(" \t") != std::string::npos &&
        t.back().back() == '\\') {
      throw ImportError(file, where, "line continuations ('\\') are not supported");
    }
    const std::string& key = t[0];
    if (key == "v" || key == "vt" || key == "vn") {
      const std::size_t needed = key == "vt" ? 1 : 3;
      if (t.size() - 1 < needed) {
        throw ImportError(file, where,
                          "'" + key + "' needs " + std::to_string(needed) + " numbers, got " +
                              std::to_string(t.size() - 1));
      }
      double values[3] = {0, 0, 0};
      for (std::size_t i = 1; i < t.size(); ++i) {
        double v = 0.0;
        if (!parse_number(t[i], &v)) {
          throw ImportError(file, where, "'" + one_line(t[i], 40) + "' is not a number");
        }
        if (!std::isfinite(v)) {
          throw ImportError(file, where, "'" + key + "' has a value that is not finite");
        }
        if (i <= 3) values[i - 1] = v;
      }
      if (key == "v") ++scan.positions;
      if (key == "vt") ++scan.texcoords;
      if (key == "vn") {
        if (values[0] == 0.0 && values[1] == 0.0 && values[2] == 0.0) {
          throw ImportError(file, where, "normal has zero length");
        }
        ++scan.normals;
      }
    } else if (key == "f") {
      const std::size_t corners = t.size() - 1;
      if (corners < 3) throw ImportError(file, where, "a face needs at least 3 corners");
      if (corners > 255) {
        throw ImportError(
            file, where,
            "a face of " + std::to_string(corners) + " corners is over the limit of 255");
      }
      for (std::size_t c = 1; c < t.size(); ++c) {
        // i, i/j, i//k, i/j/k
        std::vector<std::string> parts;
        std::string part;
        std::istringstream corner(t[c]);
        while (std::getline(corner, part, '/')) parts.push_back(part);
        if (!t[c].empty() && t[c].back() == '/') parts.push_back("");
        const bool shape_ok = parts.size() >= 1 && parts.size() <= 3 && !parts[0].empty() &&
                              !(parts.size() == 3 && parts[2].empty()) &&
                              !(parts.size() == 2 && parts[1].empty());
        if (!shape_ok) {
          throw ImportError(
              file, where,
              "face corner '" + one_line(t[c], 40) + "' is not v, v/vt, v//vn or v/vt/vn");
        }
        const std::size_t counts[3] = {scan.positions, scan.texcoords, scan.normals};
        for (std::size_t k = 0; k < parts.size(); ++k) {
          if (parts[k].empty()) continue;
          long index = 0;
          if (!parse_index(parts[k], &index)) {
            throw ImportError(file, where,
                              "face corner '" + one_line(t[c], 40) + "': '" +
                                  one_line(parts[k], 20) + "' is not an integer");
          }
          const int kind = static_cast<int>(k);
          if (index == 0) {
            throw ImportError(file, where,
                              std::string(kind_name(kind)) + " index 0 (OBJ indices start at 1)");
          }
          if (index < 0 && static_cast<std::size_t>(-index) > counts[k]) {
            throw ImportError(file, where,
                              std::string(kind_name(kind)) + " index " + std::to_string(index) +
                                  " is out of range: " + std::to_string(counts[k]) +
                                  " defined before this line");
          }
          if (index > 0) positive.push_back({index, number, kind});
        }
      }
      scan.face_lines.push_back(number);
    } else if (key == "p") {
      ++scan.point_elements;
    } else if (key == "l") {
      ++scan.line_elements;
    }
  }
  const std::size_t totals[3] = {scan.positions, scan.texcoords, scan.normals};
  for (const PendingIndex& p : positive) {
    if (static_cast<std::size_t>(p.value) > totals[p.kind]) {
      throw ImportError(file, "line " + std::to_string(p.line),
                        std::string(kind_name(p.kind)) + " index " + std::to_string(p.value) +
                            " is out of range: the file has " + std::to_string(totals[p.kind]));
    }
  }
  return scan;
}

}  // namespace bm::scene
