#include "bm/tlm/cycle_accounting.hpp"

#include <algorithm>
#include <sstream>

namespace bm::tlm {

namespace {

constexpr double kNegligibleShare = 0.01;

// One stage's items in one pipe, in order.
struct Item {
  Cycle offer;  // L2: the fragment's offer (before it, the source has not sent it)
  Cycle in;     // available to the stage
  Cycle accept;
  Cycle next_allowed;  // the interval allows the next item from here
  Cycle held_from;     // A3: the fragment entered A2 (memory) from here
};

// Item `it`, the next of its stage, into the running counts.
void account(const Item& it, CycleUse unavailable_late, CycleAccountant::Running& run) {
  auto& c = run.cycles;
  const auto add = [&](CycleUse u, Cycle from, Cycle to) {
    if (to > from) c[static_cast<std::size_t>(u)] += to - from;
  };
  const Cycle after = run.after;
  // Cycles [after, accept) wait for this item: not there, then there.
  const Cycle there = std::clamp(it.in, after, it.accept);
  if (unavailable_late == CycleUse::kStarved) {
    add(CycleUse::kStarved, after, there);
  } else {
    // Before `late`, nothing to take; from it, the item is held upstream
    // for a reason this stage names (L2: the set-up, A3: memory).
    const Cycle late =
        std::clamp(unavailable_late == CycleUse::kSetup ? it.offer : it.held_from, after, there);
    add(CycleUse::kStarved, after, late);
    add(unavailable_late, late, there);
  }
  const Cycle ii_end = std::clamp(run.allowed, there, it.accept);
  add(CycleUse::kIi, there, ii_end);
  add(CycleUse::kBlocked, ii_end, it.accept);
  add(CycleUse::kBusy, it.accept, it.accept + 1);
  run.after = it.accept + 1;
  run.allowed = it.next_allowed;
}

constexpr std::array<CycleUse, 6> kUnavailableLate = {CycleUse::kStarved, CycleUse::kSetup,
                                                      CycleUse::kStarved, CycleUse::kStarved,
                                                      CycleUse::kMemory,  CycleUse::kStarved};

}  // namespace

double StageAccounting::share(CycleUse u) const {
  return total > 0
             ? static_cast<double>(cycles[static_cast<std::size_t>(u)]) / static_cast<double>(total)
             : 0.0;
}

std::string to_string(CycleUse u) {
  switch (u) {
    case CycleUse::kBusy:
      return "busy";
    case CycleUse::kIi:
      return "ii";
    case CycleUse::kBlocked:
      return "blocked";
    case CycleUse::kSetup:
      return "setup";
    case CycleUse::kMemory:
      return "memory";
    case CycleUse::kStarved:
      return "starved";
  }
  return "busy";
}

CycleAccountant::CycleAccountant(const model::Params& p)
    : m_(p.microarchitecture), pipes_(static_cast<std::size_t>(p.microarchitecture.pipes)) {}

void CycleAccountant::add(int pipe, const StageStamps& s) {
  const model::MicroArchParams& m = m_;
  PipeAccount& a = pipes_[static_cast<std::size_t>(pipe)];
  auto& st = a.stages;
  if (s.l1 >= 0) {  // the first fragment of a triangle in this pipe
    account({s.offer, s.offer, s.l1, s.l1 + m.l1.ii, 0}, kUnavailableLate[0], st[0]);
    a.setup_done = s.l1 + m.l1.latency;
  }
  account({s.offer, std::max(s.offer, a.setup_done), s.l2, s.l2 + m.l2.ii, 0},
          kUnavailableLate[1], st[1]);
  account({0, s.l2 + m.l2.latency, s.a1, s.a1 + m.a1.ii, 0}, kUnavailableLate[2], st[2]);
  account({0, s.a1 + m.a1.latency, s.a2, std::max(s.a2, s.a2_last_request) + 1, 0},
          kUnavailableLate[3], st[3]);
  // From A2's last request to its response the fragment waits for memory;
  // before it, A2 was still issuing (A2's ii, A3 starved).
  account({0, s.a2_response, s.a3, s.a3 + m.a3.ii, s.a2_last_request}, kUnavailableLate[4],
          st[4]);
  account({0, s.a3 + m.a3.latency, s.sink, s.sink + 1, 0}, kUnavailableLate[5], st[5]);
}

CycleAccounting cycle_accounting(const SimulationResult& r, const model::Params& p) {
  CycleAccountant accountant(p);
  const auto pipes = static_cast<std::size_t>(p.microarchitecture.pipes);
  const std::vector<StageStamps>& st = r.records.stamps;
  for (std::size_t k = 0; k < st.size(); ++k) accountant.add(static_cast<int>(k % pipes), st[k]);
  return accountant.finish(r.cycles);
}

CycleAccounting CycleAccountant::finish(Cycle frame) const {
  CycleAccounting out;
  for (const char* name : {"l1", "l2", "a1", "a2", "a3", "sink"})
    out.stages.push_back({name, {}, 0});
  for (const PipeAccount& a : pipes_) {
    for (std::size_t s = 0; s < a.stages.size(); ++s) {
      const Running& run = a.stages[s];
      StageAccounting& to = out.stages[s];
      for (std::size_t u = 0; u < run.cycles.size(); ++u) to.cycles[u] += run.cycles[u];
      // After the last item, nothing to take.
      if (frame > run.after) {
        to.cycles[static_cast<std::size_t>(CycleUse::kStarved)] += frame - run.after;
      }
      to.total += frame;
    }
  }
  // The limit: the largest share of a cause that is not a symptom. From A1
  // on, a wait explains lost cycles only as far as the stage before had work
  // to give (was not starved): A3 waiting for texels while A2 starves is the
  // memory's latency in a pipe with nothing else to do, not its limit.
  Bottleneck& b = out.bottleneck;
  for (std::size_t k = 0; k < out.stages.size(); ++k) {
    const StageAccounting& s = out.stages[k];
    const double had_work = k >= 2 ? 1.0 - out.stages[k - 1].share(CycleUse::kStarved) : 1.0;
    for (CycleUse u : {CycleUse::kIi, CycleUse::kSetup, CycleUse::kMemory, CycleUse::kBlocked}) {
      if (u == CycleUse::kBlocked && s.stage != "sink") continue;
      const double explained = std::min(s.share(u), had_work);
      if (explained > b.share) {
        b.stage = s.stage;
        b.use = u;
        b.share = explained;
      }
    }
  }
  std::ostringstream e;
  e.setf(std::ios::fixed);
  e.precision(1);
  const double pct = 100.0 * b.share;
  if (b.share < kNegligibleShare) {
    // Nothing loses cycles: the frame goes at the source's rate.
    b.stage = "sink";
    b.use = CycleUse::kBusy;
    b.share = out.stages.back().share(CycleUse::kBusy);
    e << "no stage loses more than " << 100.0 * kNegligibleShare
      << "% of the cycles; the sink takes a fragment on " << 100.0 * b.share
      << "% of them (the source's rate)";
  } else if (b.stage == "sink" && b.use == CycleUse::kBlocked) {
    e << "the sink held fragments on " << pct << "% of the cycles (its ready pattern)";
  } else {
    switch (b.use) {
      case CycleUse::kMemory:
        e << b.stage << " waited for texels (A2's fetch) on " << pct
          << "% of the cycles: memory latency or bandwidth";
        break;
      case CycleUse::kSetup:
        e << b.stage << " waited for triangle set-ups (L1) on " << pct << "% of the cycles";
        break;
      case CycleUse::kIi:
        e << b.stage << " was held by its initiation interval on " << pct << "% of the cycles"
          << (b.stage == "a2" ? " (issuing each footprint's requests, one a cycle)" : "");
        break;
      default:
        e << b.stage << " was held on " << pct << "% of the cycles";
    }
  }
  b.explanation = e.str();
  return out;
}

}  // namespace bm::tlm
