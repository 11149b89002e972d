// The one JSON reader (core/io/json_file): its nesting bound (64 levels read, 65 refused before
// anything walks the document, 200 000 refused without exhausting the stack), the file and byte
// of a syntax error, the refusal of a top level that is not an object.
#include "core/io/json_file.hpp"

#include <string>

#include <gtest/gtest.h>

#include "core/io/atomic_file.hpp"

namespace magpend {
namespace {

std::string Nested(int depth) { return std::string(depth, '[') + std::string(depth, ']'); }

std::string ErrorOf(const std::string& text) {
  try {
    (void)ParseJson(text, "r.json");
  } catch (const FileError& e) {
    return e.what();
  }
  return "";
}

TEST(JsonFile, NestingUpToTheBoundIsReadDeeperIsRefused) {
  EXPECT_TRUE(ParseJson(Nested(kMaxJsonDepth), "r.json").is_array());
  EXPECT_EQ(ErrorOf(Nested(kMaxJsonDepth + 1)),
            "r.json: JSON nested deeper than 64 levels; no file magpend writes nests so deep");
  EXPECT_EQ(ErrorOf(std::string(200000, '[')),
            "r.json: JSON nested deeper than 64 levels; no file magpend writes nests so deep");
  std::string objects;
  for (int k = 0; k < 100000; ++k) objects += "{\"a\":";
  EXPECT_NE(ErrorOf(objects + "1" + std::string(100000, '}')).find("deeper than 64"),
            std::string::npos);
}

TEST(JsonFile, ASyntaxErrorNamesTheFileAndTheByte) {
  EXPECT_EQ(ErrorOf("{\"a\": tru}"), "r.json: not valid JSON (byte 10)");
  EXPECT_EQ(ErrorOf(""), "r.json: not valid JSON (byte 1)");
  // Found by the json_fuzzer: a number beyond a double is nlohmann's out_of_range, not a
  // parse_error.
  EXPECT_EQ(ErrorOf("81e308"), "r.json: not valid JSON (a number beyond the range of a double)");
  std::string why;
  EXPECT_FALSE(TryParseJson("[1,", &why).has_value());
  EXPECT_EQ(why, "JSON: not valid JSON (byte 4)");
  EXPECT_EQ(TryParseJson("{\"status\": \"ok\"}")->at("status"), "ok");
}

TEST(JsonFile, AResultMustBeAnObject) {
  const auto dir = std::filesystem::temp_directory_path() / "magpend-json-file-test";
  WriteFileAtomically(dir / "array.json", "[1, 2]");
  WriteFileAtomically(dir / "object.json", "{\"status\": \"ok\"}");
  try {
    (void)ReadJsonObject(dir / "array.json");
    ADD_FAILURE() << "an array was taken for a result";
  } catch (const FileError& e) {
    EXPECT_EQ(std::string(e.what()),
              (dir / "array.json").string() + ": expected a JSON object at the top, got an array");
  }
  EXPECT_EQ(ReadJsonObject(dir / "object.json")["status"], "ok");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace magpend
