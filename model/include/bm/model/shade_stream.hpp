#pragma once
// Every fragment of a host stream through the datapath, untimed, in drawing
// order: a triangle's set-up (L1) when a fragment of another triangle comes,
// then L2, A1, A2 and A3, with the state of the fragment's draw. The untimed render and the RTL
// regression's reference both walk the stream this way; `each(fragment, light, code)` sees every
// fragment after it is shaded, and `c` accumulates the counters.
#include <cstdint>

#include "bm/model/host_stream.hpp"
#include "bm/model/pipeline.hpp"

namespace bm::model {

template <class Each>
void shade_stream(const HostStream& h, const Params& p, DatapathCounters& c, Each&& each) {
  int current = -1;
  TriangleState tri;
  std::size_t draw = 0;
  for (std::size_t k = 0; k < h.fragments.size(); ++k) {
    const HostFragment& f = h.fragments[k];
    while (draw < h.changes.size() && h.changes[draw].first_fragment == k) ++draw;
    if (f.triangle != current) {
      tri = setup_triangle(triangle_words(h, f.triangle), p, h.tables, c);
      current = f.triangle;
    }
    const LightAngles light = light_fragment(tri, f.word, p, h.tables, c);
    const std::int64_t code =
        h.mips != nullptr
            ? shade_fragment(light,
                             filtered_texel_angles(*h.mips, f.word.filter, h.edge, p, h.tables),
                             draw_coefficients(h, draw), p, draw_tables(h, draw), c)
            : shade_fragment(light, h.texture->at(f.word.texel_i, f.word.texel_j),
                             draw_coefficients(h, draw), p, draw_tables(h, draw), c);
    each(f, light, code);
  }
}

}  // namespace bm::model
