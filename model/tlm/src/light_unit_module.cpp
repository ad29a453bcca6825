#include "bm/tlm/light_unit_module.hpp"

#include <algorithm>

namespace bm::tlm {

LightUnitModule::LightUnitModule(sc_core::sc_module_name name, PipeContext& context)
    : StageModule(name, context),
      l1_(context.params->microarchitecture.l1, context.credits),
      l2_(context.params->microarchitecture.l2, context.credits, context.batch) {}

void LightUnitModule::process_batch(FragmentToken* tokens, std::size_t count) {
  for (std::size_t k = 0; k < count; ++k) LightUnitModule::process(tokens[k]);
}

void LightUnitModule::process(FragmentToken& t) {
  const model::Params& p = *context_.params;
  if (t.first_of_triangle) {
    // The previous triangle's set-up leaves the L1 FIFO with its last fragment.
    if (any_triangle_) l1_.popped(last_l2_accept_);
    const Cycle a = l1_.accept(t.stamps.offer);
    l1_.arrived(l1_.done(a));
    t.stamps.l1 = a;
    setup_ = model::setup_triangle(model::triangle_words(*context_.host, t.fragment->triangle), p,
                                   context_.host->tables, context_.counters);
    setup_done_ = l1_.done(a);
    any_triangle_ = true;
  }
  const Cycle in = std::max(t.stamps.offer, setup_done_);
  setup_stall_ += in - t.stamps.offer;
  const Cycle a = l2_.accept(in);
  l2_.arrived(l2_.done(a));
  t.stamps.l2 = a;
  last_l2_accept_ = a;
  model::l2_fragment(setup_, t.fragment->word, p, context_.host->tables, context_.counters,
                     t.vectors);
  t.ready = l2_.done(a);
}

void LightUnitModule::returned_batch(const FragmentToken* tokens, std::size_t count) {
  for (std::size_t k = 0; k < count; ++k) l2_.popped(tokens[k].stamps.a1);
}

void LightUnitModule::returned(const FragmentToken& t) { l2_.popped(t.stamps.a1); }

}  // namespace bm::tlm
