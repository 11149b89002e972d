#include "pipeline/spec/schema.hpp"

#include <map>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "pipeline/kinds/registry.hpp"
#include "pipeline/spec/spec.hpp"
#include "pipeline/spec/yaml_reader.hpp"

namespace magpend {
namespace {

using spec_detail::KeyRecord;
using spec_detail::KeyRecords;

// Specs that reach the reader's branches the kinds' samples do not: a composite, the drives, a
// scene, log sources of both formats, limits, parameters, outputs and a solver.
constexpr const char* kExtraSamples[] = {
    "id: s\ntitle: t\npaper_figure: '1'\ncaption: c\nnote: n\n"
    "compose: {panels: [a, b], columns: 2, no_oscillation_grows_with_alpha: [a, b],"
    " experiment_agreement: {experiment: a, models: [b]}}\nrender: {width_mm: 100}\n",
    "id: s\nmodel: 1\ndrive: {kind: constant, current_1_a: 0, current_2_a: 0}\n"
    "analysis: {kind: rig, initial_states: [[0, 0]], duration_s: 1, ramp: {from_a: [0, 0],"
    " to_a: [1, 0]}}\n",
    "id: s\nmodel: 1\ndrive: {kind: constant, current_1_a: -1, current_2_a: 0}\n"
    "analysis: {kind: equilibrium_ramp, parameter: current_2_a, from_a: -1, to_a: 1, ramp_s: 4,"
    " hold_s: 1, window_s: 0.25, jump_rad: 0.15, settle_s: 1, logs: [{file: ramp.csv,"
    " angle_offset_rad: 0}], models: [a, b]}\n",
    "id: s\nmodel: 1\ndrive: {kind: constant, current_1_a: -1, current_2_a: 0}\n"
    "analysis: {kind: small_oscillations, parameter: current_2_a, from_a: -1, to_a: 1,"
    " levels: 3, step_s: 1, settle_s: 2, tap_a: 0.4, tap_s: 0.03, decay_s: 2, fit_skip_s: 0.05,"
    " rig: {seed: 1, bearing_friction_scale: 1.15, write_lvm: false}, models: [a]}\n",
    "id: s\nmodel: 1\ndrive: {kind: constant, current_1_a: -1, current_2_a: 0}\n"
    "analysis: {kind: small_oscillations, from_a: -1, to_a: 1, logs: [{experiment: a}]}\n",
    "id: s\nmodel: 1\nparameters: {preset: paper, alpha_rad: pi/6, sigma_nm_per_a: fit}\n"
    "drive: {kind: constant, current_1_a: 1, current_2_a: 1}\n"
    "solver: {method: cvode-bdf, rtol: 1e-8, atol: 1e-10}\n"
    "analysis: {kind: equilibria}\noutputs: {tables: [equilibria]}\n"
    "limits: {max_steps: 1e9, max_memory_mb: 100, max_pixels: 1e6}\n"
    "render: {figure: [eigenvalue_plane], formats: [png], width_mm: 100, height_mm: 80, dpi: 150,"
    " x_label: x, y_label: y, title: t, colors: ['#112233']}\n",
    "id: s\nmodel: 1\ndrive: {kind: sine, amplitude_1_a: 1, amplitude_2_a: 1, frequency_hz: 1,"
    " phase_rad: 0}\nanalysis: {kind: trajectory, t_end_s: 1}\n"
    "render: {figure: [snapshot], scene: {times_s: [0.5]}}\n",
};

// A number as YAML gives it: a number, or a string holding an expression ("pi/6", "1e-3").
nlohmann::json NumberSchema(const KeyRecord& r, const char* of = "a number or an expression") {
  nlohmann::json s = {{"type", {"number", "string"}}, {"description", of}};
  if (r.min > -1e300) s[r.min_exclusive ? "exclusiveMinimum" : "minimum"] = r.min;
  if (r.max < 1e300) s["maximum"] = r.max;
  return s;
}

// A choice as YAML gives it: "1" in a spec is the integer 1 to a YAML parser.
nlohmann::json ChoiceSchema(const KeyRecord& r) {
  nlohmann::json values = nlohmann::json::array();
  for (const std::string& c : r.choices) {
    values.push_back(c);
    if (!c.empty() && c.find_first_not_of("0123456789") == std::string::npos)
      values.push_back(std::stol(c));
  }
  return {{"enum", values}};
}

nlohmann::json LeafSchema(const KeyRecord& r) {
  if (r.type == "number") return NumberSchema(r);
  if (r.type == "integer") {
    nlohmann::json s = NumberSchema(r, "an integer (or an expression of one)");
    s["type"] = {"integer", "string"};
    return s;
  }
  if (r.type == "string") {
    nlohmann::json s = {{"type", {"string", "number", "boolean"}}};
    if (r.max < 1e300) s["maxLength"] = static_cast<long>(r.max);
    return s;
  }
  if (r.type == "boolean") return {{"type", "boolean"}};
  if (r.type == "choice") return ChoiceSchema(r);
  if (r.type == "numbers" || r.type == "integers") {
    KeyRecord item = r;
    item.type = r.type == "numbers" ? "number" : "integer";
    nlohmann::json s = {{"type", "array"}, {"items", LeafSchema(item)}, {"minItems", 1}};
    if (r.size > 0) s["minItems"] = s["maxItems"] = r.size;
    return s;
  }
  if (r.type == "strings")
    return {{"type", "array"}, {"items", {{"type", {"string", "number"}}}}, {"minItems", 1}};
  return nlohmann::json::object();  // any: read by code of its own (an axis, a list of maps…)
}

// The records under `prefix` ("" or "analysis." or "analysis.logs[].") as an object schema.
nlohmann::json ObjectSchema(const KeyRecords& records, const std::string& prefix);

nlohmann::json NodeSchema(const KeyRecords& records, const std::string& path, const KeyRecord& r) {
  const std::string item = path + "[].";
  const auto has_under = [&](const std::string& p) {
    const auto it = records.lower_bound(p);
    return it != records.end() && it->first.compare(0, p.size(), p) == 0;
  };
  if (has_under(item))  // a list of mappings
    return {{"type", "array"}, {"minItems", 1}, {"items", ObjectSchema(records, item)}};
  if (has_under(path + ".")) {
    nlohmann::json object = ObjectSchema(records, path + ".");
    if (r.type == "map") return object;
    // Read by hand: a mapping here, or a plain value (e.g. `sigma_nm_per_a: fit` or a number).
    return {{"anyOf", {object, {{"type", {"number", "string"}}}}}};
  }
  if (r.type == "map") return {{"type", "object"}};
  return LeafSchema(r);
}

nlohmann::json ObjectSchema(const KeyRecords& records, const std::string& prefix) {
  nlohmann::json props = nlohmann::json::object(), required = nlohmann::json::array();
  for (const auto& [path, r] : records) {
    if (path.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string key = path.substr(prefix.size());
    if (key.find_first_of(".[") != std::string::npos) continue;  // deeper: under its parent
    props[key] = NodeSchema(records, path, r);
    if (r.required) required.push_back(key);
  }
  nlohmann::json s = {{"type", "object"}, {"properties", props}, {"additionalProperties", false}};
  if (!required.empty()) s["required"] = required;
  return s;
}

KeyRecords Record(const std::string& text) {
  KeyRecords records;
  const spec_detail::SchemaRecording recording(&records);
  try {
    (void)ParseSpec(text, "sample.yaml");
  } catch (const std::exception&) {
    // The keys are recorded as they are asked for, whatever the sample's other problems.
  }
  return records;
}

void Merge(const KeyRecords& from, KeyRecords* into) {
  for (const auto& [path, r] : from) {
    auto [it, fresh] = into->emplace(path, r);
    if (!fresh && it->second.type == "any") it->second = r;
  }
}

}  // namespace

nlohmann::json SpecSchema() {
  std::vector<std::string> samples;
  for (const std::string& kind : AnalysisKindNames())
    samples.push_back("id: sample\n" + std::string(FindKind(kind)->sample));
  samples.insert(samples.end(), std::begin(kExtraSamples), std::end(kExtraSamples));
  // The analysis and the drive are told apart by their kind: each kind has its own keys (and
  // its own required ones), recorded from the samples of that kind.
  const std::vector<std::string> sections = {"analysis", "drive"};
  std::map<std::string, std::map<std::string, KeyRecords>> by_kind;  // section -> kind -> keys
  KeyRecords everything;                                             // the rest
  for (const std::string& text : samples) {
    KeyRecords r = Record(text);
    const YAML::Node root = YAML::Load(text);
    for (const std::string& section : sections) {
      const std::string prefix = section + ".";
      KeyRecords mine;
      for (auto it = r.begin(); it != r.end();) {
        if (it->first.compare(0, prefix.size(), prefix) == 0) {
          mine.insert(*it);
          it = r.erase(it);
        } else {
          ++it;
        }
      }
      if (root[section] && root[section]["kind"])
        Merge(mine, &by_kind[section][root[section]["kind"].as<std::string>()]);
    }
    Merge(r, &everything);
  }
  nlohmann::json s = ObjectSchema(everything, "");
  for (const std::string& section : sections) {
    nlohmann::json branches = nlohmann::json::array(), kinds = nlohmann::json::array();
    for (const auto& [kind, records] : by_kind[section]) {
      branches.push_back({{"if", {{"properties", {{"kind", {{"const", kind}}}}}}},
                          {"then", ObjectSchema(records, section + ".")}});
      kinds.push_back(kind);
    }
    s["properties"][section] = {{"type", "object"},
                                {"required", {"kind"}},
                                {"properties", {{"kind", {{"enum", kinds}}}}},
                                {"allOf", branches}};
  }
  s["$schema"] = "http://json-schema.org/draft-07/schema#";
  s["$id"] = "https://magpend.invalid/schemas/spec.schema.json";
  s["title"] = "magpend experiment spec";
  s["description"] =
      "A spec of magpend (docs/guide.md, docs/specs.md), as its reader asks for keys: numbers may "
      "be expressions "
      "such as pi/6. Generated by `magpend schema`; do not edit.";
  return s;
}

namespace {

nlohmann::json ResultSchemaCommon() {
  const nlohmann::json text = {{"type", "string"}};
  const nlohmann::json list = {{"type", "array"}};
  return {
      {"$schema", "http://json-schema.org/draft-07/schema#"},
      {"$id", "https://magpend.invalid/schemas/result.schema.json"},
      {"title", "magpend result.json"},
      {"description",
       "What every result.json of `magpend run` holds. Generated by `magpend "
       "schema`; do not edit."},
      {"type", "object"},
      {"required",
       {"schema", "id", "profile", "title", "paper_figure", "caption", "note", "status", "message",
        "claims", "tables", "figures", "provenance"}},
      {"properties",
       {{"schema", {{"const", "magpend-result/1"}}},
        {"id", {{"type", "string"}, {"pattern", "^[a-z0-9_-]+$"}}},
        {"profile", {{"enum", {"full", "quick"}}}},
        {"title", text},
        {"paper_figure", text},
        {"caption", text},
        {"note", text},
        {"model", text},
        {"status", {{"enum", {"ok", "failed"}}}},
        {"message", text},
        {"stages", list},
        {"claims",
         {{"type", "array"},
          {"items",
           {{"type", "object"},
            {"required", {"claim", "verdict"}},
            {"properties",
             {{"claim", {{"type", "integer"}, {"minimum", 1}, {"maximum", 12}}},
              {"verdict", text},
              {"model", {{"enum", {"1", "2"}}}}}}}}}},
        {"tables",
         {{"type", "array"},
          {"items",
           {{"type", "object"},
            {"required", {"name", "file", "columns", "rows"}},
            {"properties",
             {{"name", text},
              {"file", {{"type", "string"}, {"pattern", "^data/[^/]+\\.csv$"}}},
              {"columns", {{"type", "array"}, {"items", text}}},
              {"rows", {{"type", "integer"}, {"minimum", 0}}}}}}}}},
        {"figures", {{"type", "array"}, {"items", text}}},
        {"figure_lint", list},
        {"analysis",
         {{"type", "object"}, {"required", {"kind", "summary"}}, {"properties", {{"kind", text}}}}},
        {"provenance",
         {{"type", "object"},
          {"required", {"magpend_version", "git_revision", "run_time_s"}},
          {"properties", {{"run_time_s", {{"type", "number"}, {"minimum", 0}}}}}}}}}};
}

}  // namespace

nlohmann::json ResultSchema() {
  nlohmann::json schema = ResultSchemaCommon();
  // A successful run's summary, by its kind: `if` the status is ok and the kind K, `then` the
  // summary is K's (pipeline/kinds/registry: SummarySchemas).
  nlohmann::json& defs = schema["definitions"];
  nlohmann::json& all = schema["allOf"];
  for (const auto& [kind, summary] : SummarySchemas()) {
    defs["summary_" + kind] = summary;
    const nlohmann::json is_kind = {
        {"required", {"status", "analysis"}},
        {"properties",
         {{"status", {{"const", "ok"}}},
          {"analysis", {{"properties", {{"kind", {{"const", kind}}}}}}}}}};
    const nlohmann::json summary_is = {
        {"properties",
         {{"analysis",
           {{"properties", {{"summary", {{"$ref", "#/definitions/summary_" + kind}}}}}}}}}};
    all.push_back({{"if", is_kind}, {"then", summary_is}});
  }
  return schema;
}

nlohmann::json ManifestSchema() {
  const nlohmann::json text = {{"type", "string"}};
  const nlohmann::json sha = {{"type", "string"}, {"pattern", "^[0-9a-f]{64}$"}};
  return {
      {"$schema", "http://json-schema.org/draft-07/schema#"},
      {"$id", "https://magpend.invalid/schemas/manifest.schema.json"},
      {"title", "magpend report manifest.json"},
      {"description",
       "Every file of a report with its hash, size, producer and inputs. "
       "Generated by `magpend schema`; do not edit."},
      {"type", "object"},
      {"required",
       {"schema", "magpend_version", "git_revision", "profile", "experiments", "failed", "files"}},
      {"properties",
       {{"schema", {{"const", "magpend-manifest/1"}}},
        {"magpend_version", text},
        {"git_revision", text},
        {"profile", {{"enum", {"full", "quick"}}}},
        {"experiments", {{"type", "integer"}, {"minimum", 0}}},
        {"failed", {{"type", "integer"}, {"minimum", 0}}},
        {"files",
         {{"type", "array"},
          {"items",
           {{"type", "object"},
            {"required", {"path", "sha256", "bytes", "producer", "inputs"}},
            {"properties",
             {{"path", text},
              {"sha256", sha},
              {"content_sha256", sha},
              {"bytes", {{"type", "integer"}, {"minimum", 0}}},
              {"producer", text},
              {"inputs", {{"type", "array"}, {"items", text}}}}}}}}}}}};
}

}  // namespace magpend
