// json_fields.hpp: a plain struct described once by a table of its fields, and from that table
// its JSON (both ways), the check of a JSON object against it and its JSON Schema. Used for the
// analysis kinds' result summaries (core/analysis/summaries/), in the manner of
// PendulumParameters' ParameterFields(): the table is the one place that knows each key.
//
// A field is a member of one of these types; its JSON is then
//   double               a number (NaN is written as null by nlohmann::json, and null reads as
//                        NaN: a number not defined, e.g. a share of nothing)
//   std::int64_t         an integer
//   bool, std::string    a boolean, a string
//   nlohmann::json       the JSON types named by the field's `types` ("object", "array",
//                        "object|string", "number|null", ...; none: any JSON): evidence whose
//                        shape the field's description states
// and std::optional of any of them for a key that is not always written (absent when empty).
//
//   struct PotentialSummary {
//     std::int64_t wells = 0;
//     std::string shape;
//     static const std::vector<JsonField<PotentialSummary>>& Fields();
//   };
//   inline const std::vector<JsonField<PotentialSummary>>& PotentialSummary::Fields() {
//     static const std::vector<JsonField<PotentialSummary>> f{
//         {"wells", &PotentialSummary::wells, "the potential's minima"}, ...};
//     return f;
//   }
//   PotentialSummary s = FromJson<PotentialSummary>(j);   // throws JsonFieldError
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <functional>
#include <type_traits>
#include <vector>

#include <nlohmann/json.hpp>

namespace magpend {

class JsonFieldError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

namespace json_fields_detail {

template <class T>
struct IsOptional : std::false_type {
  using Value = T;
};
template <class T>
struct IsOptional<std::optional<T>> : std::true_type {
  using Value = T;
};

inline std::vector<std::string> SplitTypes(std::string_view types) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= types.size()) {
    const std::size_t bar = types.find('|', start);
    const std::size_t end = bar == std::string_view::npos ? types.size() : bar;
    if (end > start) out.emplace_back(types.substr(start, end - start));
    if (bar == std::string_view::npos) break;
    start = bar + 1;
  }
  return out;
}

inline bool IsType(const nlohmann::json& v, const std::string& type) {
  if (type == "object") return v.is_object();
  if (type == "array") return v.is_array();
  if (type == "string") return v.is_string();
  if (type == "number") return v.is_number();
  if (type == "integer") return v.is_number_integer();
  if (type == "boolean") return v.is_boolean();
  if (type == "null") return v.is_null();
  return false;
}

// The JSON types of a value member of type T (nlohmann::json: the field's own `types`).
template <class T>
std::vector<std::string> TypesOf(const char* field_types) {
  static_assert(std::is_same_v<T, double> || std::is_same_v<T, std::int64_t> ||
                    std::is_same_v<T, bool> || std::is_same_v<T, std::string> ||
                    std::is_same_v<T, nlohmann::json>,
                "a field is a double, std::int64_t, bool, std::string or nlohmann::json, or an "
                "optional of one");
  if constexpr (std::is_same_v<T, double>) return {"number", "null"};
  if constexpr (std::is_same_v<T, std::int64_t>) return {"integer"};
  if constexpr (std::is_same_v<T, bool>) return {"boolean"};
  if constexpr (std::is_same_v<T, std::string>) return {"string"};
  if constexpr (std::is_same_v<T, nlohmann::json>) return SplitTypes(field_types);
  return {};
}

template <class T>
T FromValue(const nlohmann::json& v) {
  if constexpr (std::is_same_v<T, double>)
    return v.is_null() ? std::numeric_limits<double>::quiet_NaN() : v.get<double>();
  else if constexpr (std::is_same_v<T, nlohmann::json>)
    return v;
  else
    return v.get<T>();
}

}  // namespace json_fields_detail

// One field of S: its key, its JSON types, whether it may be absent, and how it is read and
// written (made from the member pointer, so each field compiles only its own type's code).
template <class S>
struct JsonField {
  const char* key;
  const char* description;
  std::vector<std::string> types;  // the JSON types allowed; empty: any JSON
  bool optional = false;           // absent when the member is empty
  std::function<void(const S&, nlohmann::json*)> write;  // sets j[key] unless empty
  std::function<void(const nlohmann::json&, S*)> read;   // from j[key], which is present

  // `types`: for nlohmann::json members, the JSON types allowed, '|'-separated.
  template <class M>
  JsonField(const char* k, M S::*member, const char* d, const char* json_types = "")
      : key(k), description(d) {
    namespace jd = json_fields_detail;
    using T = typename jd::IsOptional<M>::Value;
    types = jd::TypesOf<T>(json_types);
    optional = jd::IsOptional<M>::value;
    write = [member, k](const S& s, nlohmann::json* j) {
      if constexpr (jd::IsOptional<M>::value) {
        if ((s.*member).has_value()) (*j)[k] = *(s.*member);
      } else {
        (*j)[k] = s.*member;
      }
    };
    read = [member](const nlohmann::json& v, S* s) { s->*member = jd::FromValue<T>(v); };
  }
};

// Why `j` does not fit S's table ("" when it does): a key missing, of another type, or (when
// `closed`) not in the table. `what` names the object in the message, e.g. "the summary of kind
// potential". Not closed, S is a view: the keys that several objects share.
template <class S>
std::string JsonMismatch(const nlohmann::json& j, const std::string& what, bool closed = true) {
  namespace jd = json_fields_detail;
  if (!j.is_object()) return what + " is not an object";
  for (const JsonField<S>& f : S::Fields()) {
    const auto it = j.find(f.key);
    if (it == j.end()) {
      if (!f.optional) return what + " lacks its key '" + f.key + "'";
      continue;
    }
    bool fits = f.types.empty();  // a json member without `types`: any JSON
    for (const std::string& t : f.types) fits = fits || jd::IsType(*it, t);
    if (!fits) {
      std::string list;
      for (const std::string& t : f.types) list += (list.empty() ? "" : " or ") + t;
      return what + ": key '" + f.key + "' is " + it->type_name() + ", expected " + list;
    }
  }
  if (!closed) return {};
  for (const auto& [key, value] : j.items()) {
    bool known = false;
    for (const JsonField<S>& f : S::Fields()) known = known || key == f.key;
    if (!known) return what + " has the key '" + key + "', which its declaration does not name";
  }
  return {};
}

// S from `j`; throws JsonFieldError with JsonMismatch's message.
template <class S>
S FromJson(const nlohmann::json& j, const std::string& what = "the object", bool closed = true) {
  if (const std::string why = JsonMismatch<S>(j, what, closed); !why.empty())
    throw JsonFieldError(why);
  S s;
  for (const JsonField<S>& f : S::Fields())
    if (const auto it = j.find(f.key); it != j.end()) f.read(*it, &s);
  return s;
}

// The JSON of s: every field, an optional one only when it has a value.
template <class S>
nlohmann::json ToJson(const S& s) {
  nlohmann::json j = nlohmann::json::object();
  for (const JsonField<S>& f : S::Fields()) f.write(s, &j);
  return j;
}

// The JSON Schema of S's JSON: its properties with their types and descriptions, the required
// ones, no other key.
template <class S>
nlohmann::json JsonSchemaOf(const std::string& description) {
  nlohmann::json props = nlohmann::json::object(), required = nlohmann::json::array();
  for (const JsonField<S>& f : S::Fields()) {
    nlohmann::json p = {{"description", f.description}};
    if (f.types.size() == 1)
      p["type"] = f.types[0];
    else if (!f.types.empty())
      p["type"] = f.types;
    props[f.key] = p;
    if (!f.optional) required.push_back(f.key);
  }
  return {{"type", "object"},
          {"description", description},
          {"required", required},
          {"additionalProperties", false},
          {"properties", props}};
}

}  // namespace magpend
