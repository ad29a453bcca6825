#pragma once
// A line-by-line check of an OBJ file before tinyobjloader reads it.
// tinyobjloader is lenient (text where a number belongs reads as 0, indices
// are not checked against the vertex count), and it keeps no line numbers;
// this pass refuses what it would accept silently and remembers on which line
// every face is, so later errors can name it.
#include <string>
#include <vector>

namespace bm::scene {

struct ObjScan {
  std::vector<int> face_lines;  // the line of each `f`, in file order
  int point_elements = 0;       // `p` lines
  int line_elements = 0;        // `l` lines
  std::size_t positions = 0;    // `v` count
  std::size_t texcoords = 0;    // `vt` count
  std::size_t normals = 0;      // `vn` count
};

// Throws ImportError(file, "line N", ...) for: a v/vt/vn line whose numbers are
// missing, not numbers or not finite; a zero-length vn; an `f` with fewer than
// 3 or more than 255 corners, a corner that is not i, i/j, i//k or i/j/k, an
// index 0 or out of range (negative indices count back from the last vertex
// defined before the line); a line continuation (`\` at the end).
ObjScan scan_obj(const std::string& text, const std::string& file);

}  // namespace bm::scene
