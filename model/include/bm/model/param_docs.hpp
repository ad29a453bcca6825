#pragma once
// What every key of the parameter file means: its unit, the values the
// validation accepts, and one sentence. `bumpsim params --describe` prints
// it, and the README's parameter table is the same text (a test compares
// them), so the two cannot drift; a test also fails when a key of the
// parameter file has no entry here or an entry names no key.
#include <string>
#include <vector>

#include "bm/model/params.hpp"

namespace bm::model {

struct ParamDoc {
  const char* key;      // "angular_unit.angle_bits", as in the parameter file
  const char* unit;     // "bits", "cycles", "bytes", "MHz", "probability", "name", ...
  const char* range;    // the values validate() accepts, e.g. "[6, 20]" or "nearest|bilinear"
  const char* meaning;  // one sentence
};

// Every key, in the parameter file's order (section, then key).
const std::vector<ParamDoc>& param_docs();

// The entry of `key`, or nullptr.
const ParamDoc* find_param_doc(const std::string& key);

// One line per key: key, unit, range, default (from `defaults`), hardware or
// environment (what a verilated build fixes, params_json.hpp), meaning.
struct ParamDescription {
  ParamDoc doc;
  std::string default_value;  // JSON text of the default
  bool hardware = false;
};
std::vector<ParamDescription> describe_params(const Params& defaults = Params{});

// The same as a Markdown table (the README's) and as aligned text.
std::string param_table_markdown(const Params& defaults = Params{});
std::string param_table_text(const Params& defaults = Params{});

}  // namespace bm::model
