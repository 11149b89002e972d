#include "reports/manifest.hpp"

#include "core/io/atomic_file.hpp"
#include "core/io/json_file.hpp"
#include "reports/compare.hpp"
#include "reports/sha256.hpp"

namespace magpend::report {

namespace fs = std::filesystem;
using json = nlohmann::json;

void Manifest::Add(const std::string& path, const std::string& bytes, const std::string& producer,
                   json inputs, const std::string& content_sha256) {
  files_.push_back({{"path", path},
                    {"sha256", Sha256Hex(bytes)},
                    {"bytes", bytes.size()},
                    {"producer", producer},
                    {"inputs", std::move(inputs)}});
  if (!content_sha256.empty()) files_.back()["content_sha256"] = content_sha256;
}

std::string Manifest::Json(json header) const {
  header["files"] = files_;
  return header.dump(2) + "\n";
}

void CopyArtifacts(const std::vector<Entry>& entries, const fs::path& report_dir,
                   Manifest* manifest) {
  std::error_code ec;
  fs::remove_all(report_dir / "experiments", ec);
  for (const Entry& e : entries) {
    if (e.r.is_null()) continue;
    const json prov = e.r.value("provenance", json::object());
    json inputs = json::array({prov.value("spec_file", std::string())});
    for (const auto& dep : e.r.value("panels", json::array())) {
      const std::string panel = dep.get<std::string>();
      inputs.push_back("experiments/" + panel.substr(0, panel.find(':')) + "/result.json");
    }
    for (const std::string& f : ArtifactsOf(e)) {
      if (!fs::exists(e.dir / f)) continue;
      const std::string bytes = ReadFile(e.dir / f);
      const std::string rel = "experiments/" + e.id + "/" + f;
      WriteFileAtomically(report_dir / rel, bytes);
      std::string content;
      if (f == "result.json") {
        if (const std::optional<json> r = TryParseJson(bytes))
          content = Sha256Hex(StableResult(*r));
      }
      manifest->Add(rel, bytes, "magpend run " + e.id, inputs, content);
    }
  }
}

std::vector<std::string> ResultInputs(const std::vector<Entry>& entries) {
  std::vector<std::string> out;
  for (const Entry& e : entries)
    if (!e.r.is_null()) out.push_back("experiments/" + e.id + "/result.json");
  return out;
}

}  // namespace magpend::report
