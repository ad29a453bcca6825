#pragma once
// The fragments the pipes are working on: the simulator's sources take
// them from here by frame index (pipe p the indices p, p + P, p + 2P, ...),
// and the window takes chunks from the feed (fragment_feed.hpp) in frame
// order as the sources reach them, holding only those some pipe has not
// finished. A chunk every pipe is done with leaves the window, and its
// written fragments' codes go into the frame, in frame order, so that the
// last drawn at a pixel is the one the image shows, as if the whole frame
// were written after the run.
#include <cstdint>
#include <deque>
#include <exception>
#include <vector>

#include "bm/golden/grid.hpp"
#include "bm/model/fragment_feed.hpp"
#include "bm/model/metrics.hpp"

namespace bm::tlm {

class FragmentWindow {
 public:
  FragmentWindow(model::FragmentFeed& feed, int pipes, int width, int height);

  // Fragment `index` (taking chunks from the feed up to it), valid until
  // every pipe has passed it; nullptr beyond the last fragment. What the
  // feed throws ends the stream here (the pipes finish) and is kept for
  // rethrow_error after the run: thrown through SystemC's kernel it would
  // come back as a report of its own.
  const model::HostFragment* fragment(std::int64_t index);
  void rethrow_error() const;
  // The output code of a fragment in the window.
  void set_code(std::int64_t index, std::int64_t code);
  // Pipe `pipe` is done with each of its fragments before `index`.
  void passed(int pipe, std::int64_t index);
  // Every pipe is done: the remaining chunks leave.
  void finish();

  model::CodeImage& codes() { return codes_; }
  golden::Grid<std::uint8_t>& covered() { return covered_; }
  // The most fragments the window held at once.
  std::size_t peak_fragments() const { return peak_; }

 private:
  struct Chunk {
    std::int64_t first = 0;
    model::FragmentChunk fragments;
    std::vector<std::uint16_t> codes;
    std::int64_t end() const { return first + static_cast<std::int64_t>(fragments.count); }
  };
  // The chunk holding fragment `index`, nullptr if none: the last one found
  // inline (every fragment asks twice), else the search.
  Chunk* find(std::int64_t index) {
    if (last_found_ < chunks_.size()) {
      Chunk& c = chunks_[last_found_];
      if (index >= c.first && index < c.end()) return &c;
    }
    return search(index);
  }
  Chunk* search(std::int64_t index);
  void release_front();

  model::FragmentFeed& feed_;
  std::deque<Chunk> chunks_;
  std::int64_t taken_ = 0;  // fragments taken from the feed
  bool exhausted_ = false;
  std::exception_ptr error_;
  std::size_t held_ = 0;
  std::size_t peak_ = 0;
  std::size_t last_found_ = 0;
  std::vector<std::int64_t> passed_;  // per pipe
  model::CodeImage codes_;
  golden::Grid<std::uint8_t> covered_;
};

}  // namespace bm::tlm
