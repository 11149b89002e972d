#include "pipeline/spec/yaml_reader.hpp"

#include <cmath>
#include <sstream>

#include "core/model/expression.hpp"

namespace magpend::spec_detail {

void Diagnostics::Add(const YAML::Mark& mark, const std::string& key_path,
                      const std::string& message) {
  Diagnostic d;
  d.file = file_;
  d.line = mark.line >= 0 ? mark.line + 1 : 0;
  d.column = mark.column >= 0 ? mark.column + 1 : 0;
  d.key_path = key_path;
  d.message = message;
  list_.push_back(std::move(d));
}

MapReader::MapReader(YAML::Node node, std::string path, Diagnostics* diag)
    : node_(std::move(node)), path_(std::move(path)), diag_(diag) {
  if (!node_.IsDefined() || node_.IsNull()) {
    node_ = YAML::Node(YAML::NodeType::Undefined);
    return;
  }
  mark_ = node_.Mark();
  if (!node_.IsMap()) {
    diag_->Add(mark_, path_, "expected a mapping of keys to values");
    node_ = YAML::Node(YAML::NodeType::Undefined);
    return;
  }
  std::set<std::string> seen;
  for (const auto& kv : node_) {
    const std::string key = kv.first.Scalar();
    if (!seen.insert(key).second) diag_->Add(kv.first.Mark(), KeyPath(key), "duplicate key");
  }
}

bool MapReader::Has(const std::string& key) const {
  return node_.IsDefined() && node_[key].IsDefined();
}

YAML::Node MapReader::TakeNode(const std::string& key) {
  known_.insert(key);
  if (!node_.IsDefined()) return YAML::Node(YAML::NodeType::Undefined);
  YAML::Node n = node_[key];
  if (n.IsDefined()) consumed_.insert(key);
  return n;
}

void MapReader::Error(const std::string& key, const std::string& message) {
  YAML::Mark m = mark_;
  if (node_.IsDefined() && node_[key].IsDefined()) m = node_[key].Mark();
  diag_->Add(m, KeyPath(key), message);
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
                                                Range range) {
  if (!n.IsScalar()) {
    diag_->Add(n.Mark(), key_path, "expected a number");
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
  if (!n.IsDefined()) return std::nullopt;
  return NumberFromNode(n, KeyPath(key), range);
}

double MapReader::TakeNumber(const std::string& key, double fallback, Range range) {
  return TakeNumber(key, range).value_or(fallback);
}

std::optional<double> MapReader::RequireNumber(const std::string& key, Range range) {
  if (!Has(key)) {
    TakeNode(key);
    Error(key, "required number is missing");
    return std::nullopt;
  }
  return TakeNumber(key, range);
}

std::optional<long> MapReader::TakeInteger(const std::string& key, long min, long max) {
  const YAML::Node n = TakeNode(key);
  if (!n.IsDefined()) return std::nullopt;
  const auto v =
      NumberFromNode(n, KeyPath(key), {static_cast<double>(min), static_cast<double>(max)});
  if (!v) return std::nullopt;
  if (*v != std::floor(*v)) {
    diag_->Add(n.Mark(), KeyPath(key), "expected an integer, got " + n.Scalar());
    return std::nullopt;
  }
  return static_cast<long>(*v);
}

std::optional<std::string> MapReader::TakeString(const std::string& key) {
  const YAML::Node n = TakeNode(key);
  if (!n.IsDefined()) return std::nullopt;
  if (!n.IsScalar()) {
    diag_->Add(n.Mark(), KeyPath(key), "expected a string");
    return std::nullopt;
  }
  return n.Scalar();
}

std::optional<std::string> MapReader::RequireString(const std::string& key) {
  if (!Has(key)) {
    TakeNode(key);
    Error(key, "required string is missing");
    return std::nullopt;
  }
  return TakeString(key);
}

std::optional<bool> MapReader::TakeBool(const std::string& key) {
  const auto s = TakeString(key);
  if (!s) return std::nullopt;
  if (*s == "true") return true;
  if (*s == "false") return false;
  Error(key, "expected true or false, got '" + *s + "'");
  return std::nullopt;
}

std::optional<std::string> MapReader::TakeChoice(const std::string& key,
                                                 const std::vector<std::string>& choices) {
  const auto s = TakeString(key);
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

std::optional<std::vector<double>> MapReader::TakeNumberList(const std::string& key,
                                                             std::size_t size) {
  const YAML::Node n = TakeNode(key);
  if (!n.IsDefined()) return std::nullopt;
  if (!n.IsSequence() || (size && n.size() != size)) {
    diag_->Add(n.Mark(), KeyPath(key),
               size ? "expected a list of " + std::to_string(size) + " numbers"
                    : "expected a list of numbers");
    return std::nullopt;
  }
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

std::optional<std::vector<std::string>> MapReader::TakeStringList(const std::string& key) {
  const YAML::Node n = TakeNode(key);
  if (!n.IsDefined()) return std::nullopt;
  if (!n.IsSequence()) {
    diag_->Add(n.Mark(), KeyPath(key), "expected a list of strings");
    return std::nullopt;
  }
  std::vector<std::string> out;
  for (std::size_t k = 0; k < n.size(); ++k) {
    if (!n[k].IsScalar()) {
      diag_->Add(n[k].Mark(), KeyPath(key) + "[" + std::to_string(k) + "]", "expected a string");
      return std::nullopt;
    }
    out.push_back(n[k].Scalar());
  }
  return out;
}

MapReader MapReader::TakeMap(const std::string& key) {
  return MapReader(TakeNode(key), KeyPath(key), diag_);
}

void MapReader::Finish() {
  if (!node_.IsDefined()) return;
  const std::vector<std::string> known(known_.begin(), known_.end());
  for (const auto& kv : node_) {
    const std::string key = kv.first.Scalar();
    if (consumed_.count(key)) continue;
    std::string msg = "unknown key '" + key + "'";
    const std::string hint = DidYouMean(key, known);
    if (!hint.empty()) msg += " (did you mean '" + hint + "'?)";
    diag_->Add(kv.first.Mark(), KeyPath(key), msg);
  }
}

}  // namespace magpend::spec_detail
