#include "bm/model/area_model.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>

namespace bm::model {

// model/data/area_coefficients.json, embedded by the build (model/CMakeLists.txt).
extern const char* const kCommittedAreaCoefficients;

namespace {

using Parameters = std::map<std::string, std::int64_t>;
using Values = std::function<std::vector<double>(const Parameters&)>;

// Bits of a counter up to n: ceil(log2(n + 1)).
double bits_for(double n) { return n < 1.0 ? 0.0 : std::ceil(std::log2(n + 1.0)); }

struct UnitModel {
  std::string unit;
  std::vector<std::string> size_names;
  Values size;
  std::vector<std::string> level_names;
  Values levels;
};

double get(const Parameters& p, const char* name) {
  const auto it = p.find(name);
  if (it == p.end()) throw std::invalid_argument(std::string("area model: no parameter ") + name);
  return static_cast<double>(it->second);
}

// The features follow each unit's structure (the unit's header in rtl/
// says what its stages hold).
const std::vector<UnitModel>& unit_models() {
  static const std::vector<UnitModel> models = [] {
    std::vector<UnitModel> m;
    // The timing shell: the output FIFO (W x D), the padding delay line
    // (W x (L - unit latency)), credit and II counters.
    m.push_back({"padded_stage",
                 {"1", "W", "W*D", "W*pad", "log2(D)", "log2(II)"},
                 [](const Parameters& p) {
                   const double w = get(p, "Width"), d = get(p, "Depth");
                   const double pad = get(p, "Latency") - get(p, "UnitLatency");
                   return std::vector<double>{1,       w,           w * d,
                                              w * pad, bits_for(d), bits_for(get(p, "Ii"))};
                 },
                 {"1", "log2(D)"},
                 [](const Parameters& p) {
                   return std::vector<double>{1, bits_for(get(p, "Depth"))};
                 }});
    // Six rotations of F x Vb products (54 multipliers, or 3 rotators used
    // twice), their sums and the narrowing to V bits.
    const auto rotate = [](const char* unit) {
      return UnitModel{unit,
                       {"1", "F*Vb", "F+Vb", "V"},
                       [](const Parameters& p) {
                         const double f = get(p, "FrameBits"), vb = get(p, "VectorBits");
                         return std::vector<double>{1, f * vb, f + vb, get(p, "VertexBits")};
                       },
                       {"1", "F+Vb"},
                       [](const Parameters& p) {
                         return std::vector<double>{1, get(p, "FrameBits") + get(p, "VectorBits")};
                       }};
    };
    m.push_back(rotate("l1_rotate"));
    m.push_back(rotate("l1_rotate_shared"));
    // Two CORDICs of N iterations: x, y adders of C + 5 bits and an angle
    // accumulator of A + G bits per iteration; the gain product (C x C); the
    // user field delayed through the 2N + 3 stages; the inputs of I bits.
    m.push_back({"a1_to_angles",
                 {"1", "N*C", "N*(A+G)", "N*U", "C*C", "I"},
                 [](const Parameters& p) {
                   const double n = get(p, "CordicIterations"), c = get(p, "CordicFracBits");
                   const double ag = get(p, "AngleBits") + get(p, "CordicGuardBits");
                   return std::vector<double>{
                       1, n * c, n * ag, n * get(p, "UserWidth"), c * c, get(p, "InBits")};
                 },
                 {"1", "C", "A+G"},
                 [](const Parameters& p) {
                   return std::vector<double>{1, get(p, "CordicFracBits"),
                                              get(p, "AngleBits") + get(p, "CordicGuardBits")};
                 }});
    // Weights and 18 weighted sums of (B + 1) x X products, narrowed to P.
    m.push_back(
        {"l2_interpolate",
         {"1", "B*X", "B+X", "P", "U"},
         [](const Parameters& p) {
           const double b = get(p, "BaryFracBits"), x = get(p, "VertexBits");
           return std::vector<double>{1, b * x, b + x, get(p, "InterpBits"), get(p, "UserWidth")};
         },
         {"1", "B+X"},
         [](const Parameters& p) {
           return std::vector<double>{1, get(p, "BaryFracBits") + get(p, "VertexBits")};
         }});
    // The same for 12 angles of A bits.
    m.push_back({"l2_angles",
                 {"1", "B*A", "B+A", "U"},
                 [](const Parameters& p) {
                   const double b = get(p, "BaryFracBits"), a = get(p, "AngleBits");
                   return std::vector<double>{1, b * a, b + a, get(p, "UserWidth")};
                 },
                 {"1", "B+A"},
                 [](const Parameters& p) {
                   return std::vector<double>{1, get(p, "BaryFracBits") + get(p, "AngleBits")};
                 }});
    // |v|^2 (P x P squares), the 1/sqrt table (2^a entries of E bits), v y
    // (P x E products); Newton's steps add E x E products.
    const auto renormalize = [](const char* unit) {
      return UnitModel{
          unit,
          {"1", "P*P", "P*E", "2^a*E", "U"},
          [](const Parameters& p) {
            const double pb = get(p, "InterpBits"), e = get(p, "RenormEntryBits");
            return std::vector<double>{1, pb * pb, pb * e,
                                       std::ldexp(e, static_cast<int>(get(p, "RenormAddrBits"))),
                                       get(p, "UserWidth")};
          },
          {"1", "P", "E"},
          [](const Parameters& p) {
            return std::vector<double>{1, get(p, "InterpBits"), get(p, "RenormEntryBits")};
          }};
    };
    m.push_back(renormalize("renormalize_table"));
    m.push_back(renormalize("renormalize_newton"));
    // The fragments waiting for their texels (D x U), the texel words
    // (D x 8 bytes), the address arithmetic (fixed coordinate widths).
    m.push_back({"a2_fetch",
                 {"1", "D*U", "D*8T", "D", "Tt+Tp"},
                 [](const Parameters& p) {
                   const double d = get(p, "Depth");
                   return std::vector<double>{1, d * get(p, "UserWidth"),
                                              d * 8 * get(p, "TexelBytes"), d,
                                              get(p, "TexelThetaBits") + get(p, "TexelPhiBits")};
                 },
                 {"1", "log2(D)"},
                 [](const Parameters& p) {
                   return std::vector<double>{1, bits_for(get(p, "Depth"))};
                 }});
    // The footprint's waiting fragments (D x U), the blend of V-bit texels
    // by U-bit weights, the conversion's CORDIC.
    const auto filter = [](const char* unit) {
      return UnitModel{
          unit,
          {"1", "D*U", "V*Uv", "N*C"},
          [](const Parameters& p) {
            return std::vector<double>{1, get(p, "Depth") * get(p, "UserWidth"),
                                       get(p, "TexelVectorBits") * get(p, "UvFracBits"),
                                       get(p, "CordicIterations") * get(p, "CordicFracBits")};
          },
          {"1", "V+Uv"},
          [](const Parameters& p) {
            return std::vector<double>{1, get(p, "TexelVectorBits") + get(p, "UvFracBits")};
          }};
    };
    m.push_back(filter("a2_filter_bilinear"));
    m.push_back(filter("a2_filter_trilinear"));
    // Six cosine lookups (2^ca entries of Ec bits), the dot products'
    // Ec x Ec products, the power tables (copies x 2^sa entries of Es bits,
    // flip-flops), their interpolation (Es x S) and the output (B x S).
    m.push_back(
        {"a3_shade",
         {"1", "2^ca*Ec", "Ec*Ec", "SB*2^sa*Es", "Es*S", "O*S"},
         [](const Parameters& p) {
           const double ec = get(p, "CosEntryBits"), es = get(p, "SpecEntryBits");
           const double s = get(p, "ShadeFracBits");
           return std::vector<double>{
               1,
               std::ldexp(ec, static_cast<int>(get(p, "CosAddrBits"))),
               ec * ec,
               get(p, "StateBuffers") * std::ldexp(es, static_cast<int>(get(p, "SpecAddrBits"))),
               es * s,
               get(p, "OutputBits") * s};
         },
         {"1", "ca", "Ec", "S"},
         [](const Parameters& p) {
           return std::vector<double>{1, get(p, "CosAddrBits"), get(p, "CosEntryBits"),
                                      get(p, "ShadeFracBits")};
         }});
    // The material copies, the write port (rate x Es), the fragment counters
    // per copy and the triangle counter.
    m.push_back({"state",
                 {"1", "SB*Cf", "R*Es", "SB*log2(Frag)", "log2(Tri)"},
                 [](const Parameters& p) {
                   const double sb = get(p, "StateBuffers");
                   return std::vector<double>{1, sb * get(p, "CoefFracBits"),
                                              get(p, "TableWriteRate") * get(p, "SpecEntryBits"),
                                              sb * bits_for(get(p, "Fragments")),
                                              bits_for(get(p, "Triangles"))};
                 },
                 {"1", "log2(Frag)"},
                 [](const Parameters& p) {
                   return std::vector<double>{1, bits_for(get(p, "Fragments"))};
                 }});
    return m;
  }();
  return models;
}

const UnitModel& model_of(const std::string& unit) {
  for (const UnitModel& m : unit_models()) {
    if (m.unit == unit) return m;
  }
  throw std::invalid_argument("area model: unknown unit '" + unit + "'");
}

double dot(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) s += a[i] * b[i];
  return s;
}

std::vector<double> numbers(const nlohmann::json& j, const std::string& where, std::size_t n) {
  if (!j.is_array() || j.size() != n) {
    throw std::invalid_argument("area coefficients: " + where + ": not an array of " +
                                std::to_string(n) + " numbers");
  }
  std::vector<double> out;
  for (const auto& v : j) {
    if (!v.is_number())
      throw std::invalid_argument("area coefficients: " + where + ": not a number");
    out.push_back(v.get<double>());
  }
  return out;
}

}  // namespace

const std::vector<std::string>& area_model_units() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const UnitModel& m : unit_models()) n.push_back(m.unit);
    return n;
  }();
  return names;
}

const std::vector<std::string>& size_feature_names(const std::string& unit) {
  return model_of(unit).size_names;
}

const std::vector<std::string>& level_feature_names(const std::string& unit) {
  return model_of(unit).level_names;
}

UnitFeatures unit_features(const std::string& unit, const Parameters& parameters) {
  const UnitModel& m = model_of(unit);
  return {m.size(parameters), m.levels(parameters)};
}

AreaCoefficients area_coefficients_from_json(const nlohmann::json& j) {
  if (!j.is_object() || !j.contains("units") || !j["units"].is_object()) {
    throw std::invalid_argument("area coefficients: no \"units\" object");
  }
  AreaCoefficients c;
  for (const auto& [unit, u] : j["units"].items()) {
    const UnitModel& m = model_of(unit);
    const std::string where = "units." + unit;
    if (!u.is_object())
      throw std::invalid_argument("area coefficients: " + where + ": not an object");
    if (u.value("size_features", nlohmann::json()) != nlohmann::json(m.size_names) ||
        u.value("level_features", nlohmann::json()) != nlohmann::json(m.level_names)) {
      throw std::invalid_argument("area coefficients: " + where +
                                  ": fitted for other features than the model's");
    }
    UnitCoefficients uc;
    uc.cells = numbers(u.value("cells", nlohmann::json()), where + ".cells", m.size_names.size());
    uc.ffs = numbers(u.value("ffs", nlohmann::json()), where + ".ffs", m.size_names.size());
    uc.levels =
        numbers(u.value("levels", nlohmann::json()), where + ".levels", m.level_names.size());
    c.units[unit] = uc;
  }
  return c;
}

nlohmann::json to_json(const AreaCoefficients& c) {
  nlohmann::json units = nlohmann::json::object();
  for (const auto& [unit, u] : c.units) {
    const UnitModel& m = model_of(unit);
    units[unit] = {{"size_features", m.size_names},
                   {"cells", u.cells},
                   {"ffs", u.ffs},
                   {"level_features", m.level_names},
                   {"levels", u.levels}};
  }
  return {{"units", units}};
}

const AreaCoefficients& committed_area_coefficients() {
  static const AreaCoefficients c =
      area_coefficients_from_json(nlohmann::json::parse(kCommittedAreaCoefficients));
  return c;
}

AreaFigures unit_area(const AreaCoefficients& c, const std::string& unit,
                      const Parameters& parameters) {
  const auto it = c.units.find(unit);
  if (it == c.units.end()) {
    throw std::invalid_argument("area model: no coefficients for unit '" + unit + "'");
  }
  const UnitFeatures f = unit_features(unit, parameters);
  AreaFigures a;
  a.cells = std::max(0.0, dot(it->second.cells, f.size));
  a.ffs = std::max(0.0, dot(it->second.ffs, f.size));
  a.levels = std::max(1.0, dot(it->second.levels, f.levels));
  return a;
}

AreaEstimate estimate_area(const Params& p, const AreaCoefficients& c) {
  AreaEstimate e;
  for (const AreaUnitInstance& u : area_units(p)) {
    const AreaFigures each = unit_area(c, u.unit, u.parameters);
    e.units.push_back({u, each});
    e.total.cells += u.count * each.cells;
    e.total.ffs += u.count * each.ffs;
    e.total.levels = std::max(e.total.levels, each.levels);
  }
  return e;
}

}  // namespace bm::model
