// format.hpp: how the report writes numbers: significant digits, a true minus sign, and an en dash
// for what is not a number (absent, null, NaN or infinite).
//
//   Num(-0.012345)          // "−0.01235"
//   Num(2.5e-7, 3)          // "2.5e-07"
//   JsonNum(j["sigma"], 5)  // "0.10125", or "–" when j["sigma"] is null or missing
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace magpend::report {

// `value` with `digits` significant digits (printf %g).
std::string Num(double value, int digits = 4);
// A JSON number as Num; anything else as "–".
std::string JsonNum(const nlohmann::json& value, int digits = 4);

}  // namespace magpend::report
