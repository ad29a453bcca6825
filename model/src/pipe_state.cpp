#include "bm/model/pipe_state.hpp"

#include <algorithm>
#include <cstdio>

namespace bm::model {

namespace {

std::string hex(std::uint64_t v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "0x%llx", static_cast<unsigned long long>(v));
  return buf;
}

int coef_bits(const Params& p) { return p.host.coef_frac_bits + 1; }
std::uint32_t spec_entries(const Params& p) { return (1u << p.angular_unit.spec_addr_bits) + 1; }

std::uint64_t mask(int bits) { return bits >= 64 ? ~0ull : (1ull << bits) - 1; }

void require_fits(const char* reg, std::uint64_t value, int bits) {
  if ((value & ~mask(bits)) != 0) {
    throw ParamError(std::string(reg) + ": " + hex(value) + " is wider than its " +
                     std::to_string(bits) + " bits");
  }
}

}  // namespace

std::vector<StateWrite> state_writes(const PipeState& state, const Params& p) {
  const int es = p.angular_unit.spec_entry_bits;
  const int rate = p.microarchitecture.table_write_rate;
  std::vector<StateWrite> w;
  w.push_back({kRegAmbient, static_cast<std::uint64_t>(state.coefficients.ambient)});
  w.push_back({kRegSpecular, static_cast<std::uint64_t>(state.coefficients.specular)});
  for (std::size_t k = 0; k < state.spec.size(); k += static_cast<std::size_t>(rate)) {
    std::uint64_t data = 0;
    for (int j = 0; j < rate && k + static_cast<std::size_t>(j) < state.spec.size(); ++j) {
      data |= static_cast<std::uint64_t>(state.spec[k + static_cast<std::size_t>(j)]) << (j * es);
    }
    w.push_back({kSpecTableBase + static_cast<std::uint32_t>(k), data});
  }
  w.push_back({kRegCommit, 0});
  return w;
}

bool apply_state_write(PipeState& state, const StateWrite& w, const Params& p) {
  const int es = p.angular_unit.spec_entry_bits;
  const int rate = p.microarchitecture.table_write_rate;
  if (w.addr == kRegAmbient) {
    require_fits("AMBIENT", w.data, coef_bits(p));
    state.coefficients.ambient = static_cast<std::int64_t>(w.data);
    return false;
  }
  if (w.addr == kRegSpecular) {
    require_fits("SPECULAR", w.data, coef_bits(p));
    state.coefficients.specular = static_cast<std::int64_t>(w.data);
    return false;
  }
  if (w.addr == kRegCommit) return true;
  if (w.addr >= kSpecTableBase && w.addr < kSpecTableBase + (1u << (kConfigAddrBits - 1))) {
    const std::uint32_t k = w.addr - kSpecTableBase;
    const std::uint32_t n = spec_entries(p);
    if (k >= n) {
      throw ParamError("SPEC_TABLE[" + std::to_string(k) + "]: index outside [0, " +
                       std::to_string(n - 1) + "]");
    }
    // The beat holds min(rate, n - k) entries; bits above them must be zero.
    const int entries =
        static_cast<int>(std::min<std::uint32_t>(static_cast<std::uint32_t>(rate), n - k));
    require_fits(("SPEC_TABLE[" + std::to_string(k) + "]").c_str(), w.data, entries * es);
    state.spec.resize(n, 0);
    for (int j = 0; j < entries; ++j) {
      state.spec[k + static_cast<std::uint32_t>(j)] =
          static_cast<std::int64_t>((w.data >> (j * es)) & mask(es));
    }
    return false;
  }
  throw ParamError("configuration address " + hex(w.addr) + ": no register is mapped there");
}

PipeState applied(PipeState state, const std::vector<StateWrite>& writes, const Params& p) {
  bool committed = false;
  for (const StateWrite& w : writes) {
    if (committed) throw ParamError("COMMIT: writes follow the draw's COMMIT");
    committed = apply_state_write(state, w, p);
  }
  if (!committed) throw ParamError("COMMIT: the draw's state writes do not end with COMMIT");
  return state;
}

std::vector<RegisterInfo> register_map(const Params& p) {
  const int q = p.host.coef_frac_bits;
  const int es = p.angular_unit.spec_entry_bits;
  const int rate = p.microarchitecture.table_write_rate;
  const std::string beat =
      rate == 1 ? std::string("one entry per write")
                : std::to_string(rate) +
                      " consecutive entries per write (entry j of the beat in bits [j " +
                      std::to_string(es) + ", (j + 1) " + std::to_string(es) + "))";
  return {
      {"AMBIENT", kRegAmbient, 1, q + 1,
       "ambient weight, u1." + std::to_string(q) + " (`host.coef_frac_bits`)"},
      {"SPECULAR", kRegSpecular, 1, q + 1,
       "specular weight, u1." + std::to_string(q) + "; 0 skips the specular term"},
      {"COMMIT", kRegCommit, 1, 0,
       "the draw's state is complete: the fragments that follow use it (data ignored)"},
      {"SPEC_TABLE", kSpecTableBase, spec_entries(p), es,
       "power table x^shininess at 2^" + std::to_string(p.angular_unit.spec_addr_bits) +
           " + 1 knots, u1." + std::to_string(es - 1) + "; " + beat},
  };
}

std::string register_map_markdown(const Params& p) {
  const int buffers = p.microarchitecture.state_buffers;
  std::string s =
      "# bumpsim configuration registers\n\n"
      "Generated from `model/include/bm/model/pipe_state.hpp` (`bm_rtl_build --registers`) for "
      "the default parameter set; do not edit (a test fails when this page and the generator "
      "differ). Widths that depend on the parameter set are given for the defaults.\n\n"
      "Each pipe of `bm_top` has a configuration port (`cfg_valid_i`, `cfg_ready_o`, "
      "`cfg_addr_i`, `cfg_data_i`: the stream order of the other ports; a write happens on a "
      "cycle with valid and ready high) and a sticky status output `cfg_error_o`. The host "
      "writes a draw's state ahead of its triangles and closes it with `COMMIT`.\n\n"
      "| register | address | entries | bits | meaning |\n|---|---|---|---|---|\n";
  for (const RegisterInfo& r : register_map(p)) {
    char addr[32];
    std::snprintf(addr, sizeof addr, "0x%04x", r.addr);
    s += "| `" + r.name + "` | " + addr + (r.count > 1 ? "…" : "") + " | " +
         std::to_string(r.count) + " | " + std::to_string(r.width) + " | " + r.description + " |\n";
  }
  s += "\n**State buffers** (`microarchitecture.state_buffers`, default " +
       std::to_string(buffers) +
       "). With 1, the port is not ready while any fragment of an earlier draw has not yet "
       "read the power table in A3 (the pipe drains before the write). With 2, the writes go "
       "to the buffer the current draw does not use, and the port waits only for the draw "
       "before it to finish with that buffer; `COMMIT` switches the fragments that follow to "
       "the new buffer. Each fragment carries its buffer's index from L2 to A3.\n\n"
       "**Write rate** (`microarchitecture.table_write_rate`, default " +
       std::to_string(p.microarchitecture.table_write_rate) +
       "): power-table entries per write, so a table of N entries takes ceil(N / rate) "
       "writes.\n\n"
       "**Errors** (`cfg_error_o`, sticky until reset; the write is dropped): bit 0, an "
       "unmapped address; bit 1, a table index out of range; bit 2, a value wider than its "
       "register (for a table write, bits above the entries the beat holds); bit 3, a state "
       "write while a triangle's fragments are still arriving (a set-up is waiting in L1's "
       "FIFO). The model refuses the same writes with an error naming the register.\n\n"
       "**Fixed-function tables.** The cosine table (six copies in A3), the CORDIC arctangent "
       "and gain (constant-address, folded into logic) and the 1/sqrt table of renormalization "
       "stay ROMs: they hold mathematical constants that no driver changes, and a write port on "
       "the six cosine copies would cost six RAMs' worth of write logic for nothing.\n";
  return s;
}

}  // namespace bm::model
