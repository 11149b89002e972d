#include "reports/index.hpp"

#include <algorithm>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/io/atomic_file.hpp"
#include "core/io/json_file.hpp"
#include "reports/html.hpp"

namespace magpend {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

std::string Escape(const std::string& s) { return HtmlEscape(s); }

// One experiment of the index: its entry of index.json and its row of index.html.
struct Listed {
  json entry;
  std::string row;
};

Listed ListIncomplete(const std::string& id) {
  return {{{"id", id}, {"status", "incomplete"}},
          "<tr><td>" + Escape(id) +
              "</td><td></td><td></td><td class=bad>incomplete</td><td></td></tr>\n"};
}

Listed ListResult(const std::string& id, const json& r) {
  const std::string status = r.value("status", "unknown");
  json files = json::array({id + "/result.json"});
  std::string links = "<a href=\"" + Escape(id) + "/result.json\">result.json</a>";
  for (const auto& t : r.value("tables", json::array())) {
    const std::string f = id + "/" + t.value("file", "");
    files.push_back(f);
    links += " <a href=\"" + Escape(f) + "\">" + Escape(t.value("name", "")) + ".csv</a>";
  }
  for (const auto& fig : r.value("figures", json::array())) {
    const std::string f = id + "/" + fig.get<std::string>();
    files.push_back(f);
    links += " <a href=\"" + Escape(f) + "\">" + Escape(fig.get<std::string>()) + "</a>";
  }
  std::string verdicts;
  for (const auto& c : r.value("claims", json::array()))
    verdicts += (verdicts.empty() ? "" : "; ") + std::string("claim ") +
                std::to_string(c.value("claim", 0)) + ": " + c.value("verdict", "");
  Listed l;
  l.entry = {{"id", id},
             {"title", r.value("title", "")},
             {"paper_figure", r.value("paper_figure", "")},
             {"status", status},
             {"message", r.value("message", "")},
             {"claims", r.value("claims", json::array())},
             {"files", files}};
  l.row = "<tr><td>" + Escape(id) + "</td><td>" + Escape(r.value("paper_figure", "")) +
          "</td><td>" + Escape(r.value("title", "")) +
          "</td><td class=" + (status == "ok" ? "ok" : "bad") + ">" + Escape(status) +
          (status == "ok" ? "" : ": " + Escape(r.value("message", ""))) + "</td><td>" +
          Escape(verdicts) + "</td><td>" + links + "</td></tr>\n";
  return l;
}

std::string IndexPage(const IndexSummary& summary, const std::string& rows) {
  return "<!doctype html>\n<html lang=en><head><meta charset=utf-8>"
         "<meta name=viewport content=\"width=device-width, initial-scale=1\">"
         "<title>magpend outputs</title><style>body{font-family:sans-serif;margin:1em}"
         "table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:4px 8px;text-align:"
         "left}.ok{color:#060}.bad{color:#a00}</style></head><body>\n<h1>magpend "
         "outputs</h1>\n<p>" +
         std::to_string(summary.experiments) + " experiments, " + std::to_string(summary.failed) +
         " failed, " + std::to_string(summary.incomplete) +
         " incomplete.</p>\n<table><tr><th>id</th><th>paper "
         "figure</th><th>title</th><th>status</th>"
         "<th>claims</th><th>data</th></tr>\n" +
         rows + "</table>\n</body></html>\n";
}

}  // namespace

IndexSummary WriteIndex(const fs::path& dir) {
  IndexSummary summary;
  std::vector<fs::path> folders;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec))
    if (entry.is_directory()) folders.push_back(entry.path());
  if (ec) throw FileError("cannot list '" + dir.string() + "': " + ec.message());
  std::sort(folders.begin(), folders.end());

  json entries = json::array();
  std::string rows;
  for (const auto& folder : folders) {
    const auto result_path = folder / "result.json";
    const std::string id = folder.filename().string();
    Listed l;
    if (!fs::exists(result_path)) {
      ++summary.incomplete;
      l = ListIncomplete(id);
    } else {
      const json r = ReadJsonObject(result_path);
      ++summary.experiments;
      if (r.value("status", "unknown") != "ok") ++summary.failed;
      l = ListResult(id, r);
    }
    entries.push_back(std::move(l.entry));
    rows += l.row;
  }
  const json index = {{"schema", "magpend-index/1"},
                      {"experiments", entries},
                      {"counts",
                       {{"complete", summary.experiments},
                        {"failed", summary.failed},
                        {"incomplete", summary.incomplete}}}};
  WriteFileAtomically(dir / "index.json", index.dump(2) + "\n");
  WriteFileAtomically(dir / "index.html", IndexPage(summary, rows));
  return summary;
}

}  // namespace magpend
