#include "pipeline/spec/spec_docs.hpp"

#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "pipeline/kinds/registry.hpp"
#include "pipeline/spec/schema.hpp"
#include "pipeline/spec/spec.hpp"

namespace magpend {
namespace {

using nlohmann::json;

std::string Number(const json& v) {
  std::ostringstream s;
  s << v.get<double>();
  return s.str();
}

// `text` as inline code. (Built by append: GCC 12 warns, wrongly, of an overlap for "`" + x.)
std::string Code(const std::string& text) { return std::string("`").append(text).append("`"); }

// The items with `sep` between them.
std::string Join(const std::vector<std::string>& items, const std::string& sep) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) out.append(sep);
    out.append(items[i]);
  }
  return out;
}

// What a leaf's value is, in words.
std::string ValueText(const json& node) {
  if (node.contains("enum")) return "one of the choices";
  if (!node.contains("type")) return "read by its own rules (see the guide)";
  const json& t = node["type"];
  const std::string first = t.is_array() ? t[0].get<std::string>() : t.get<std::string>();
  if (first == "number") return "number or expression";
  if (first == "integer") return "integer";
  if (first == "string") return "text";
  if (first == "boolean") return "true or false";
  if (first == "object") return "mapping";
  if (first == "array") {
    const json items = node.value("items", json::object());
    std::string of = ValueText(items);
    if (node.contains("maxItems") && node["minItems"] == node["maxItems"])
      return "list of " + std::to_string(node["maxItems"].get<int>()) + " × " + of;
    return "list of " + of;
  }
  return first;
}

// Bounds and choices of a leaf ("> 0", "≤ 1000 bytes", "`rk4`, `dopri5`").
std::string BoundsText(const json& node) {
  const json& n =
      node.value("type", json()) == "array" ? node.value("items", json::object()) : node;
  std::vector<std::string> parts;
  if (n.contains("enum")) {
    std::vector<std::string> c;
    for (const json& v : n["enum"])
      if (v.is_string()) c.push_back(Code(v.get<std::string>()));  // not 1 beside "1"
    parts.push_back(Join(c, ", "));
  }
  if (n.contains("minimum")) parts.push_back("≥ " + Number(n["minimum"]));
  if (n.contains("exclusiveMinimum")) parts.push_back("> " + Number(n["exclusiveMinimum"]));
  if (n.contains("maximum")) parts.push_back("≤ " + Number(n["maximum"]));
  if (n.contains("maxLength"))
    parts.push_back("at most " + std::to_string(n["maxLength"].get<long>()) + " bytes");
  return Join(parts, "; ");
}

// The object schema inside a node, when it has one (a mapping, a list of mappings, or a key that
// takes a mapping or a plain value).
const json* ObjectOf(const json& node) {
  if (node.contains("properties")) return &node;
  if (node.value("type", json()) == "array" && node.contains("items") &&
      node["items"].contains("properties"))
    return &node["items"];
  if (node.contains("anyOf"))
    for (const json& a : node["anyOf"])
      if (a.contains("properties")) return &a;
  return nullptr;
}

void Rows(const json& object, const std::string& prefix, std::string* out) {
  std::vector<std::string> required;
  for (const json& r : object.value("required", json::array())) required.push_back(r);
  for (const auto& [key, node] : object["properties"].items()) {
    if (key == "kind" && (prefix == "analysis." || prefix == "drive."))
      continue;  // the section's own heading names it
    const bool req = std::find(required.begin(), required.end(), key) != required.end();
    const json* inner = ObjectOf(node);
    const bool list = node.value("type", json()) == "array" && inner != nullptr;
    std::string value = inner == nullptr         ? ValueText(node)
                        : list                   ? "list of mappings"
                        : node.contains("anyOf") ? "mapping, or a value (see the guide)"
                                                 : "mapping";
    *out += "| `" + prefix + key + "` | " + value + " | " +
            (inner == nullptr ? BoundsText(node) : "") + " | " + (req ? "yes" : "") + " |\n";
    if (inner != nullptr) Rows(*inner, prefix + key + (list ? "[]." : "."), out);
  }
}

std::string KeyTable(const json& object, const std::string& prefix) {
  std::string out = "| key | value | bounds or choices | required |\n|---|---|---|---|\n";
  Rows(object, prefix, &out);
  return out;
}

// The branch of `section` ("analysis", "drive") for `kind` in the spec schema.
const json* Branch(const json& schema, const std::string& section, const std::string& kind) {
  for (const json& b : schema["properties"][section]["allOf"])
    if (b["if"]["properties"]["kind"]["const"] == kind) return &b["then"];
  return nullptr;
}

std::string DriveText(DriveNeed d) {
  switch (d) {
    case DriveNeed::kConstant:
      return "constant currents (`drive.kind: constant`)";
    case DriveNeed::kSine:
      return "a sinusoidal drive (`drive.kind: sine`)";
    case DriveNeed::kFromLogs:
      return "the one in its logs (a `drive` section is optional)";
    case DriveNeed::kAny:
      break;
  }
  return "constant or sine";
}

std::string KindSection(const json& schema, const std::string& name) {
  const KindInfo& k = *FindKind(name);
  std::string summary = k.summary;
  if (!summary.empty() && summary[0] >= 'a' && summary[0] <= 'z') summary[0] -= 'a' - 'A';
  std::string out = "### `" + name + "`\n\n" + summary + ".\n\n";
  out += "- Drive: " + DriveText(k.drive) + ".\n";
  std::vector<std::string> figures, claims;
  for (const char* f : k.figures) figures.push_back(Code(f));
  for (int c : k.claims) claims.push_back(std::to_string(c));
  out += "- Figures (`render.figure`; the first is the default): " +
         (figures.empty() ? std::string("none") : Join(figures, ", ")) + ".\n";
  out += "- Claims it can decide (docs/model.md §5): " +
         (claims.empty() ? std::string("none") : Join(claims, ", ")) + ".\n";
  const ExperimentSpec sample = ParseSpec("id: sample\n" + std::string(k.sample), "sample.yaml");
  out += "- Tables (`outputs.tables`; * written unless the spec names others):\n";
  for (const TableSchema& t : AnalysisTables(sample.analysis)) {
    const std::string cols = Join(t.columns, ", ");
    out += "  - `" + t.name + "`" + (t.by_default ? "*" : "") + ": " + t.description + " (" + cols +
           ")\n";
  }
  out += "\nThe smallest spec:\n\n```yaml\nid: my_" + name + "\n" + k.sample + "```\n\n";
  if (const json* b = Branch(schema, "analysis", name)) out += KeyTable(*b, "analysis.");
  return out + "\n";
}

}  // namespace

std::string SpecReferenceMarkdown() {
  const json schema = SpecSchema();
  std::string out =
      "# Spec reference\n\n"
      "Every key of an experiment spec, as the spec reader asks for it. Generated by `magpend\n"
      "schema --out schemas --docs docs/specs.md` from the reader itself and the analysis kinds'\n"
      "descriptors (the same records as `schemas/spec.schema.json`): do not edit it by hand; a\n"
      "test fails while it is not current. How to write a spec, what the keys mean and how they\n"
      "combine is in [the guide](guide.md).\n\n"
      "Numbers may be expressions (`pi/6`, `2*0.35`, `1e-3`). A key marked required must be\n"
      "there; every other key has a default. A key that is not listed is an error, reported with\n"
      "the file, the line and a suggestion.\n\n"
      "## Top level\n\n";
  json top = schema;
  top["properties"].erase("analysis");
  top["properties"].erase("drive");
  out += KeyTable(top, "");
  out += "\n## Drives (`drive`)\n\n";
  for (const json& kind : schema["properties"]["drive"]["properties"]["kind"]["enum"]) {
    const std::string k = kind.get<std::string>();
    out += "### `drive.kind: " + k + "`\n\n";
    if (const json* b = Branch(schema, "drive", k)) out += KeyTable(*b, "drive.");
    out += "\n";
  }
  out += "## Analysis kinds (`analysis`)\n\n";
  for (const std::string& k : AnalysisKindNames()) out += "- [`" + k + "`](#" + k + ")\n";
  out += "\n";
  for (const std::string& k : AnalysisKindNames()) out += KindSection(schema, k);
  while (out.size() > 1 && out[out.size() - 1] == '\n' && out[out.size() - 2] == '\n')
    out.pop_back();
  return out;
}

}  // namespace magpend
