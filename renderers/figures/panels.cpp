// panels.cpp: the helpers of panels.hpp that the families' panel builders share: numbers and
// angles as labels, the experiment's tables, titles of the drive, series colours, and the spec's
// axis settings.
#include "renderers/figures/panels.hpp"

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "core/io/atomic_file.hpp"
#include "core/io/csv.hpp"
#include "core/io/format.hpp"

namespace magpend::figures::detail {

// "%g" with a true minus sign, for labels.
std::string Num(double v, int significant) { return DisplayNumber(v, significant); }

// An angle as π/k when it is one (k <= 12), else in rad.
std::string AngleText(double rad) {
  if (std::abs(rad) < 1e-12) return "0";
  for (int k = 1; k <= 12; ++k)
    if (std::abs(rad * k / 3.141592653589793 - 1.0) < 1e-9)
      return k == 1 ? "π" : "π/" + std::to_string(k);
  return Num(rad) + " rad";
}

Table ReadTable(const std::filesystem::path& dir, const nlohmann::json& result,
                const std::string& name) {
  for (const auto& t : result.value("tables", nlohmann::json::array()))
    if (t.value("name", "") == name) return ReadCsv(dir / t.value("file", ""));
  throw FileError("experiment '" + result.value("id", std::string("?")) + "' wrote no table '" +
                  name + "'");
}

Table ReadTable(const std::filesystem::path& dir, const nlohmann::json& result,
                const TableSchema& schema) {
  Table t = ReadTable(dir, result, schema.name);
  CheckColumns(t, schema, t.source);
  return t;
}

bool HasTable(const nlohmann::json& result, const std::string& name) {
  for (const auto& t : result.value("tables", nlohmann::json::array()))
    if (t.value("name", "") == name) return true;
  return false;
}

// The constant currents of the drive as a panel title, e.g. "I₁ = −1 A, I₂ = 1 A".
std::string CurrentsTitle(const nlohmann::json& result, const std::string& swept) {
  const nlohmann::json& d = result.value("drive", nlohmann::json::object());
  if (d.value("kind", "") != "constant") return "";
  const std::string i1 = "I<sub>1</sub> = " + Num(d.value("current_1_a", 0.0)) + " A";
  const std::string i2 = "I<sub>2</sub> = " + Num(d.value("current_2_a", 0.0)) + " A";
  if (swept.empty()) return i1 + ", " + i2;
  return swept == "current_2_a" ? i1 : i2;
}

// Series `index` of a figure kind: the spec's colour when it names one, else `fallback`.
plot::Rgba SeriesColor(const RenderSpec& r, std::size_t index, plot::Rgba fallback) {
  if (index >= r.colors.size()) return fallback;
  return plot::FromHex(
      static_cast<std::uint32_t>(std::stoul(r.colors[index].substr(1), nullptr, 16)));
}

// The paper's colours for several initial states (Fig 9: black, blue, magenta, green), then the
// cycle.
plot::Rgba ResponseColor(const RenderSpec& r, std::size_t k) {
  static const plot::Rgba kPaper[] = {plot::colors::kBlack, plot::FromHex(0x0072B2),
                                      plot::FromHex(0xCC79A7), plot::FromHex(0x009E73)};
  return SeriesColor(r, k, k < 4 ? kPaper[k] : plot::CycleStyle(static_cast<int>(k)).color);
}

// Rows of `table` whose column `key` equals `value`, as columns.
std::vector<std::vector<double>> Select(const Table& t, const std::string& key, double value,
                                        const std::vector<std::string>& columns) {
  const std::size_t kc = ColumnIndex(t, key);
  std::vector<std::size_t> idx;
  for (const auto& c : columns) idx.push_back(ColumnIndex(t, c));
  std::vector<std::vector<double>> out(columns.size());
  for (const auto& row : t.rows)
    if (row[kc] == value)
      for (std::size_t j = 0; j < idx.size(); ++j) out[j].push_back(row[idx[j]]);
  return out;
}

void ApplyAxes(const RenderSpec& r, const std::string& x_label, const std::string& y_label,
               plot::Axes* ax) {
  ax->x.label = r.x_label.empty() ? x_label : r.x_label;
  ax->y.label = r.y_label.empty() ? y_label : r.y_label;
  if (!std::isnan(r.x_min)) ax->x.min = r.x_min;
  if (!std::isnan(r.x_max)) ax->x.max = r.x_max;
  if (!std::isnan(r.y_min)) ax->y.min = r.y_min;
  if (!std::isnan(r.y_max)) ax->y.max = r.y_max;
  if (!r.title.empty()) ax->title = r.title;
}

plot::Rgba Faded(plot::Rgba c) {
  c.a = 0.35;
  return c;
}

}  // namespace magpend::figures::detail
