#include "bm/tlm/fragment_window.hpp"

#include <algorithm>
#include <limits>

namespace bm::tlm {

FragmentWindow::FragmentWindow(model::FragmentFeed& feed, int pipes, int width, int height)
    : feed_(feed),
      passed_(static_cast<std::size_t>(pipes), 0),
      codes_(width, height, 0),
      covered_(width, height, 0) {}

FragmentWindow::Chunk* FragmentWindow::search(std::int64_t index) {
  if (index < 0 || chunks_.empty() || index < chunks_.front().first) return nullptr;
  for (std::size_t k = 0; k < chunks_.size(); ++k) {
    Chunk& c = chunks_[k];
    if (index >= c.first && index < c.end()) {
      last_found_ = k;
      return &c;
    }
  }
  return nullptr;
}

const model::HostFragment* FragmentWindow::fragment(std::int64_t index) {
  while (index >= taken_ && !exhausted_) {
    Chunk c;
    bool more = false;
    try {
      more = feed_.next(c.fragments);
    } catch (...) {
      error_ = std::current_exception();
    }
    if (!more) {
      exhausted_ = true;
      break;
    }
    c.first = taken_;
    c.codes.assign(c.fragments.count, 0);
    taken_ = c.end();
    held_ += c.fragments.count;
    peak_ = std::max(peak_, held_);
    chunks_.push_back(std::move(c));
  }
  Chunk* c = find(index);
  return c != nullptr ? c->fragments.fragments + (index - c->first) : nullptr;
}

void FragmentWindow::rethrow_error() const {
  if (error_) std::rethrow_exception(error_);
}

void FragmentWindow::set_code(std::int64_t index, std::int64_t code) {
  Chunk* c = find(index);
  if (c != nullptr) c->codes[static_cast<std::size_t>(index - c->first)] = static_cast<std::uint16_t>(code);
}

void FragmentWindow::release_front() {
  const Chunk& c = chunks_.front();
  for (std::size_t k = 0; k < c.fragments.count; ++k) {
    const model::HostFragment& f = c.fragments.fragments[k];
    if (!f.writes) continue;  // rejected by the late depth test
    codes_.at(f.x, f.y) = c.codes[k];
    covered_.at(f.x, f.y) = 1;
  }
  held_ -= c.fragments.count;
  chunks_.pop_front();
  last_found_ = 0;
}

void FragmentWindow::passed(int pipe, std::int64_t index) {
  passed_[static_cast<std::size_t>(pipe)] = index;
  while (!chunks_.empty() && index >= chunks_.front().end()) {
    const std::int64_t all = *std::min_element(passed_.begin(), passed_.end());
    if (all < chunks_.front().end()) return;
    release_front();
  }
}

void FragmentWindow::finish() {
  std::fill(passed_.begin(), passed_.end(), std::numeric_limits<std::int64_t>::max());
  while (!chunks_.empty()) release_front();
}

}  // namespace bm::tlm
