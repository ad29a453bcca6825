#include "bm/model/tables.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace bm::model {

namespace {

constexpr double kPi = 3.14159265358979323846;

std::int64_t round_to_int(double x) { return static_cast<std::int64_t>(std::llround(x)); }

std::vector<std::int64_t> cosine_table(const AngularUnitParams& a) {
  const std::int64_t n = std::int64_t{1} << a.cos_addr_bits;
  const double scale = std::ldexp(1.0, a.cos_entry_bits);
  std::vector<std::int64_t> t(static_cast<std::size_t>(n));
  for (std::int64_t k = 0; k < n; ++k) {
    // A midpoint never reaches cos 0 = 1, so every entry fits in u0.E.
    t[static_cast<std::size_t>(k)] =
        std::min(round_to_int(std::cos((k + 0.5) * (kPi / 2) / n) * scale),
                 (std::int64_t{1} << a.cos_entry_bits) - 1);
  }
  return t;
}

std::vector<std::int64_t> specular_table(const AngularUnitParams& a, double shininess) {
  const std::int64_t n = std::int64_t{1} << a.spec_addr_bits;
  const double one = std::ldexp(1.0, a.spec_entry_bits - 1);
  std::vector<std::int64_t> t(static_cast<std::size_t>(n + 1));
  for (std::int64_t k = 0; k <= n; ++k) {
    t[static_cast<std::size_t>(k)] =
        round_to_int(std::pow(static_cast<double>(k) / static_cast<double>(n), shininess) * one);
  }
  return t;
}

std::vector<std::int64_t> arctangent_table(const AngularUnitParams& a) {
  const double circle = std::ldexp(1.0, a.angle_bits + a.cordic_guard_bits);
  std::vector<std::int64_t> t(static_cast<std::size_t>(a.cordic_iterations));
  for (int i = 0; i < a.cordic_iterations; ++i) {
    t[static_cast<std::size_t>(i)] =
        round_to_int(std::atan(std::ldexp(1.0, -i)) / (2 * kPi) * circle);
  }
  return t;
}

std::int64_t cordic_gain(const AngularUnitParams& a) {
  double k = 1.0;
  for (int i = 0; i < a.cordic_iterations; ++i) k *= std::sqrt(1.0 + std::ldexp(1.0, -2 * i));
  return round_to_int(k * std::ldexp(1.0, a.cordic_frac_bits));
}

std::vector<std::int64_t> rsqrt_table(const LightUnitParams& l) {
  if (l.renormalize == Renormalize::kOff) return {};
  const std::int64_t n = std::int64_t{1} << l.renorm_addr_bits;
  const double one = std::ldexp(1.0, l.renorm_entry_bits - 2);
  std::vector<std::int64_t> t(static_cast<std::size_t>(3 * n / 4));
  for (std::int64_t k = 0; k < 3 * n / 4; ++k) {
    const double m =
        (static_cast<double>(k) + static_cast<double>(n) / 4 + 0.5) / static_cast<double>(n);
    t[static_cast<std::size_t>(k)] = round_to_int(one / std::sqrt(m));
  }
  return t;
}

}  // namespace

Tables make_tables(const Params& p, double shininess) {
  if (!(std::isfinite(shininess) && shininess >= 1.0 && shininess <= 1024.0)) {
    throw ParamError("shininess: must be in [1, 1024]");
  }
  Tables t;
  t.cos = cosine_table(p.angular_unit);
  t.spec = specular_table(p.angular_unit, shininess);
  t.atan = arctangent_table(p.angular_unit);
  t.cordic_gain = cordic_gain(p.angular_unit);
  t.rsqrt = rsqrt_table(p.light_unit);
  return t;
}

std::string readmemh(const std::vector<std::int64_t>& entries, int entry_bits,
                     const std::string& comment) {
  std::ostringstream out;
  out << "// " << comment << "\n// " << entries.size() << " entries of " << entry_bits << " bits\n";
  const int digits = (entry_bits + 3) / 4;
  out << std::hex << std::setfill('0');
  for (std::int64_t e : entries) {
    if (e < 0 || (entry_bits < 63 && e >= (std::int64_t{1} << entry_bits))) {
      throw ParamError("table entry " + std::to_string(e) + " does not fit " +
                       std::to_string(entry_bits) + " bits");
    }
    out << std::setw(digits) << e << "\n";
  }
  return out.str();
}

}  // namespace bm::model
