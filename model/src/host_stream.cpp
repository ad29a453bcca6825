#include "bm/model/host_stream.hpp"

#include "bm/model/host_stream_builder.hpp"

namespace bm::model {

std::array<VertexWord, 3> triangle_words(const HostStream& h, int triangle) {
  const auto& v = h.triangles[static_cast<std::size_t>(triangle)].vertices;
  return {h.vertices[static_cast<std::size_t>(v[0])], h.vertices[static_cast<std::size_t>(v[1])],
          h.vertices[static_cast<std::size_t>(v[2])]};
}

PipeState initial_state(const HostStream& h) { return {h.coefficients, h.tables.spec}; }

void add_state_change(HostStream& h, std::size_t first_fragment, const PipeState& state,
                      const Params& p) {
  if (!h.changes.empty() && first_fragment < h.changes.back().first_fragment) {
    throw ParamError("state change at fragment " + std::to_string(first_fragment) +
                     ": before the previous change, at fragment " +
                     std::to_string(h.changes.back().first_fragment));
  }
  if (first_fragment > h.fragments.size()) {
    throw ParamError("state change at fragment " + std::to_string(first_fragment) +
                     ": the stream has " + std::to_string(h.fragments.size()) + " fragments");
  }
  if (first_fragment > 0 && first_fragment < h.fragments.size() &&
      h.fragments[first_fragment].triangle == h.fragments[first_fragment - 1].triangle) {
    throw ParamError("state change at fragment " + std::to_string(first_fragment) +
                     ": in the middle of triangle " +
                     std::to_string(h.fragments[first_fragment].triangle));
  }
  h.changes.push_back(state_change(h, first_fragment, state, p));
}

namespace {

// Collects the pieces into one stream.
class WholeStream : public HostStreamOutput {
 public:
  explicit WholeStream(HostStream& h) : h_(h) {}
  void vertex(const VertexWord& word) override { h_.vertices.push_back(word); }
  void triangle(int t, const HostTriangle& v) override {
    h_.triangles[static_cast<std::size_t>(t)] = v;
  }
  void change(HostStateChange c) override { h_.changes.push_back(std::move(c)); }
  void fragment(const HostFragment& f) override { h_.fragments.push_back(f); }
  void finished(const golden::RasterStats& stats) override { h_.raster = stats; }

 private:
  HostStream& h_;
};

}  // namespace

HostStream build_host_stream(const golden::Scene& scene, const AngularTexture& texture,
                             golden::Edge edge, const golden::RenderSettings& s, const Params& p,
                             const VectorMipChain* mips) {
  const HostStreamBuilder builder(scene, texture, edge, s, p, mips);
  HostStream h = builder.header();
  // At most about one visible fragment per pixel for closed meshes.
  h.fragments.reserve(static_cast<std::size_t>(s.width) * static_cast<std::size_t>(s.height));
  WholeStream out(h);
  builder.run(out);
  return h;
}

}  // namespace bm::model
