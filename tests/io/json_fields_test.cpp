// A struct described by its field table (core/io/json_fields.hpp): its JSON both ways, the check of
// an object against it (missing, mistyped and undeclared keys, each named), views that ignore the
// other keys, NaN as null, and its JSON Schema.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/io/json_fields.hpp"

namespace magpend {
namespace {

struct Sample {
  std::int64_t count = 0;
  double share = 0.0;
  bool ok = false;
  std::string name;
  nlohmann::json grid;
  nlohmann::json step;
  std::optional<std::string> over;
  static const std::vector<JsonField<Sample>>& Fields() {
    using S = Sample;
    static const std::vector<JsonField<S>> f{{"count", &S::count, "cells"},
                                             {"share", &S::share, "a share"},
                                             {"ok", &S::ok, "done"},
                                             {"name", &S::name, "a name"},
                                             {"grid", &S::grid, "a grid", "object"},
                                             {"step", &S::step, "a step", "number|null"},
                                             {"over", &S::over, "the map beneath"}};
    return f;
  }
};

struct CountView {
  std::int64_t count = 0;
  static const std::vector<JsonField<CountView>>& Fields() {
    static const std::vector<JsonField<CountView>> f{{"count", &CountView::count, "cells"}};
    return f;
  }
};

nlohmann::json Written() {
  return {{"count", 3},      {"share", 0.25},          {"ok", true},
          {"name", "map"},   {"grid", {{"cells", 4}}}, {"step", nullptr},
          {"over", "fig06a"}};
}

TEST(JsonFields, ReadsAndWritesTheSameObject) {
  const Sample s = FromJson<Sample>(Written());
  EXPECT_EQ(s.count, 3);
  EXPECT_EQ(s.share, 0.25);
  EXPECT_TRUE(s.ok);
  EXPECT_EQ(s.name, "map");
  EXPECT_EQ(s.grid["cells"], 4);
  EXPECT_TRUE(s.step.is_null());
  EXPECT_EQ(s.over, "fig06a");
  EXPECT_EQ(ToJson(s), Written());
}

TEST(JsonFields, AnOptionalKeyMayBeAbsentAndIsNotWrittenEmpty) {
  nlohmann::json j = Written();
  j.erase("over");
  const Sample s = FromJson<Sample>(j);
  EXPECT_FALSE(s.over.has_value());
  EXPECT_FALSE(ToJson(s).contains("over"));
}

TEST(JsonFields, ANumberThatIsNotDefinedIsNullInTheFileAndNaNInTheStruct) {
  nlohmann::json j = Written();
  j["share"] = nullptr;
  EXPECT_TRUE(std::isnan(FromJson<Sample>(j).share));
  Sample s = FromJson<Sample>(Written());
  s.share = std::nan("");
  EXPECT_TRUE(nlohmann::json::parse(ToJson(s).dump())["share"].is_null());
}

TEST(JsonFields, NamesTheMissingTheMistypedAndTheUndeclaredKey) {
  nlohmann::json j = Written();
  j.erase("count");
  EXPECT_EQ(JsonMismatch<Sample>(j, "the summary"), "the summary lacks its key 'count'");
  j = Written();
  j["name"] = 3;
  EXPECT_EQ(JsonMismatch<Sample>(j, "the summary"),
            "the summary: key 'name' is number, expected string");
  j = Written();
  j["count"] = 2.5;  // an integer field takes no fraction
  EXPECT_EQ(JsonMismatch<Sample>(j, "the summary"),
            "the summary: key 'count' is number, expected integer");
  j = Written();
  j["step"] = "small";
  EXPECT_EQ(JsonMismatch<Sample>(j, "the summary"),
            "the summary: key 'step' is string, expected number or null");
  j = Written();
  j["extra"] = 1;
  EXPECT_EQ(JsonMismatch<Sample>(j, "the summary"),
            "the summary has the key 'extra', which its declaration does not name");
  EXPECT_THROW(FromJson<Sample>(j), JsonFieldError);
  EXPECT_EQ(JsonMismatch<Sample>(nlohmann::json::array(), "the summary"),
            "the summary is not an object");
}

TEST(JsonFields, AViewChecksItsKeysAndIgnoresTheOthers) {
  EXPECT_EQ(FromJson<CountView>(Written(), "x", /*closed=*/false).count, 3);
  EXPECT_THROW(FromJson<CountView>(Written()), JsonFieldError);
  EXPECT_THROW(FromJson<CountView>({{"name", "map"}}, "x", false), JsonFieldError);
}

TEST(JsonFields, TheSchemaRequiresWhatIsAlwaysWrittenAndAllowsNothingElse) {
  const nlohmann::json s = JsonSchemaOf<Sample>("a sample");
  EXPECT_EQ(s["type"], "object");
  EXPECT_EQ(s["additionalProperties"], false);
  EXPECT_EQ(s["required"],
            nlohmann::json({"count", "share", "ok", "name", "grid", "step"}));  // not over
  EXPECT_EQ(s["properties"]["count"]["type"], "integer");
  EXPECT_EQ(s["properties"]["share"]["type"], nlohmann::json({"number", "null"}));
  EXPECT_EQ(s["properties"]["grid"]["type"], "object");
  EXPECT_EQ(s["properties"]["step"]["type"], nlohmann::json({"number", "null"}));
  EXPECT_EQ(s["properties"]["over"]["type"], "string");
  EXPECT_EQ(s["properties"]["over"]["description"], "the map beneath");
}

}  // namespace
}  // namespace magpend
