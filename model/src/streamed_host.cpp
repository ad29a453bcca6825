#include "bm/model/streamed_host.hpp"

#include <chrono>

namespace bm::model {

namespace {

// Unwinds the rasterizer when the consumer is gone.
struct Cancelled {};

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace

// Gathers the builder's pieces into chunks for the queue.
class StreamedHost::Producer : public HostStreamOutput {
 public:
  explicit Producer(StreamedHost& feed) : feed_(feed) {}
  bool wants_count() const override { return true; }
  void counted(std::int64_t fragments) override {
    {
      const std::lock_guard<std::mutex> lock(feed_.mutex_);
      feed_.counted_ = true;
      feed_.count_ = fragments;
    }
    feed_.changed_.notify_all();
  }
  void vertex(const VertexWord& word) override { piece_.vertices.push_back(word); }
  void triangle(int t, const HostTriangle& v) override { piece_.triangles.emplace_back(t, v); }
  void change(HostStateChange c) override { piece_.changes.push_back(std::move(c)); }
  void fragment(const HostFragment& f) override {
    if (piece_.fragments.empty()) piece_.fragments.reserve(feed_.chunk_fragments_);
    piece_.fragments.push_back(f);
    if (piece_.fragments.size() == feed_.chunk_fragments_) flush();
  }
  void finished(const golden::RasterStats& stats) override {
    flush();
    const std::lock_guard<std::mutex> lock(feed_.mutex_);
    feed_.stats_ = stats;
  }

 private:
  void flush() {
    if (!feed_.push(std::move(piece_))) throw Cancelled{};
    piece_ = Piece{};
  }

  StreamedHost& feed_;
  Piece piece_;
};

StreamedHost::StreamedHost(const golden::Scene& scene, const AngularTexture& texture,
                           golden::Edge edge, const golden::RenderSettings& settings,
                           const Params& p, const VectorMipChain* mips,
                           std::size_t chunk_fragments, std::size_t queued_chunks)
    : builder_(scene, texture, edge, settings, p, mips),
      host_(builder_.header()),
      chunk_fragments_(chunk_fragments == 0 ? 1 : chunk_fragments),
      queued_chunks_(queued_chunks == 0 ? 1 : queued_chunks) {
  // A back-facing triangle's vertices take a copy each at most once, and
  // there is a change per later draw: no reallocation while modules hold
  // references into these (the stages read them between chunks).
  host_.vertices.reserve(2 * host_.vertices.size());
  host_.changes.reserve(scene.parts.size());
  thread_ = std::thread([this] { produce(); });
}

StreamedHost::~StreamedHost() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    cancelled_ = true;
  }
  changed_.notify_all();
  thread_.join();
}

void StreamedHost::produce() {
  const auto start = std::chrono::steady_clock::now();
  double waited = 0.0;
  Producer out(*this);
  std::exception_ptr error;
  try {
    builder_.run(out);
  } catch (const Cancelled&) {
  } catch (...) {
    error = std::current_exception();
  }
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    waited = waited_seconds_;
    raster_seconds_ = seconds_since(start) - waited;
    error_ = error;
    done_ = true;
  }
  changed_.notify_all();
}

bool StreamedHost::push(Piece piece) {
  std::unique_lock<std::mutex> lock(mutex_);
  const auto start = std::chrono::steady_clock::now();
  changed_.wait(lock, [&] { return cancelled_ || queue_.size() < queued_chunks_; });
  waited_seconds_ += seconds_since(start);
  if (cancelled_) return false;
  queue_.push_back(std::move(piece));
  lock.unlock();
  changed_.notify_all();
  return true;
}

std::int64_t StreamedHost::fragments() {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return counted_ || done_; });
  if (counted_) return count_;
  if (error_) std::rethrow_exception(error_);
  return 0;
}

void StreamedHost::apply(Piece& piece) {
  for (const VertexWord& v : piece.vertices) host_.vertices.push_back(v);
  for (const auto& [t, v] : piece.triangles) host_.triangles[static_cast<std::size_t>(t)] = v;
  for (HostStateChange& c : piece.changes) host_.changes.push_back(std::move(c));
}

bool StreamedHost::next(FragmentChunk& chunk) {
  for (;;) {
    Piece piece;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      changed_.wait(lock, [&] { return !queue_.empty() || done_; });
      if (queue_.empty()) {
        if (error_) std::rethrow_exception(error_);
        host_.raster = stats_;
        return false;
      }
      piece = std::move(queue_.front());
      queue_.pop_front();
    }
    changed_.notify_all();
    apply(piece);
    if (piece.fragments.empty()) continue;  // the changes after the last fragment
    chunk.storage = std::move(piece.fragments);
    chunk.fragments = chunk.storage.data();
    chunk.count = chunk.storage.size();
    return true;
  }
}

}  // namespace bm::model
