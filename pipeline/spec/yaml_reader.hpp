// yaml_reader.hpp: strict, position-aware reading of YAML maps (private to spec/).
//
// MapReader wraps one YAML mapping. Every Take*() call records the key as known (present or not)
// and as consumed (when present); Finish() turns every key that was never taken into a diagnostic,
// with a did-you-mean among the known keys. Type and range problems become diagnostics too, so one
// pass reports everything that is wrong with a file. Positions come from yaml-cpp's Mark (0-based,
// reported 1-based).
#pragma once

#include <optional>
#include <set>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "pipeline/spec/spec.hpp"

namespace magpend::spec_detail {

class Diagnostics {
 public:
  explicit Diagnostics(std::string file) : file_(std::move(file)) {}
  void Add(const YAML::Mark& mark, const std::string& key_path, const std::string& message);
  [[nodiscard]] bool empty() const { return list_.empty(); }
  [[nodiscard]] std::vector<Diagnostic> Take() { return std::move(list_); }

 private:
  std::string file_;
  std::vector<Diagnostic> list_;
};

struct Range {
  double min = -1e300;
  double max = 1e300;
  bool min_exclusive = false;
};

class MapReader {
 public:
  // `node` may be undefined (an absent optional section): then every Take returns the default.
  MapReader(YAML::Node node, std::string path, Diagnostics* diag);

  [[nodiscard]] bool Has(const std::string& key) const;
  // The raw node for `key` (marks it consumed), or an undefined node.
  YAML::Node TakeNode(const std::string& key);
  std::optional<double> TakeNumber(const std::string& key, Range range = {});
  double TakeNumber(const std::string& key, double fallback, Range range = {});
  std::optional<double> RequireNumber(const std::string& key, Range range = {});
  std::optional<long> TakeInteger(const std::string& key, long min, long max);
  std::optional<std::string> TakeString(const std::string& key);
  std::optional<std::string> RequireString(const std::string& key);
  std::optional<bool> TakeBool(const std::string& key);
  // A string that must be one of `choices`.
  std::optional<std::string> TakeChoice(const std::string& key,
                                        const std::vector<std::string>& choices);
  // A list of numbers of exactly `size` elements (size 0: any length).
  std::optional<std::vector<double>> TakeNumberList(const std::string& key, std::size_t size);
  std::optional<std::vector<std::string>> TakeStringList(const std::string& key);
  // A nested map; an absent key gives a reader over an undefined node.
  MapReader TakeMap(const std::string& key);

  // Reports every key present but never taken.
  void Finish();

  [[nodiscard]] const std::string& path() const { return path_; }
  // False for an absent or null section.
  [[nodiscard]] bool present() const { return node_.IsDefined(); }
  [[nodiscard]] YAML::Mark mark() const { return mark_; }
  [[nodiscard]] Diagnostics* diagnostics() const { return diag_; }
  // Reports a problem about `key` (at its value's position, or the map's when absent).
  void Error(const std::string& key, const std::string& message);
  // Parses a scalar as a number expression; reports and returns nullopt on failure.
  std::optional<double> NumberFromNode(const YAML::Node& n, const std::string& key_path,
                                       Range range);

 private:
  std::string KeyPath(const std::string& key) const {
    return path_.empty() ? key : path_ + "." + key;
  }

  YAML::Node node_;
  std::string path_;
  Diagnostics* diag_;
  YAML::Mark mark_;
  std::set<std::string> known_, consumed_;
};

}  // namespace magpend::spec_detail
