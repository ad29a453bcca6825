#include "bm/tlm/interval_series.hpp"

#include <algorithm>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace bm::tlm {

namespace {

void check_interval(Cycle interval) {
  if (interval < 0 || interval % kBusyGrain != 0) {
    throw std::invalid_argument("interval: " + std::to_string(interval) +
                                " cycles is not a multiple of " + std::to_string(kBusyGrain));
  }
}

constexpr std::array<double IntervalRow::*, 6> kWaits = {
    &IntervalRow::setup, &IntervalRow::a1_input, &IntervalRow::a2_input,
    &IntervalRow::fetch, &IntervalRow::a3_input, &IntervalRow::sink};

}  // namespace

IntervalAccumulator::IntervalAccumulator(const model::Params& p, Cycle interval)
    : interval_(interval), bin_(interval), m_(p.microarchitecture) {
  check_interval(interval);
  if (bin_ == 0) bin_ = kBusyGrain;
}

void IntervalAccumulator::reach(std::size_t bins) {
  if (done_.size() >= bins) return;
  const std::size_t size = std::max(bins, done_.size() + done_.size() / 2);
  done_.resize(size, 0);
  for (Wait& w : waits_) {
    w.partial.resize(size, 0);
    w.spans.resize(size, 0);
  }
}

void IntervalAccumulator::spread(Wait& w, Cycle from, Cycle to) {
  if (to <= from || from < 0) return;
  const auto first = static_cast<std::size_t>(from / bin_);
  const auto last = static_cast<std::size_t>((to - 1) / bin_);
  reach(last + 1);
  if (first == last) {
    w.partial[first] += to - from;
    return;
  }
  w.partial[first] += static_cast<Cycle>(first + 1) * bin_ - from;
  w.partial[last] += to - static_cast<Cycle>(last) * bin_;
  if (last > first + 1) {
    ++w.spans[first + 1];
    --w.spans[last];
  }
}

void IntervalAccumulator::add(const StageStamps& t) {
  if (t.sink < 0) return;
  const auto bin = static_cast<std::size_t>(t.sink / bin_);
  reach(bin + 1);
  ++done_[bin];
  const model::MicroArchParams& m = m_;
  spread(waits_[0], t.offer, t.l2);
  spread(waits_[1], t.l2 + m.l2.latency, t.a1);
  spread(waits_[2], t.a1 + m.a1.latency, t.a2);
  spread(waits_[3], t.a2, t.a2_response);
  spread(waits_[4], t.a2_response, t.a3);
  spread(waits_[5], t.a3 + m.a3.latency, t.sink);
}

IntervalSeries IntervalAccumulator::finish(const SimulationResult& r) const {
  Cycle interval = interval_;
  if (interval == 0) {
    interval =
        std::max<Cycle>(kBusyGrain, (r.cycles / 200 + kBusyGrain - 1) / kBusyGrain * kBusyGrain);
  }
  IntervalSeries s;
  s.interval = interval;
  const Cycle count = (r.cycles + interval - 1) / interval;
  s.rows.resize(static_cast<std::size_t>(count));
  for (Cycle i = 0; i < count; ++i) {
    s.rows[static_cast<std::size_t>(i)].start = i * interval;
    s.rows[static_cast<std::size_t>(i)].end = std::min(r.cycles, (i + 1) * interval);
  }
  // Bins are whole parts of an interval (both multiples of kBusyGrain, the
  // bin the interval or kBusyGrain); sums of whole cycles, exact.
  const auto row_of = [&](std::size_t bin) {
    return static_cast<std::size_t>(static_cast<Cycle>(bin) * bin_ / interval);
  };
  for (std::size_t b = 0; b < done_.size() && row_of(b) < s.rows.size(); ++b) {
    s.rows[row_of(b)].fragments_done += done_[b];
  }
  std::vector<Cycle> sums(s.rows.size());
  for (std::size_t w = 0; w < waits_.size(); ++w) {
    std::fill(sums.begin(), sums.end(), 0);
    Cycle spanning = 0;
    for (std::size_t b = 0; b < done_.size() && row_of(b) < sums.size(); ++b) {
      spanning += waits_[w].spans[b];
      sums[row_of(b)] += waits_[w].partial[b] + spanning * bin_;
    }
    for (std::size_t i = 0; i < sums.size(); ++i) {
      s.rows[i].*kWaits[w] = static_cast<double>(sums[i]);
    }
  }
  for (IntervalRow& row : s.rows) {
    const double cycles = static_cast<double>(row.end - row.start);
    for (double IntervalRow::*f : kWaits) row.*f /= cycles;
    const Cycle busy = r.memory_busy.busy(row.start, row.start + interval);
    row.memory_busy =
        r.memory_channels > 0 ? static_cast<double>(busy) / (cycles * r.memory_channels) : 0.0;
  }
  return s;
}

IntervalSeries interval_series(const SimulationResult& r, const model::Params& p, Cycle interval) {
  IntervalAccumulator series(p, interval);
  for (const StageStamps& t : r.records.stamps) series.add(t);
  return series.finish(r);
}

std::string interval_csv(const IntervalSeries& s) {
  std::ostringstream out;
  out << "start_cycle,end_cycle,fragments_done,fragments_per_cycle,source_backlog,"
         "waiting_a1_input,waiting_a2_input,in_fetch,waiting_a3_input,waiting_sink,"
         "memory_busy_percent\n";
  out << std::setprecision(6);
  for (const IntervalRow& r : s.rows) {
    const double cycles = static_cast<double>(r.end - r.start);
    out << r.start << ',' << r.end << ',' << r.fragments_done << ','
        << static_cast<double>(r.fragments_done) / cycles << ',' << r.setup << ',' << r.a1_input
        << ',' << r.a2_input << ',' << r.fetch << ',' << r.a3_input << ',' << r.sink << ','
        << 100.0 * r.memory_busy << '\n';
  }
  return out.str();
}

}  // namespace bm::tlm
