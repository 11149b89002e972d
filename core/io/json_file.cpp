// json_file.cpp: ParseJson with a nesting bound (json_file.hpp).
#include "core/io/json_file.hpp"

#include "core/io/atomic_file.hpp"

namespace magpend {
namespace {

struct TooDeep {};

}  // namespace

nlohmann::json ParseJson(std::string_view text, const std::string& source) {
  // The callback sees each value's depth as the parser opens it; refusing there keeps the
  // parser from building (and anything from walking) a deeper document.
  const nlohmann::json::parser_callback_t bound = [](int depth, nlohmann::json::parse_event_t,
                                                     nlohmann::json&) {
    if (depth >= kMaxJsonDepth) throw TooDeep{};  // depth 0 is the top level
    return true;
  };
  try {
    return nlohmann::json::parse(text.begin(), text.end(), bound);
  } catch (const TooDeep&) {
    throw FileError(source + ": JSON nested deeper than " + std::to_string(kMaxJsonDepth) +
                    " levels; no file magpend writes nests so deep");
  } catch (const nlohmann::json::parse_error& e) {
    throw FileError(source + ": not valid JSON (byte " + std::to_string(e.byte) + ")");
  } catch (const nlohmann::json::out_of_range&) {
    throw FileError(source + ": not valid JSON (a number beyond the range of a double)");
  } catch (const nlohmann::json::exception& e) {
    throw FileError(source + ": not valid JSON (" + e.what() + ")");
  }
}

nlohmann::json ReadJsonFile(const std::filesystem::path& path) {
  return ParseJson(ReadFile(path), path.string());
}

nlohmann::json ReadJsonObject(const std::filesystem::path& path) {
  nlohmann::json j = ReadJsonFile(path);
  if (!j.is_object())
    throw FileError(path.string() + ": expected a JSON object at the top, got " +
                    (j.is_array() ? std::string("an array") : "a " + std::string(j.type_name())));
  return j;
}

std::optional<nlohmann::json> TryParseJson(std::string_view text, std::string* why) {
  try {
    return ParseJson(text, "JSON");
  } catch (const FileError& e) {
    if (why != nullptr) *why = e.what();
    return std::nullopt;
  }
}

}  // namespace magpend
