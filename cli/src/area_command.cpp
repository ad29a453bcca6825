#include "bm/cli/area_command.hpp"

#include "bm/cli/number_text.hpp"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "bm/cli/atomic_file.hpp"
#include "bm/cli/image_io.hpp"
#include "bm/cli/number_text.hpp"
#include "bm/cli/option_values.hpp"
#include "bm/cli/params_file.hpp"
#include "bm/model/area_fit.hpp"
#include "bm/model/area_model.hpp"
#include "bm/model/area_units.hpp"

namespace bm::cli {

namespace {

using nlohmann::json;

json read_json(const std::string& option, const std::string& path) {
  std::ifstream in(path);
  if (!in) throw FileError("'" + path + "': cannot read (" + option + ")");
  try {
    return json::parse(in);
  } catch (const json::exception& e) {
    throw FileError("'" + path + "': not JSON (" + option + "): " + e.what());
  }
}

// One sample per line (scripts/area-fit appends them as it synthesizes).
std::vector<model::AreaSample> read_samples(const std::string& option, const std::string& path) {
  std::ifstream in(path);
  if (!in) throw FileError("'" + path + "': cannot read (" + option + ")");
  std::vector<model::AreaSample> out;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    try {
      out.push_back(model::area_sample_from_json(json::parse(line)));
    } catch (const std::exception& e) {
      throw FileError("'" + path + "' line " + std::to_string(number) + " (" + option +
                      "): " + e.what());
    }
  }
  return out;
}


std::string error_table(const std::vector<model::AreaError>& errors) {
  std::ostringstream s;
  s << "| unit | held-out points | cells mean % | cells max % | flip-flops mean % | "
       "flip-flops max % | levels mean % | levels max % |\n"
    << "|---|---|---|---|---|---|---|---|\n";
  for (const model::AreaError& e : errors) {
    s << "| " << e.unit << " | " << e.samples << " | " << fixed(e.mean_percent.cells, 1) << " | "
      << fixed(e.max_percent.cells, 1) << " | " << fixed(e.mean_percent.ffs, 1) << " | "
      << fixed(e.max_percent.ffs, 1) << " | " << fixed(e.mean_percent.levels, 1) << " | "
      << fixed(e.max_percent.levels, 1) << " |\n";
  }
  return s.str();
}

void run_fit(const AreaOptions& o, std::ostream& out) {
  const std::vector<model::AreaSample> train = read_samples("--samples", o.samples);
  model::AreaCoefficients c;
  try {
    c = model::fit_area_model(train);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  std::string report;
  if (!o.heldout.empty()) {
    const std::vector<model::AreaSample> heldout = read_samples("--heldout", o.heldout);
    report = error_table(model::area_errors(c, heldout));
  }
  OutputSet files;
  write_text(files, o.out, model::to_json(c).dump(2) + "\n");
  if (!o.report.empty()) write_text(files, o.report, report);
  files.commit();
  out << "bumpsim area fit: " << c.units.size() << " units from " << train.size()
      << " samples, coefficients in " << o.out << "\n";
  if (!report.empty()) out << "held-out error against synthesis:\n" << report;
}

}  // namespace

AreaCommands add_area_command(CLI::App& app, AreaOptions& o) {
  AreaCommands c;
  c.area = app.add_subcommand(
      "area",
      "Area of a parameter set's pipe from the fitted per-unit model: Yosys cells, flip-flops "
      "and logic levels per unit and in all");
  c.area->add_option("--params", o.params, "Parameter file (default: the defaults)");
  c.area->add_option("--coefficients", o.coefficients,
                     "Coefficient file (default: the committed model/data/area_coefficients.json)");
  c.area->add_option("--units-json", o.units_json,
                     "Write the unit instances with their RTL parameters as JSON instead "
                     "(what scripts/area-fit synthesizes)");
  c.fit = c.area->add_subcommand(
      "fit", "Fit the area model's coefficients to synthesized units (scripts/area-fit runs it)");
  c.fit->add_option("--samples", o.samples, "Training samples, one JSON object a line")->required();
  c.fit->add_option("--heldout", o.heldout, "Held-out samples: the fit's error on them");
  c.fit->add_option("--out", o.out, "Coefficient file to write")->required();
  c.fit->add_option("--report", o.report, "Write the held-out error table (Markdown) here");
  return c;
}

void run_area(const AreaCommands& c, const AreaOptions& o, std::ostream& out) {
  if (*c.fit) {
    run_fit(o, out);
    return;
  }
  const model::Params p = load_params(o.params);
  model::AreaCoefficients coefficients;
  try {
    coefficients =
        o.coefficients.empty()
            ? model::committed_area_coefficients()
            : model::area_coefficients_from_json(read_json("--coefficients", o.coefficients));
  } catch (const std::invalid_argument& e) {
    throw UsageError("--coefficients: " + std::string(e.what()));
  }
  const std::vector<model::AreaUnitInstance> units = model::area_units(p);
  if (!o.units_json.empty()) {
    json list = json::array();
    for (const model::AreaUnitInstance& u : units) {
      list.push_back({{"instance", u.instance},
                      {"unit", u.unit},
                      {"module", u.module},
                      {"count", u.count},
                      {"parameters", u.parameters}});
    }
    write_text_atomically(o.units_json, list.dump(2) + "\n");
    out << "wrote " << o.units_json << "\n";
    return;
  }
  model::AreaEstimate e;
  try {
    e = model::estimate_area(p, coefficients);
  } catch (const std::invalid_argument& ex) {
    throw UsageError(ex.what());
  }
  char line[160];
  std::snprintf(line, sizeof line, "%-14s %-20s %5s %10s %9s %7s\n", "instance", "unit", "count",
                "cells", "flops", "levels");
  out << line;
  for (const model::UnitAreaEstimate& u : e.units) {
    std::snprintf(line, sizeof line, "%-14s %-20s %5d %10.0f %9.0f %7.0f\n",
                  u.instance.instance.c_str(), u.instance.unit.c_str(), u.instance.count,
                  u.instance.count * u.each.cells, u.instance.count * u.each.ffs, u.each.levels);
    out << line;
  }
  std::snprintf(line, sizeof line, "%-14s %-20s %5s %10.0f %9.0f %7.0f\n", "total", "", "",
                e.total.cells, e.total.ffs, e.total.levels);
  out << line;
}

}  // namespace bm::cli
