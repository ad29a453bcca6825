#include "bm/tlm/interval_series.hpp"

#include <algorithm>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace bm::tlm {

namespace {

// Adds the cycles [from, to) to the intervals they cover.
void spread(std::vector<IntervalRow>& rows, Cycle n, Cycle from, Cycle to,
            double IntervalRow::*field) {
  if (to <= from || from < 0) return;
  for (Cycle i = from / n; i <= (to - 1) / n && i < static_cast<Cycle>(rows.size()); ++i) {
    const Cycle lo = std::max(from, i * n);
    const Cycle hi = std::min(to, (i + 1) * n);
    rows[static_cast<std::size_t>(i)].*field += static_cast<double>(hi - lo);
  }
}

}  // namespace

IntervalSeries interval_series(const SimulationResult& r, const model::Params& p, Cycle interval) {
  if (interval < 0 || interval % kBusyGrain != 0) {
    throw std::invalid_argument("interval: " + std::to_string(interval) +
                                " cycles is not a multiple of " + std::to_string(kBusyGrain));
  }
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
  const model::MicroArchParams& m = p.microarchitecture;
  for (const StageStamps& t : r.records.stamps) {
    if (t.sink < 0) continue;
    ++s.rows[static_cast<std::size_t>(t.sink / interval)].fragments_done;
    spread(s.rows, interval, t.offer, t.l2, &IntervalRow::setup);
    spread(s.rows, interval, t.l2 + m.l2.latency, t.a1, &IntervalRow::a1_input);
    spread(s.rows, interval, t.a1 + m.a1.latency, t.a2, &IntervalRow::a2_input);
    spread(s.rows, interval, t.a2, t.a2_response, &IntervalRow::fetch);
    spread(s.rows, interval, t.a2_response, t.a3, &IntervalRow::a3_input);
    spread(s.rows, interval, t.a3 + m.a3.latency, t.sink, &IntervalRow::sink);
  }
  for (IntervalRow& row : s.rows) {
    const double cycles = static_cast<double>(row.end - row.start);
    for (double IntervalRow::*f :
         {&IntervalRow::setup, &IntervalRow::a1_input, &IntervalRow::a2_input, &IntervalRow::fetch,
          &IntervalRow::a3_input, &IntervalRow::sink}) {
      row.*f /= cycles;
    }
    const Cycle busy = r.memory_busy.busy(row.start, row.start + interval);
    row.memory_busy =
        r.memory_channels > 0 ? static_cast<double>(busy) / (cycles * r.memory_channels) : 0.0;
  }
  return s;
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
