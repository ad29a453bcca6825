#pragma once
// The one error type of scene import. Its message is one line,
//   FILE: <element>: <problem>
// where FILE is the file the problem is in (the .gltf, .glb, .obj or .mtl, as
// the caller named it or as the scene references it) and <element> names the
// place inside it: `accessors[3]`, `meshes[0].primitives[1]`,
// `materials[2].normalTexture`, `nodes[4]`, `line 17`, `newmtl brick`. It derives
// from golden::InputError, so the command line prints it as any other bad input.
#include <string>

#include "bm/golden/error.hpp"

namespace bm::scene {

class ImportError : public golden::InputError {
 public:
  ImportError(const std::string& file, const std::string& element, const std::string& problem);

  const std::string& file() const { return file_; }
  const std::string& element() const { return element_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string file_;
  std::string element_;
  std::string problem_;
};

// Text from a library or a file (a parser's message, a name) made fit for the
// one-line message: line breaks and other control characters become spaces,
// runs of them collapse, the ends are trimmed, and at most max_chars remain.
std::string one_line(const std::string& text, std::size_t max_chars = 300);

}  // namespace bm::scene
