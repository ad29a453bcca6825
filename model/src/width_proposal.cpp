#include "bm/model/width_proposal.hpp"

#include <nlohmann/json.hpp>

#include "bm/model/params_json.hpp"

namespace bm::model {

namespace {

nlohmann::json::json_pointer pointer_of(const std::string& key) {
  const auto dot = key.find('.');
  if (dot == std::string::npos) throw ParamError(key + ": not a section.key name");
  return nlohmann::json::json_pointer("/" + key.substr(0, dot) + "/" + key.substr(dot + 1));
}

// No width is negative (cordic_guard_bits and lod_frac_bits may be 0);
// above that, validate() decides where a key stops.
constexpr int kLowestTried = 0;

}  // namespace

const std::vector<std::string>& proposal_width_keys() {
  static const std::vector<std::string> keys = {
      "angular_unit.cos_addr_bits",   "angular_unit.cos_entry_bits",
      "angular_unit.spec_addr_bits",  "angular_unit.spec_entry_bits",
      "angular_unit.cordic_iterations", "angular_unit.cordic_frac_bits",
      "angular_unit.cordic_guard_bits", "angular_unit.shade_frac_bits",
      "angular_unit.angle_bits",      "host.texel_theta_bits",
      "host.texel_phi_bits",          "host.frame_bits",
      "host.vector_bits",             "host.bary_frac_bits",
      "light_unit.vertex_bits",       "light_unit.interp_bits"};
  return keys;
}

int width_value(const Params& p, const std::string& key) {
  const nlohmann::json j = to_json(p);
  const auto ptr = pointer_of(key);
  if (!j.contains(ptr) || !j.at(ptr).is_number_integer()) {
    throw ParamError(key + ": not an integer width of the parameter set");
  }
  return j.at(ptr).get<int>();
}

Params with_width(const Params& p, const std::string& key, int value) {
  nlohmann::json j = to_json(p);
  const auto ptr = pointer_of(key);
  if (!j.contains(ptr) || !j.at(ptr).is_number_integer()) {
    throw ParamError(key + ": not an integer width of the parameter set");
  }
  j[ptr] = value;
  return params_from_json(j);
}

WidthProposal propose_widths(const Params& base, const std::vector<StudyScene>& scenes,
                             const Targets& targets, const Pooling& pooling, const RunJobs& run) {
  WidthProposal w;
  w.base_result = evaluate_point(base, scenes, targets, pooling);
  w.evaluations = 1;
  w.base_meets_targets = w.base_result.meets_targets;
  w.params = base;
  w.result = w.base_result;
  if (!w.base_meets_targets) return w;
  bool changed = true;
  while (changed) {
    changed = false;
    ++w.passes;
    for (const std::string& key : proposal_width_keys()) {
      const int current = width_value(w.params, key);
      // Every narrower value the validation accepts, evaluated at once.
      std::vector<int> values;
      std::vector<Params> candidates;
      for (int v = current - 1; v >= kLowestTried; --v) {
        try {
          Params c = with_width(w.params, key, v);
          validate(c);
          candidates.push_back(c);
          values.push_back(v);
        } catch (const ParamError&) {
          break;  // below the key's range (or another key's limit)
        }
      }
      if (candidates.empty()) continue;
      std::vector<PointResult> results(candidates.size());
      run(candidates.size(),
          [&](std::size_t k) { results[k] = evaluate_point(candidates[k], scenes, targets, pooling); });
      w.evaluations += static_cast<int>(candidates.size());
      // The longest run of passing values going down from the current one.
      std::size_t taken = candidates.size();
      for (std::size_t k = 0; k < candidates.size() && results[k].meets_targets; ++k) taken = k;
      if (taken == candidates.size()) continue;  // the first narrower value already misses
      w.params = candidates[taken];
      w.result = results[taken];
      changed = true;
    }
  }
  for (const std::string& key : proposal_width_keys()) {
    const int from = width_value(base, key), to = width_value(w.params, key);
    if (from != to) w.changes.push_back({key, from, to});
  }
  return w;
}

}  // namespace bm::model
