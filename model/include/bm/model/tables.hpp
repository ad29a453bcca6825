#pragma once
// Every table of the datapath, from one generator. The model reads these
// vectors; the RTL reads the same entries from $readmemh files written by
// write_readmemh. Entry k of each table is defined here and in DATAPATH.md.
#include <cstdint>
#include <string>
#include <vector>

#include "bm/model/params.hpp"

namespace bm::model {

struct Tables {
  // Quarter-wave cosine at bucket midpoints, u0.E (E = cos_entry_bits):
  //   cos[k] = round(cos((k + 1/2) (pi/2) / N) 2^E), N = 2^cos_addr_bits.
  std::vector<std::int64_t> cos;
  // x^shininess at N + 1 knots, u1.(E - 1) (E = spec_entry_bits):
  //   spec[k] = round((k / N)^shininess 2^(E-1)), N = 2^spec_addr_bits.
  std::vector<std::int64_t> spec;
  // CORDIC micro-rotation angles in binary-angle units with guard bits:
  //   atan[i] = round(atan(2^-i) / (2 pi) 2^(angle_bits + cordic_guard_bits)).
  std::vector<std::int64_t> atan;
  // CORDIC gain K = prod sqrt(1 + 2^-2i), u2.C (C = cordic_frac_bits).
  std::int64_t cordic_gain = 0;
  // 1/sqrt(m) at bucket midpoints over m in [1/4, 1), u2.(E - 2)
  // (E = renorm_entry_bits): rsqrt[k] = round(2^(E-2) / sqrt((k + N/4 + 1/2) / N)),
  // N = 2^renorm_addr_bits, k in [0, 3N/4). Empty when renormalization is off.
  std::vector<std::int64_t> rsqrt;
};

// Throws ParamError for shininess outside [1, 1024].
Tables make_tables(const Params& p, double shininess);

// A $readmemh file: a header comment, then one hexadecimal entry per line,
// as many digits as entry_bits needs. Entries must be non-negative.
std::string readmemh(const std::vector<std::int64_t>& entries, int entry_bits,
                     const std::string& comment);

}  // namespace bm::model
