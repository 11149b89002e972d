#include "pipeline/spec/yaml_reader.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/model/expression.hpp"

namespace magpend::spec_detail {

void Diagnostics::Add(const YAML::Mark& mark, const std::string& key_path,
                      const std::string& message) {
  if (list_.size() >= kMaxDiagnostics) {
    ++dropped_;
    return;
  }
  Diagnostic d;
  d.file = file_;
  d.line = mark.line >= 0 ? mark.line + 1 : 0;
  d.column = mark.column >= 0 ? mark.column + 1 : 0;
  d.key_path = key_path;
  d.message = message;
  list_.push_back(std::move(d));
}

std::vector<Diagnostic> Diagnostics::Take() {
  if (dropped_ > 0) {
    Diagnostic d;
    d.file = file_;
    d.message = "and " + std::to_string(dropped_) + " more problems (only the first " +
                std::to_string(kMaxDiagnostics) + " are listed)";
    list_.push_back(std::move(d));
    dropped_ = 0;
  }
  return std::move(list_);
}

namespace {

// What a node is, for "expected a number, got …".
std::string Got(const YAML::Node& n) {
  if (n.IsNull()) return "an empty value (null)";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a mapping";
  const std::string& v = n.Scalar();
  return "'" + (v.size() > 60 ? v.substr(0, 60) + "…" : v) + "'";
}

thread_local KeyRecords* recording = nullptr;

}  // namespace

SchemaRecording::SchemaRecording(KeyRecords* into) { recording = into; }
SchemaRecording::~SchemaRecording() { recording = nullptr; }

void MapReader::Record(const std::string& key, KeyRecord r) const {
  if (recording == nullptr) return;
  // List items by their place in the list: "logs[3]" is "logs[]".
  std::string path;
  const std::string full = KeyPath(key);
  for (std::size_t i = 0; i < full.size(); ++i) {
    if (full[i] == '[') {
      path += "[]";
      i = full.find(']', i);
      if (i == std::string::npos) break;
    } else {
      path += full[i];
    }
  }
  KeyRecord& slot = (*recording)[path];
  if (r.type == "any" && !slot.type.empty()) return;  // a typed Take said more
  r.required = r.required || slot.required;
  slot = std::move(r);
}

MapReader::MapReader(YAML::Node node, std::string path, Diagnostics* diag, YAML::Mark null_mark)
    : node_(std::move(node)), path_(std::move(path)), diag_(diag) {
  if (!node_.IsDefined()) {
    // An absent section: its problems (a required key missing) are reported at the parent's
    // position, which TakeMap passes.
    if (!null_mark.is_null()) mark_ = null_mark;
    node_.reset(YAML::Node(YAML::NodeType::Undefined));
    return;
  }
  if (node_.IsNull()) {
    diag_->Add(!null_mark.is_null() ? null_mark : node_.Mark(), path_,
               "expected a mapping of keys to values, got an empty value (null); remove the key "
               "for the defaults");
    node_.reset(YAML::Node(YAML::NodeType::Undefined));
    return;
  }
  mark_ = node_.Mark();
  if (!node_.IsMap()) {
    diag_->Add(mark_, path_, "expected a mapping of keys to values, got " + Got(node_));
    node_.reset(YAML::Node(YAML::NodeType::Undefined));
    return;
  }
  std::set<std::string> seen;
  for (const auto& kv : node_) {
    if (!kv.first.IsScalar()) {
      diag_->Add(kv.first.Mark(), path_, "a key must be a plain name, got " + Got(kv.first));
      continue;
    }
    const std::string key = kv.first.Scalar();
    if (!seen.insert(key).second) diag_->Add(kv.first.Mark(), KeyPath(key), "duplicate key");
  }
}

YAML::Mark MapReader::MarkOf(const std::string& key) const {
  if (!node_.IsDefined()) return mark_;
  for (const auto& kv : node_) {
    if (!kv.first.IsScalar() || kv.first.Scalar() != key) continue;
    return kv.second.IsNull() ? kv.first.Mark() : kv.second.Mark();
  }
  return mark_;
}

bool MapReader::Has(const std::string& key) const {
  return node_.IsDefined() && node_[key].IsDefined();
}

YAML::Node MapReader::TakeNode(const std::string& key) {
  known_.insert(key);
  Record(key, {.type = "any"});
  if (!node_.IsDefined()) return YAML::Node(YAML::NodeType::Undefined);
  YAML::Node n = node_[key];
  if (n.IsDefined()) consumed_.insert(key);
  return n;
}

void MapReader::Error(const std::string& key, const std::string& message) {
  diag_->Add(MarkOf(key), KeyPath(key), message);
}

static std::string FormatRange(const std::string& key, double v, const Range& r) {
  std::ostringstream ss;
  ss << v << " violates ";
  const bool has_min = r.min > -1e300, has_max = r.max < 1e300;
  if (has_min) ss << r.min << (r.min_exclusive ? " < " : " <= ");
  ss << key;
  if (has_max) ss << " <= " << r.max;
  return ss.str();
}

std::optional<double> MapReader::NumberFromNode(const YAML::Node& n, const std::string& key_path,
                                                Range range, std::optional<YAML::Mark> at) {
  if (!n.IsScalar()) {
    diag_->Add(n.IsNull() && at ? *at : n.Mark(), key_path, "expected a number, got " + Got(n));
    return std::nullopt;
  }
  double v = 0;
  try {
    v = EvaluateExpression(n.Scalar());
  } catch (const ExpressionError& e) {
    diag_->Add(n.Mark(), key_path, std::string("expected a number: ") + e.what());
    return std::nullopt;
  }
  const bool low = range.min_exclusive ? v <= range.min : v < range.min;
  if (low || v > range.max) {
    const std::string leaf = key_path.substr(key_path.rfind('.') + 1);
    diag_->Add(n.Mark(), key_path, FormatRange(leaf, v, range));
    return std::nullopt;
  }
  return v;
}

std::optional<double> MapReader::TakeNumber(const std::string& key, Range range) {
  const YAML::Node n = TakeNode(key);
  Record(
      key,
      {.type = "number", .min = range.min, .max = range.max, .min_exclusive = range.min_exclusive});
  if (!n.IsDefined()) return std::nullopt;
  return NumberFromNode(n, KeyPath(key), range, MarkOf(key));
}

double MapReader::TakeNumber(const std::string& key, double fallback, Range range) {
  return TakeNumber(key, range).value_or(fallback);
}

std::optional<double> MapReader::RequireNumber(const std::string& key, Range range) {
  Record(key, {.type = "number",
               .min = range.min,
               .max = range.max,
               .min_exclusive = range.min_exclusive,
               .required = true});
  if (!Has(key)) {
    TakeNode(key);
    Error(key, "required number is missing");
    return std::nullopt;
  }
  return TakeNumber(key, range);
}

// An integer in [min, max]: the range is checked on the double before the conversion, so no
// value outside `long` (or the caller's int) is ever converted.
std::optional<long> MapReader::IntegerFromNode(const YAML::Node& n, const std::string& key_path,
                                               long min, long max, std::optional<YAML::Mark> at) {
  const auto v =
      NumberFromNode(n, key_path, {static_cast<double>(min), static_cast<double>(max)}, at);
  if (!v) return std::nullopt;
  if (*v != std::floor(*v)) {
    diag_->Add(n.Mark(), key_path, "expected an integer, got " + n.Scalar());
    return std::nullopt;
  }
  return static_cast<long>(*v);
}

std::optional<long> MapReader::TakeInteger(const std::string& key, long min, long max) {
  const YAML::Node n = TakeNode(key);
  Record(key,
         {.type = "integer", .min = static_cast<double>(min), .max = static_cast<double>(max)});
  if (!n.IsDefined()) return std::nullopt;
  return IntegerFromNode(n, KeyPath(key), min, max, MarkOf(key));
}

std::optional<std::string> MapReader::TakeString(const std::string& key, std::size_t max_bytes) {
  const YAML::Node n = TakeNode(key);
  Record(key, {.type = "string", .max = static_cast<double>(max_bytes)});
  if (!n.IsDefined()) return std::nullopt;
  if (!n.IsScalar()) {
    Error(key, "expected a string, got " + Got(n));
    return std::nullopt;
  }
  if (n.Scalar().size() > max_bytes) {
    Error(key, "a text of " + std::to_string(n.Scalar().size()) + " bytes is longer than the " +
                   std::to_string(max_bytes) + " allowed");
    return std::nullopt;
  }
  return n.Scalar();
}

std::optional<std::string> MapReader::RequireString(const std::string& key) {
  Record(key, {.type = "string", .max = 1000, .required = true});
  if (!Has(key)) {
    TakeNode(key);
    Error(key, "required string is missing");
    return std::nullopt;
  }
  return TakeString(key);
}

std::optional<bool> MapReader::TakeBool(const std::string& key) {
  const auto s = TakeString(key);
  Record(key, {.type = "boolean"});
  if (!s) return std::nullopt;
  if (*s == "true") return true;
  if (*s == "false") return false;
  Error(key, "expected true or false, got '" + *s + "'");
  return std::nullopt;
}

std::optional<std::string> MapReader::TakeChoice(const std::string& key,
                                                 const std::vector<std::string>& choices) {
  const auto s = TakeString(key);
  Record(key, {.type = "choice", .choices = choices});
  if (!s) return std::nullopt;
  for (const auto& c : choices)
    if (c == *s) return s;
  std::string list;
  for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
  std::string msg = "'" + *s + "' is not one of: " + list;
  const std::string hint = DidYouMean(*s, choices);
  if (!hint.empty()) msg += " (did you mean '" + hint + "'?)";
  Error(key, msg);
  return std::nullopt;
}

// A list node under `key`, non-empty (and of `size` elements when size > 0); reports otherwise.
YAML::Node MapReader::TakeList(const std::string& key, std::size_t size, const std::string& of) {
  const YAML::Node n = TakeNode(key);
  if (!n.IsDefined()) return n;
  const std::string want =
      size ? "expected a list of " + std::to_string(size) + " " + of : "expected a list of " + of;
  if (!n.IsSequence()) {
    Error(key, want + ", got " + Got(n));
    return YAML::Node(YAML::NodeType::Undefined);
  }
  if (n.size() == 0) {
    Error(key, want + ", got an empty list");
    return YAML::Node(YAML::NodeType::Undefined);
  }
  if (size && n.size() != size) {
    Error(key, want + ", got " + std::to_string(n.size()));
    return YAML::Node(YAML::NodeType::Undefined);
  }
  return n;
}

std::optional<std::vector<double>> MapReader::TakeNumberList(const std::string& key,
                                                             std::size_t size) {
  const YAML::Node n = TakeList(key, size, "numbers");
  Record(key, {.type = "numbers", .size = size});
  if (!n.IsDefined()) return std::nullopt;
  std::vector<double> out;
  bool ok = true;
  for (std::size_t k = 0; k < n.size(); ++k) {
    const auto v = NumberFromNode(n[k], KeyPath(key) + "[" + std::to_string(k) + "]", {});
    ok = ok && v.has_value();
    out.push_back(v.value_or(0.0));
  }
  if (!ok) return std::nullopt;
  return out;
}

std::optional<std::vector<long>> MapReader::TakeIntegerList(const std::string& key, long min,
                                                            long max, Repeats repeats) {
  const YAML::Node n = TakeList(key, 0, "integers");
  Record(key,
         {.type = "integers", .min = static_cast<double>(min), .max = static_cast<double>(max)});
  if (!n.IsDefined()) return std::nullopt;
  std::vector<long> out;
  bool ok = true;
  for (std::size_t k = 0; k < n.size(); ++k) {
    const std::string path = KeyPath(key) + "[" + std::to_string(k) + "]";
    const auto v = IntegerFromNode(n[k], path, min, max, std::nullopt);
    if (v && repeats == Repeats::kRefused && std::find(out.begin(), out.end(), *v) != out.end()) {
      diag_->Add(n[k].Mark(), path, std::to_string(*v) + " is listed twice");
      ok = false;
    }
    ok = ok && v.has_value();
    out.push_back(v.value_or(0));
  }
  if (!ok) return std::nullopt;
  return out;
}

std::optional<std::vector<std::string>> MapReader::TakeStringList(const std::string& key,
                                                                  Repeats repeats) {
  const YAML::Node n = TakeList(key, 0, "strings");
  Record(key, {.type = "strings"});
  if (!n.IsDefined()) return std::nullopt;
  std::vector<std::string> out;
  for (std::size_t k = 0; k < n.size(); ++k) {
    const std::string path = KeyPath(key) + "[" + std::to_string(k) + "]";
    if (!n[k].IsScalar()) {
      diag_->Add(n[k].Mark(), path, "expected a string, got " + Got(n[k]));
      return std::nullopt;
    }
    if (repeats == Repeats::kRefused &&
        std::find(out.begin(), out.end(), n[k].Scalar()) != out.end()) {
      diag_->Add(n[k].Mark(), path, "'" + n[k].Scalar() + "' is listed twice");
      return std::nullopt;
    }
    out.push_back(n[k].Scalar());
  }
  return out;
}

MapReader MapReader::TakeMap(const std::string& key) {
  Record(key, {.type = "map"});
  return MapReader(TakeNode(key), KeyPath(key), diag_, MarkOf(key));
}

void MapReader::Finish() {
  if (!node_.IsDefined()) return;
  const std::vector<std::string> known(known_.begin(), known_.end());
  for (const auto& kv : node_) {
    if (!kv.first.IsScalar()) continue;  // reported by the constructor
    const std::string key = kv.first.Scalar();
    if (consumed_.count(key)) continue;
    std::string msg = "unknown key '" + key + "'";
    const std::string hint = DidYouMean(key, known);
    if (!hint.empty()) msg += " (did you mean '" + hint + "'?)";
    diag_->Add(kv.first.Mark(), KeyPath(key), msg);
  }
}

}  // namespace magpend::spec_detail
