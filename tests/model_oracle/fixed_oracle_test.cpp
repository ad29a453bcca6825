// bm::model::Fixed against SystemC's own fixed-point types: sc_fix / sc_ufix
// with run-time word lengths and modes are the oracle for quantize, for
// from_double and for the exactness of add, sub and mul (via sc_fxval, which
// is exact for values this short).
#define SC_INCLUDE_FX
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <ostream>
#include <random>
#include <stdexcept>
#include <string>
#include <systemc>
#include <vector>

#include "bm/model/fixed.hpp"

// libsystemc.so refers to sc_main from its own main(); the main() of
// gtest_main is linked into the executable and is the one that runs, so this
// definition only satisfies the linker.
int sc_main(int, char*[]) { return 0; }

namespace bm::model {
namespace {

constexpr std::uint64_t kSeed = 0x5eed'f1fe'd000'0001;
constexpr int kCasesPerCombination = 20000;

sc_dt::sc_q_mode to_sc(Rounding r) {
  switch (r) {
    case Rounding::kTruncate:
      return sc_dt::SC_TRN;
    case Rounding::kRoundHalfUp:
      return sc_dt::SC_RND;
    case Rounding::kConvergent:
      return sc_dt::SC_RND_CONV;
  }
  return sc_dt::SC_TRN;
}

sc_dt::sc_o_mode to_sc(Overflow o) { return o == Overflow::kWrap ? sc_dt::SC_WRAP : sc_dt::SC_SAT; }

// raw * 2^-frac, exactly.
sc_dt::sc_fxval exact_value(std::int64_t raw, int frac) {
  const sc_dt::sc_fxval v(static_cast<sc_dt::int64>(raw));
  return frac >= 0 ? v >> frac : v << -frac;
}

// The raw word of a SystemC fixed-point number: its bit pattern, sign-extended
// for a signed format.
std::int64_t raw_of(const sc_dt::sc_fxnum& x, const Format& f) {
  const auto bits = static_cast<std::uint64_t>(x.range(f.width - 1, 0).to_uint64());
  if (!f.is_signed) return static_cast<std::int64_t>(bits);
  const int unused = 64 - f.width;
  return static_cast<std::int64_t>(bits << unused) >> unused;
}

// What SystemC makes of `value` in format `to`, and whether it overflowed.
struct OracleResult {
  std::int64_t raw;
  bool overflowed;
};

template <typename Value>
OracleResult oracle(const Value& value, const Format& to, Rounding r, Overflow o) {
  if (to.is_signed) {
    const sc_dt::sc_fix x(value, to.width, to.int_bits, to_sc(r), to_sc(o));
    return {raw_of(x, to), x.overflow_flag()};
  }
  const sc_dt::sc_ufix x(value, to.width, to.int_bits, to_sc(r), to_sc(o));
  return {raw_of(x, to), x.overflow_flag()};
}

class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}

  int uniform(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(engine_); }
  bool chance(double p) { return std::bernoulli_distribution(p)(engine_); }

  // Mostly ordinary formats, sometimes an integer part below zero or above
  // the width.
  Format format(bool is_signed, int max_width = kMaxWidth) {
    const int width = uniform(1, max_width);
    const int int_bits = chance(0.8) ? uniform(-4, width + 4) : uniform(-40, width + 40);
    return Format{width, int_bits, is_signed};
  }

  // A target format whose fraction count differs from `from` mostly by a few
  // bits (where ties are likely) and sometimes by far more than 64.
  Format target(const Format& from, bool is_signed) {
    const int width = uniform(1, kMaxWidth);
    const double pick = std::uniform_real_distribution<double>(0, 1)(engine_);
    const int delta =
        pick < 0.5 ? uniform(-6, 6) : (pick < 0.85 ? uniform(-40, 40) : uniform(-90, 90));
    return Format{width, width - (from.frac() + delta), is_signed};
  }

  // Full-range words, short words (small magnitudes) and the range ends.
  std::int64_t raw(const Format& f) {
    const double pick = std::uniform_real_distribution<double>(0, 1)(engine_);
    if (pick < 0.15) {
      const std::int64_t ends[] = {f.min_raw(),     f.max_raw(),    0, 1, -1,
                                   f.min_raw() + 1, f.max_raw() - 1};
      return fit(ends[uniform(0, 6)], f, Overflow::kSaturate);
    }
    const int bits = pick < 0.6 ? f.width : uniform(1, f.width);
    const Format short_word{bits, bits, f.is_signed};
    return std::uniform_int_distribution<std::int64_t>(short_word.min_raw(),
                                                       short_word.max_raw())(engine_);
  }

  // Doubles with a full or short mantissa whose exponent puts them anywhere
  // from far below the LSB of f to far above its range, plus the odd
  // subnormal.
  double value(const Format& f) {
    if (chance(0.02)) {
      const double sub =
          std::numeric_limits<double>::denorm_min() * static_cast<double>(uniform(1, 1 << 20));
      return chance(0.5) ? sub : -sub;
    }
    const int mantissa_bits = chance(0.6) ? 53 : uniform(1, 53);
    const std::int64_t mantissa = std::uniform_int_distribution<std::int64_t>(
        std::int64_t{1} << (mantissa_bits - 1), (std::int64_t{1} << mantissa_bits) - 1)(engine_);
    // The leading bit lands between 8 bits below the LSB and 8 above the top.
    const int top = uniform(-f.frac() - 8, f.int_bits + 8);
    const double x = std::ldexp(static_cast<double>(mantissa), top - mantissa_bits);
    return chance(0.5) ? x : -x;
  }

 private:
  std::mt19937_64 engine_;
};

struct Combination {
  Rounding rounding;
  Overflow overflow;
  bool from_signed;
  bool to_signed;
};

std::string name_of(const Combination& c) {
  return to_string(c.rounding) + "_" + to_string(c.overflow) + "_" + (c.from_signed ? "s" : "u") +
         "_to_" + (c.to_signed ? "s" : "u");
}

void PrintTo(const Combination& c, std::ostream* os) { *os << name_of(c); }

std::vector<Combination> all_combinations() {
  std::vector<Combination> all;
  for (Rounding r : {Rounding::kTruncate, Rounding::kRoundHalfUp, Rounding::kConvergent}) {
    for (Overflow o : {Overflow::kWrap, Overflow::kSaturate}) {
      for (bool from_signed : {false, true}) {
        for (bool to_signed : {false, true}) all.push_back({r, o, from_signed, to_signed});
      }
    }
  }
  return all;
}

// A different, fixed stream per combination, so a failure names one seed.
std::uint64_t seed_for(const Combination& c, std::uint64_t salt) {
  return kSeed ^ (salt << 32) ^ (static_cast<std::uint64_t>(c.rounding) << 8) ^
         (static_cast<std::uint64_t>(c.overflow) << 4) ^ (c.from_signed ? 2u : 0u) ^
         (c.to_signed ? 1u : 0u);
}

class FixedOracle : public ::testing::TestWithParam<Combination> {};

TEST_P(FixedOracle, QuantizeMatchesScFix) {
  const Combination c = GetParam();
  const std::uint64_t seed = seed_for(c, 1);
  Random rng(seed);
  int failures = 0;
  // So that a generator change cannot quietly stop exercising the hard cases.
  int ties = 0, overflows = 0, fits = 0, left_shifts = 0, shifts_of_64_or_more = 0;
  for (int i = 0; i < kCasesPerCombination && failures < 10; ++i) {
    const Format from = rng.format(c.from_signed);
    const Format to = rng.target(from, c.to_signed);
    const int shift = from.frac() - to.frac();
    Fixed x{rng.raw(from), from};
    if (shift > 0 && shift <= from.width && rng.chance(0.1)) {
      // Make the dropped bits exactly one half: random values rarely are.
      const auto half = std::uint64_t{1} << (shift - 1);
      const auto bits = (static_cast<std::uint64_t>(x.raw) & ~(2 * half - 1)) | half;
      x.raw = fit(static_cast<std::int64_t>(bits), from, Overflow::kWrap);
    }
    bool overflowed = false;
    const Fixed got = quantize(x, to, c.rounding, c.overflow, &overflowed);
    const OracleResult want = oracle(exact_value(x.raw, from.frac()), to, c.rounding, c.overflow);
    if (got.raw != want.raw || overflowed != want.overflowed) {
      ++failures;
      ADD_FAILURE() << "seed " << seed << " case " << i << ": " << to_string(x) << " -> "
                    << to_string(to) << " gave raw " << got.raw << " overflow " << overflowed
                    << ", sc_fix gives raw " << want.raw << " overflow " << want.overflowed;
    }
    if (shift > 0 && shift < 64) {
      const std::uint64_t rem =
          static_cast<std::uint64_t>(x.raw) & ((std::uint64_t{1} << shift) - 1);
      ties += rem == (std::uint64_t{1} << (shift - 1)) ? 1 : 0;
    }
    left_shifts += shift < 0 ? 1 : 0;
    shifts_of_64_or_more += std::abs(shift) >= 64 ? 1 : 0;
    (overflowed ? overflows : fits) += 1;
  }
  EXPECT_GT(ties, 1000) << "seed " << seed;
  EXPECT_GT(overflows, 2000) << "seed " << seed;
  EXPECT_GT(fits, 2000) << "seed " << seed;
  EXPECT_GT(left_shifts, 2000) << "seed " << seed;
  EXPECT_GT(shifts_of_64_or_more, 200) << "seed " << seed;
}

TEST_P(FixedOracle, FromDoubleMatchesScFix) {
  // A double has no source format; the source half of the combination picks
  // whether negative doubles occur.
  const Combination c = GetParam();
  const std::uint64_t seed = seed_for(c, 2);
  Random rng(seed);
  int failures = 0;
  for (int i = 0; i < kCasesPerCombination && failures < 10; ++i) {
    const Format to = rng.format(c.to_signed);
    const double x = c.from_signed ? rng.value(to) : std::fabs(rng.value(to));
    bool overflowed = false;
    const Fixed got = from_double(x, to, c.rounding, c.overflow, &overflowed);
    const OracleResult want = oracle(x, to, c.rounding, c.overflow);
    if (got.raw != want.raw || overflowed != want.overflowed) {
      ++failures;
      ADD_FAILURE() << "seed " << seed << " case " << i << ": " << std::hexfloat << x
                    << std::defaultfloat << " -> " << to_string(to) << " gave raw " << got.raw
                    << " overflow " << overflowed << ", sc_fix gives raw " << want.raw
                    << " overflow " << want.overflowed;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(AllModes, FixedOracle, ::testing::ValuesIn(all_combinations()),
                         [](const ::testing::TestParamInfo<Combination>& info) {
                           return name_of(info.param);
                         });

enum class Op { kAdd, kSub, kMul, kNegate };

// The exact sc_fxval result of op, compared with ours; then the result must
// survive a cast into our result format untouched, which shows the format
// holds it.
void check_exact(Op op, const char* name, std::uint64_t salt) {
  const std::uint64_t seed = kSeed ^ salt;
  Random rng(seed);
  int failures = 0;
  int too_wide = 0;
  for (int i = 0; i < kCasesPerCombination && failures < 10; ++i) {
    // Operand widths that keep most products and aligned sums within 62 bits
    // and push a few beyond, where the operation must refuse.
    const int max_width = op == Op::kMul ? 34 : 50;
    const Format fa = rng.format(rng.chance(0.5), max_width);
    Format fb = rng.format(rng.chance(0.5), max_width);
    // Bound the alignment so most sums stay within 62 bits.
    if (op != Op::kMul) fb.int_bits = fb.width - (fa.frac() + rng.uniform(-12, 12));
    const Fixed a{rng.raw(fa), fa};
    const Fixed b{rng.raw(fb), fb};
    const sc_dt::sc_fxval ea = exact_value(a.raw, fa.frac());
    const sc_dt::sc_fxval eb = exact_value(b.raw, fb.frac());
    Fixed got;
    sc_dt::sc_fxval want;
    try {
      switch (op) {
        case Op::kAdd:
          got = add(a, b);
          want = ea + eb;
          break;
        case Op::kSub:
          got = sub(a, b);
          want = ea - eb;
          break;
        case Op::kMul:
          got = mul(a, b);
          want = ea * eb;
          break;
        case Op::kNegate:
          got = negate(a);
          want = -ea;
          break;
      }
    } catch (const std::invalid_argument&) {
      ++too_wide;  // the exact result would need more than 62 bits
      continue;
    }
    const bool value_matches = exact_value(got.raw, got.format.frac()) == want;
    const OracleResult cast = oracle(want, got.format, Rounding::kTruncate, Overflow::kSaturate);
    if (!value_matches || !in_range(got.raw, got.format) || cast.raw != got.raw ||
        cast.overflowed) {
      ++failures;
      ADD_FAILURE() << "seed " << seed << " case " << i << ": " << name << "(" << to_string(a)
                    << ", " << to_string(b) << ") gave " << to_string(got) << ", sc_fxval gives "
                    << want.to_string();
    }
  }
  EXPECT_LT(too_wide, kCasesPerCombination / 4) << "seed " << seed;
}

TEST(FixedOracleExact, AddMatchesScFxval) { check_exact(Op::kAdd, "add", 11); }
TEST(FixedOracleExact, SubMatchesScFxval) { check_exact(Op::kSub, "sub", 12); }
TEST(FixedOracleExact, MulMatchesScFxval) { check_exact(Op::kMul, "mul", 13); }
TEST(FixedOracleExact, NegateMatchesScFxval) { check_exact(Op::kNegate, "negate", 14); }

}  // namespace
}  // namespace bm::model
