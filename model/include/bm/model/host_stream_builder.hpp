#pragma once
// The host stream of one frame (host_stream.hpp) made in stream order, a
// piece at a time: the frame's header (everything the pipes read but the
// fragments) first, then, as the rasterizer draws, each fragment with what
// must come before it (a back-facing triangle's vertex words, a later draw's
// state change). build_host_stream collects the pieces into one HostStream;
// StreamedHost (streamed_host.hpp) hands them to the simulator in chunks, so
// that a frame's fragments never need to be held at once.
#include <cstdint>
#include <vector>

#include "bm/golden/fragment_stream.hpp"
#include "bm/model/host_stream.hpp"

namespace bm::model {

// Receives the pieces, in stream order.
class HostStreamOutput {
 public:
  virtual ~HostStreamOutput() = default;
  // With wants_count, the number of fragments to come, once, before the
  // first of them (without the early depth test it costs a pass of the
  // rasterizer).
  virtual bool wants_count() const { return false; }
  virtual void counted(std::int64_t /*fragments*/) {}
  // A vertex word appended to HostStream::vertices.
  virtual void vertex(const VertexWord& word) = 0;
  // Triangle `triangle` takes these vertices (its back side's copies), before
  // its first fragment.
  virtual void triangle(int triangle, const HostTriangle& vertices) = 0;
  // A state change; every fragment before change.first_fragment came first.
  virtual void change(HostStateChange change) = 0;
  virtual void fragment(const HostFragment& fragment) = 0;
  // The end of the frame, with its raster and depth-test counts.
  virtual void finished(const golden::RasterStats& stats) = 0;
};

class HostStreamBuilder {
 public:
  // Checks everything that can be checked before drawing (the parameters,
  // every draw's material, the filtering sampler's mip chain, the camera)
  // and makes the header. The scene, the texture and the mip chain must
  // outlive the builder (and the texture and chain the streams).
  HostStreamBuilder(const golden::Scene& scene, const AngularTexture& texture, golden::Edge edge,
                    const golden::RenderSettings& settings, const Params& p,
                    const VectorMipChain* mips);

  // The stream before its first piece: no fragments, no changes, every
  // triangle with its mesh vertices.
  const HostStream& header() const { return header_; }

  // Rasterizes the frame into `out`. Throws what the rasterizer throws.
  void run(HostStreamOutput& out) const;

 private:
  const golden::Scene& scene_;
  golden::RenderSettings settings_;
  const Params& params_;
  std::vector<golden::VertexInput> inputs_;
  std::vector<PipeState> part_states_;  // parts 1, 2, ...: their draw's state
  HostStream header_;
};

// The change ahead of fragment `first_fragment` to `state`: its writes
// (state_writes) and what they leave, from the header's first draw.
HostStateChange state_change(const HostStream& header, std::size_t first_fragment,
                             const PipeState& state, const Params& p);

}  // namespace bm::model
