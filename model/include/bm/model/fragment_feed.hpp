#pragma once
// Where a consumer of the host stream (the TLM simulator) takes the frame's
// fragments from: in frame order, a chunk at a time, so that it need hold
// only the fragments it has not finished with. The stream's other parts
// (host()) grow as the chunks that bring them are taken: a chunk's vertex
// words, triangle vertices and state changes are in host() once next() has
// returned it. A complete HostStream is read through HostStreamFeed;
// StreamedHost (streamed_host.hpp) rasterizes while it is read.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "bm/model/host_stream.hpp"

namespace bm::model {

struct FragmentChunk {
  const HostFragment* fragments = nullptr;  // valid while the chunk lives
  std::size_t count = 0;
  std::vector<HostFragment> storage;  // the fragments, where the feed keeps no copy
};

class FragmentFeed {
 public:
  virtual ~FragmentFeed() = default;
  // The stream but its fragments (ignore host().fragments), as far as taken.
  virtual const HostStream& host() const = 0;
  // The frame's fragment count; may wait until the rasterizer knows it.
  virtual std::int64_t fragments() = 0;
  // The next chunk (at least one fragment); false after the last.
  virtual bool next(FragmentChunk& chunk) = 0;
};

// A view of a complete stream, which must outlive it: chunks point into its
// fragments.
class HostStreamFeed : public FragmentFeed {
 public:
  explicit HostStreamFeed(const HostStream& host, std::size_t chunk = 4096)
      : host_(host), chunk_(chunk == 0 ? 1 : chunk) {}
  const HostStream& host() const override { return host_; }
  std::int64_t fragments() override { return static_cast<std::int64_t>(host_.fragments.size()); }
  bool next(FragmentChunk& chunk) override;

 private:
  const HostStream& host_;
  std::size_t chunk_;
  std::size_t next_ = 0;
};

}  // namespace bm::model
