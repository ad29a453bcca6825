#pragma once
// The host stream of one frame as a feed (fragment_feed.hpp) that a thread
// of its own rasterizes while the consumer reads it: the rasterizer works a
// few chunks ahead into a bounded queue, so the frame's fragments are never
// held at once and the raster overlaps the consumer on a second core. The
// stream is the one build_host_stream makes, piece for piece, in the same
// order, whatever the threads' timing. What the rasterizer throws is thrown
// by the consumer's next call (fragments() or next()).
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <exception>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

#include "bm/model/fragment_feed.hpp"
#include "bm/model/host_stream_builder.hpp"

namespace bm::model {

class StreamedHost : public FragmentFeed {
 public:
  // What build_host_stream takes; the scene, texture and mip chain must
  // outlive the feed. Throws, as build_host_stream does, for what can be
  // checked before drawing; starts the rasterizer.
  StreamedHost(const golden::Scene& scene, const AngularTexture& texture, golden::Edge edge,
               const golden::RenderSettings& settings, const Params& p,
               const VectorMipChain* mips = nullptr, std::size_t chunk_fragments = 4096,
               std::size_t queued_chunks = 8);
  // Stops the rasterizer if it has not finished.
  ~StreamedHost() override;
  StreamedHost(const StreamedHost&) = delete;
  StreamedHost& operator=(const StreamedHost&) = delete;

  const HostStream& host() const override { return host_; }
  std::int64_t fragments() override;
  bool next(FragmentChunk& chunk) override;

  // Once next() has returned false: the rasterizer's counts (host().raster
  // holds them too), and the seconds its thread worked, not counting the
  // waits for room in the queue.
  double raster_seconds() const { return raster_seconds_; }

 private:
  // A chunk and what comes before or among its fragments.
  struct Piece {
    std::vector<VertexWord> vertices;
    std::vector<std::pair<int, HostTriangle>> triangles;
    std::vector<HostStateChange> changes;
    std::vector<HostFragment> fragments;
  };
  class Producer;

  void produce();
  // Hands a piece to the queue, waiting for room; false once cancelled.
  bool push(Piece piece);
  void apply(Piece& piece);

  HostStreamBuilder builder_;
  HostStream host_;
  std::size_t chunk_fragments_;
  std::size_t queued_chunks_;

  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Piece> queue_;
  bool counted_ = false;
  std::int64_t count_ = 0;
  bool done_ = false;  // the producer queued its last piece or failed
  bool cancelled_ = false;
  std::exception_ptr error_;
  golden::RasterStats stats_;
  double waited_seconds_ = 0.0;
  double raster_seconds_ = 0.0;
  std::thread thread_;
};

}  // namespace bm::model
