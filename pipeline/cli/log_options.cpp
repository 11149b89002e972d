// log_options.cpp: the log-format options of `fit` and `identify` (log_options.hpp).
#include "pipeline/cli/log_options.hpp"

#include <cmath>
#include <utility>

#include "core/io/format.hpp"
#include "pipeline/cli/commands.hpp"
#include "pipeline/kinds/log_source.hpp"

namespace magpend::cli {
namespace {

// A foreign CSV/TSV/text log's format (TableLogFormat; docs/logs.md).
void AddTableOptions(CLI::App* sub, TableLogFormat* t) {
  sub->add_option("--time-column", t->time,
                  "table: the time column, by header name or as #k (the k-th, from 1)");
  sub->add_option("--angle-column", t->angle, "table: the angle column, by name or as #k");
  sub->add_option("--current-1-column", t->current_1, "table: coil 1 current column (A)");
  sub->add_option("--current-2-column", t->current_2, "table: coil 2 current column (A)");
  sub->add_option("--angle-unit", t->angle_unit, "table: counts, deg or rad")
      ->check(CLI::IsMember({"counts", "deg", "rad"}))
      ->capture_default_str();
  sub->add_option("--time-unit", t->time_unit, "table: s or ms")
      ->check(CLI::IsMember({"s", "ms"}))
      ->capture_default_str();
  AddNumber(sub, "--counts-per-rev", &t->counts_per_rev,
            "table: encoder counts per revolution (needed for --angle-unit counts)");
  AddNumber(sub, "--angle-resolution", &t->angle_resolution,
            "table: the angle's step in its unit (default: read from the data)");
  AddNumber(sub, "--sample-rate", &t->sample_rate_hz,
            "table: the sample rate, Hz (needed without --time-column; else checked)");
  sub->add_option("--delimiter", t->delimiter,
                  "table: comma, semicolon, tab or whitespace (default: detected)")
      ->check(CLI::IsMember({"comma", "semicolon", "tab", "whitespace", ",", ";"}));
  sub->add_option("--decimal", t->decimal, "table: point or comma (default: detected)")
      ->check(CLI::IsMember({"point", "comma", ".", ","}));
  sub->add_option("--skip-lines", t->skip_lines, "table: lines to skip at the top")
      ->check(CLI::NonNegativeNumber);
  sub->add_flag("--skip-non-data", t->skip_non_data,
                "table: skip lines that are not data rows (firmware text, blank lines, comments), "
                "noted");
}

}  // namespace

std::vector<std::filesystem::path> CheckedLogFiles(const std::string& option,
                                                   const std::vector<std::string>& files) {
  std::vector<std::filesystem::path> out;
  for (const auto& f : files) {
    if (const std::string why = CheckLogFile(f, false); !why.empty())
      throw CLI::ValidationError(option, why);
    out.emplace_back(f);
  }
  return out;
}

double PositiveOption(const std::string& option, double v) {
  if (!std::isfinite(v) || v <= 0)
    throw CLI::ValidationError(option, FormatNumber(v, 6) + " is not a positive finite number");
  return v;
}

void AddLogFormatOptions(CLI::App* sub, LvmChannels* lvm, TableLogFormat* table) {
  sub->add_option("--lvm-angle", lvm->angle,
                  "LVM: the angle channel, by name or as #k (the k-th channel, from 1)");
  sub->add_option("--lvm-angle-unit", lvm->angle_unit, "LVM: counts, deg or rad")
      ->check(CLI::IsMember({"counts", "deg", "rad"}))
      ->capture_default_str();
  sub->add_option("--lvm-current-1", lvm->current_1,
                  "LVM: coil 1 current channel (A), by name or as #k");
  sub->add_option("--lvm-current-2", lvm->current_2,
                  "LVM: coil 2 current channel (A), by name or as #k");
  sub->add_option("--lvm-encoding", lvm->encoding,
                  "LVM: the channel names' encoding: utf-8, windows-1250 (Central Europe) or "
                  "windows-1252 (Western Europe)")
      ->check(CLI::IsMember({"utf-8", "windows-1250", "windows-1252"}))
      ->capture_default_str();
  sub->add_option("--lvm-segment", lvm->segment,
                  "LVM: the data segment to read (1, 2, ...; 0: all, concatenated)")
      ->capture_default_str();
  AddNumber(sub, "--lvm-counts-per-rev", &lvm->counts_per_rev, "LVM: encoder counts per revolution")
      ->capture_default_str();
  AddTableOptions(sub, table);
}

void CheckLogFormat(LvmChannels* lvm, TableLogFormat* table) {
  PositiveOption("--lvm-counts-per-rev", lvm->counts_per_rev);
  // The delimiter and decimal separator as characters, too.
  if (table->delimiter == ",") table->delimiter = "comma";
  if (table->delimiter == ";") table->delimiter = "semicolon";
  if (table->decimal == ".") table->decimal = "point";
  if (table->decimal == ",") table->decimal = "comma";
  for (const auto& [option, v] : {std::pair{"--counts-per-rev", table->counts_per_rev},
                                  std::pair{"--angle-resolution", table->angle_resolution},
                                  std::pair{"--sample-rate", table->sample_rate_hz}})
    if (v != 0) PositiveOption(option, v);
  if (table->delimiter == "comma" && table->decimal == "comma")
    throw CLI::ValidationError("--decimal",
                               "comma with --delimiter comma is ambiguous ('1,5': one number or "
                               "two?)");
}

}  // namespace magpend::cli
