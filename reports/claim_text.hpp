// claim_text.hpp: a claim's verdict in words, read from the evidence its experiment computed.
//
// Each shape of evidence (claims 1–3 at one current pair, along a sweep or from a ramp; claim 4's
// root comparison; claims 5–7 on a period map; claim 8 from a diagram or a stepped sine; 9–12) has
// one reader that turns it into one or two sentences, a short phrase saying where the claim fails
// (empty where it holds), and the numbers beneath with their units. A reader names every
// evidence key it uses; a key no reader uses is listed in `unread`, and a test fails on it, so a
// number never reaches the report as a JSON key.
//
//   const ClaimReading r = ReadClaim(1, "partly", claim["evidence"]);
//   r.sentence;  // "Holds at 48 of the 51 values of I₂ from −2.5 to 0 A; fails for …"
//   r.where;     // "fails for −0.1 ≤ I₂ ≤ 0 A (1 equilibrium)"
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace magpend::report {

struct ClaimReading {
  std::string sentence;  // one or two sentences in plain words
  std::string where;     // where the claim fails, a phrase ("" where it holds)
  std::vector<std::pair<std::string, std::string>> numbers;  // quantity (unit) → value
  std::vector<std::string> unread;  // evidence keys that no sentence or number uses
};

ClaimReading ReadClaim(int number, const std::string& verdict, const nlohmann::json& evidence);

// A share as a percentage with two significant digits: 0.1759 → "18 %", 0.0378 → "3.8 %".
std::string Percent(double share);

}  // namespace magpend::report
