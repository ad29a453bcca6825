#include "bm/tlm/source_module.hpp"

#include <tlm_utils/tlm_quantumkeeper.h>

#include "bm/tlm/patterns.hpp"
#include "bm/tlm/stage_module.hpp"

namespace bm::tlm {

namespace {

Cycle next_offer_after(const model::MicroArchParams& m, int pipe, std::size_t k, Cycle previous) {
  // No bubbles (the default) need no hash: pattern_event answers false.
  const Cycle bubble = m.source_bubble_probability > 0.0 &&
                               pattern_event(static_cast<std::uint64_t>(m.seed),
                                             source_stream(pipe), k, m.source_bubble_probability)
                           ? 1
                           : 0;
  return k == 0 ? bubble : previous + m.source_interval + bubble;
}

}  // namespace

std::vector<Cycle> offer_cycles(const model::MicroArchParams& m, int pipe, std::size_t n) {
  std::vector<Cycle> o(n);
  for (std::size_t k = 0; k < n; ++k) o[k] = next_offer_after(m, pipe, k, k == 0 ? 0 : o[k - 1]);
  return o;
}

Cycle SourceModule::next_offer() {
  last_offer_ = next_offer_after(context_.params->microarchitecture, context_.pipe,
                                 static_cast<std::size_t>(next_), last_offer_);
  return last_offer_;
}

SourceModule::SourceModule(sc_core::sc_module_name name, PipeContext& context,
                           FragmentWindow& window, int pipes, std::size_t batch,
                           std::function<void(std::int64_t)> progress, bool threaded,
                           std::function<void()> done)
    : sc_core::sc_module(name),
      out("out"),
      context_(context),
      window_(window),
      pipes_(pipes),
      batch_size_(batch == 0 ? 1 : batch),
      progress_(std::move(progress)),
      done_(std::move(done)),
      state_port_(context.params->microarchitecture.state_buffers) {
  SC_HAS_PROCESS(SourceModule);
  if (threaded) {
    SC_THREAD(run_thread);
  } else {
    SC_METHOD(run);
  }
}

void SourceModule::transport(FragmentToken* tokens, std::size_t count) {
  extension_.tokens = tokens;
  extension_.count = count;
  payload_.set_command(::tlm::TLM_IGNORE_COMMAND);
  payload_.set_data_length(0);
  payload_.set_response_status(::tlm::TLM_INCOMPLETE_RESPONSE);
  payload_.set_extension(&extension_);
  // The tokens carry their cycles; the annotated delay is the initiator's
  // local time, which the quantum keeper brings back to SystemC time.
  sc_core::sc_time delay = sc_core::SC_ZERO_TIME;
  try {
    send(out, payload_, delay, name());
  } catch (...) {
    payload_.clear_extension(&extension_);
    throw;
  }
  payload_.clear_extension(&extension_);
}

void SourceModule::flush() {
  if (batch_count_ == 0) return;
  transport(batch_.data(), batch_count_);
  for (std::size_t k = 0; k < batch_count_; ++k) {
    const FragmentToken& t = batch_[k];
    state_port_.fragment(t.draw, t.stamps.l2, t.stamps.a3);
  }
  batch_count_ = 0;
  window_.passed(context_.pipe, next_index_);
}

void SourceModule::state_changes_before(std::int64_t index) {
  const auto& changes = context_.host->changes;
  if (next_change_ == changes.size() ||
      changes[next_change_].first_fragment > static_cast<std::size_t>(index)) {
    return;
  }
  // The port's timing needs every earlier fragment's L2 and A3 cycles.
  flush();
  while (next_change_ < changes.size() &&
         changes[next_change_].first_fragment <= static_cast<std::size_t>(index)) {
    const auto writes = static_cast<std::int64_t>(changes[next_change_].writes.size());
    not_before_ = state_port_.change(next_change_, writes) + 1;
    ++next_change_;
    held_ = true;
  }
}

void SourceModule::run() {
  // An SC_METHOD, not a thread, where no module downstream waits: it runs
  // until the quantum keeper asks for a synchronization, then returns with
  // next_trigger() at the local time and carries on from there when SystemC
  // time has caught up. No coroutine stacks (cheaper, and AddressSanitizer
  // can follow it).
  sc_core::sc_time sync;
  if (send_until_sync(sync)) next_trigger(sync);
}

void SourceModule::run_thread() {
  sc_core::sc_time sync;
  while (send_until_sync(sync)) sc_core::wait(sync);
  if (done_) done_();
}

bool SourceModule::send_until_sync(sc_core::sc_time& sync) {
  if (!started_) {
    next_index_ = context_.pipe;
    next_fragment_ = window_.fragment(next_index_);
    batch_.resize(batch_size_);
    started_ = true;
  }
  keeper_.reset();
  while (next_fragment_ != nullptr) {
    const std::int64_t index = next_index_;
    const model::HostFragment* fragment = next_fragment_;
    state_changes_before(index);
    // The tokens are reused from batch to batch (a fresh one is hundreds of
    // bytes to clear): the fields the source sets, the stamps and the
    // filtered flag start afresh; the stages set the rest.
    FragmentToken& t = batch_[batch_count_++];
    t.stamps = StageStamps{};
    t.filtered = false;
    t.index = index;
    t.pipe = context_.pipe;
    t.fragment = fragment;
    t.first_of_triangle = t.fragment->triangle != last_triangle_;
    last_triangle_ = t.fragment->triangle;
    t.draw = next_change_;
    const Cycle offered = next_offer();
    const Cycle offer = std::max(offered, not_before_);
    if (held_) {
      state_held_ += offer - offered;
      held_ = false;
    }
    t.stamps.offer = offer;
    t.ready = offer;
    ++next_;
    next_index_ += pipes_;
    next_fragment_ = window_.fragment(next_index_);
    if (progress_ && next_ % 4096 == 0) progress_(next_);
    if (batch_count_ == batch_size_ || next_fragment_ == nullptr) {
      flush();
      // Temporal decoupling: run ahead of SystemC time up to a quantum. (A
      // memory that waited for the other pipes may have let SystemC time
      // pass this pipe's cycles: then there is nothing to run ahead of.)
      const sc_core::sc_time at = context_.clock.at(offer);
      const sc_core::sc_time now = sc_core::sc_time_stamp();
      keeper_.set(at > now ? at - now : sc_core::SC_ZERO_TIME);
      if (keeper_.need_sync() && next_fragment_ != nullptr) {
        sync = keeper_.get_local_time();
        return true;
      }
    }
  }
  window_.passed(context_.pipe, next_index_);
  if (progress_) progress_(next_);
  return false;
}

}  // namespace bm::tlm
