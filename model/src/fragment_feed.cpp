#include "bm/model/fragment_feed.hpp"

#include <algorithm>

namespace bm::model {

bool HostStreamFeed::next(FragmentChunk& chunk) {
  if (next_ >= host_.fragments.size()) return false;
  chunk.storage.clear();
  chunk.fragments = host_.fragments.data() + next_;
  chunk.count = std::min(chunk_, host_.fragments.size() - next_);
  next_ += chunk.count;
  return true;
}

}  // namespace bm::model
