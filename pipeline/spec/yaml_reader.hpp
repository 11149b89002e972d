// yaml_reader.hpp: strict, position-aware reading of YAML maps (private to spec/).
//
// MapReader wraps one YAML mapping. Every Take*() call records the key as known (present or not)
// and as consumed (when present); Finish() turns every key that was never taken into a diagnostic,
// with a did-you-mean among the known keys. Type and range problems become diagnostics too, so one
// pass reports everything that is wrong with a file. Positions come from yaml-cpp's Mark (0-based,
// reported 1-based); a problem with an empty (null) value is reported at its key.
//
// Nothing is accepted by omission: a section or value given as null (`drive:` with nothing, `~`)
// is an error, not the default; a list is never empty, and the lists of names (free parameters,
// tables, formats, …) never name a thing twice.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include "pipeline/spec/spec.hpp"

namespace magpend::spec_detail {

// The diagnostics of one file. At most kMaxDiagnostics are kept (a hostile file can have a
// million unknown keys); Take() then ends with one saying how many more there were.
class Diagnostics {
 public:
  static constexpr std::size_t kMaxDiagnostics = 100;
  explicit Diagnostics(std::string file) : file_(std::move(file)) {}
  void Add(const YAML::Mark& mark, const std::string& key_path, const std::string& message);
  [[nodiscard]] bool empty() const { return list_.empty(); }
  [[nodiscard]] std::vector<Diagnostic> Take();
  [[nodiscard]] const std::string& file() const { return file_; }

 private:
  std::string file_;
  std::vector<Diagnostic> list_;
  std::size_t dropped_ = 0;
};

// Whether a list of names may name one thing twice.
enum class Repeats { kRefused, kAllowed };

struct Range {
  double min = -1e300;
  double max = 1e300;
  bool min_exclusive = false;
};

// What the reader asks of each key, recorded while a SchemaRecording is alive: `magpend schema`
// reads sample specs with one and turns the keys, types, bounds and choices into a JSON Schema,
// so the schema is the reader's own tables, never a second list that can drift.
struct KeyRecord {
  std::string type = "";  // number (an expression), integer, string, boolean, choice, numbers,
                     // integers, strings, map, any
  double min = -1e300, max = 1e300;
  bool min_exclusive = false;
  std::size_t size = 0;  // numbers: the list's length (0: any)
  std::vector<std::string> choices = {};
  bool required = false;
};
// Key paths ("analysis.frequency_hz.from", list items as "analysis.logs[].file") to what they are.
using KeyRecords = std::map<std::string, KeyRecord>;

class SchemaRecording {
 public:
  explicit SchemaRecording(KeyRecords* into);
  ~SchemaRecording();
  SchemaRecording(const SchemaRecording&) = delete;
  SchemaRecording& operator=(const SchemaRecording&) = delete;
};

class MapReader {
 public:
  // `node` may be undefined (an absent optional section): then every Take returns the default. A
  // null node (a key with an empty value) is an error at `null_mark` (its key), then read as
  // absent.
  MapReader(YAML::Node node, std::string path, Diagnostics* diag,
            YAML::Mark null_mark = YAML::Mark::null_mark());

  [[nodiscard]] bool Has(const std::string& key) const;
  // The raw node for `key` (marks it consumed), or an undefined node.
  YAML::Node TakeNode(const std::string& key);
  std::optional<double> TakeNumber(const std::string& key, Range range = {});
  double TakeNumber(const std::string& key, double fallback, Range range = {});
  std::optional<double> RequireNumber(const std::string& key, Range range = {});
  // An integer in [min, max], range-checked before any conversion.
  std::optional<long> TakeInteger(const std::string& key, long min, long max);
  // A string of at most max_bytes (names, labels: 1000; captions and notes ask for more).
  std::optional<std::string> TakeString(const std::string& key, std::size_t max_bytes = 1000);
  std::optional<std::string> RequireString(const std::string& key);
  std::optional<bool> TakeBool(const std::string& key);
  // A string that must be one of `choices`.
  std::optional<std::string> TakeChoice(const std::string& key,
                                        const std::vector<std::string>& choices);
  // A list of numbers of exactly `size` elements (size 0: any length but zero).
  std::optional<std::vector<double>> TakeNumberList(const std::string& key, std::size_t size);
  // A non-empty list of integers, each in [min, max] (checked before conversion).
  std::optional<std::vector<long>> TakeIntegerList(const std::string& key, long min, long max,
                                                   Repeats repeats = Repeats::kRefused);
  // A non-empty list of strings.
  std::optional<std::vector<std::string>> TakeStringList(const std::string& key,
                                                         Repeats repeats = Repeats::kRefused);
  // A nested map; an absent key gives a reader over an undefined node.
  MapReader TakeMap(const std::string& key);

  // Reports every key present but never taken.
  void Finish();

  [[nodiscard]] const std::string& path() const { return path_; }
  // False for an absent or null section.
  [[nodiscard]] bool present() const { return node_.IsDefined(); }
  [[nodiscard]] YAML::Mark mark() const { return mark_; }
  [[nodiscard]] Diagnostics* diagnostics() const { return diag_; }
  // Reports a problem about `key` (at its value's position, its key's when the value is null, or
  // the map's when absent).
  void Error(const std::string& key, const std::string& message);
  // Where `key`'s problems are reported (as Error does).
  [[nodiscard]] YAML::Mark MarkOf(const std::string& key) const;
  // Parses a scalar as a number expression; reports and returns nullopt on failure. `at` is
  // where a null value is reported (default: the node's own mark).
  std::optional<double> NumberFromNode(const YAML::Node& n, const std::string& key_path,
                                       Range range, std::optional<YAML::Mark> at = std::nullopt);

 private:
  std::string KeyPath(const std::string& key) const {
    return path_.empty() ? key : path_ + "." + key;
  }
  std::optional<long> IntegerFromNode(const YAML::Node& n, const std::string& key_path, long min,
                                      long max, std::optional<YAML::Mark> at);
  YAML::Node TakeList(const std::string& key, std::size_t size, const std::string& of);
  void Record(const std::string& key, KeyRecord r) const;

  YAML::Node node_;
  std::string path_;
  Diagnostics* diag_;
  YAML::Mark mark_;
  std::set<std::string> known_, consumed_;
};

}  // namespace magpend::spec_detail
