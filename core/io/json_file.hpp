// json_file.hpp: every JSON file magpend reads (results, manifests, index files, fit JSON), read
// through one parser with a nesting bound, as the YAML reader has one.
//
// The files magpend writes nest a dozen levels at most; a file nested deeper than
// kMaxJsonDepth is refused before anything walks it, so that no reader that recurses over a
// document (compare's diff, the summary checks) can exhaust the stack. A syntax error names the
// file and the byte.
//
//   nlohmann::json r = ReadJsonFile(dir / "result.json");    // throws FileError
//   std::optional<nlohmann::json> m = TryParseJson(bytes);   // nullopt for any problem
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace magpend {

inline constexpr int kMaxJsonDepth = 64;

// Parses `text`; throws FileError "<source>: ..." for a syntax error or a nesting deeper than
// kMaxJsonDepth.
nlohmann::json ParseJson(std::string_view text, const std::string& source);
// ReadFile and ParseJson.
nlohmann::json ReadJsonFile(const std::filesystem::path& path);
// ReadJsonFile of a file whose top level must be an object (a result, a manifest, a fit's JSON):
// FileError "<path>: expected a JSON object at the top, got an array" otherwise.
nlohmann::json ReadJsonObject(const std::filesystem::path& path);
// ParseJson without the exception: nullopt for any problem (*why says which, when given).
std::optional<nlohmann::json> TryParseJson(std::string_view text, std::string* why = nullptr);

}  // namespace magpend
