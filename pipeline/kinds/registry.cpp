#include "pipeline/kinds/registry.hpp"

#include <stdexcept>

#include "pipeline/spec/spec.hpp"
#include "pipeline/spec/yaml_reader.hpp"

namespace magpend {
namespace {

template <class Variant>
struct EveryKind;

template <class... K>
struct EveryKind<std::variant<K...>> {
  static_assert((AnalysisKind<K> && ...), "every registered kind has the full descriptor");
  static constexpr const KindInfo* kInfos[] = {&K::kInfo...};

  static AnalysisSpec Read(const std::string& name, spec_detail::MapReader& m,
                           const ExperimentSpec& s) {
    AnalysisSpec out;
    const bool found = ((name == K::kInfo.name ? (out = K::Read(m, s), true) : false) || ...);
    if (!found) throw std::invalid_argument("unknown analysis kind '" + name + "'");
    return out;
  }

  static std::vector<std::pair<std::string, nlohmann::json>> Summaries() {
    return {{K::kInfo.name, JsonSchemaOf<typename K::Summary>(K::kInfo.summary)}...};
  }
};

using Kinds = EveryKind<AnalysisSpec>;

}  // namespace

const KindInfo& Info(const AnalysisSpec& a) { return *Kinds::kInfos[a.index()]; }

const char* AnalysisKindName(const AnalysisSpec& a) { return Info(a).name; }

const KindInfo* FindKind(const std::string& name) {
  for (const KindInfo* k : Kinds::kInfos)
    if (name == k->name) return k;
  return nullptr;
}

std::vector<std::string> AnalysisKindNames() {
  std::vector<std::string> out;
  for (const KindInfo* k : Kinds::kInfos) out.emplace_back(k->name);
  return out;
}

std::vector<report::KindRole> ReportRoles() {
  std::vector<report::KindRole> out;
  for (const KindInfo* k : Kinds::kInfos) out.push_back({k->name, k->role});
  return out;
}

bool SpreadsTiles(const AnalysisSpec& a) {
  return std::visit(
      []<class K>(const K&) {
        if constexpr (requires { K::kTiled; })
          return K::kTiled;
        else
          return false;
      },
      a);
}

std::string DrawnOver(const AnalysisSpec& a) {
  return std::visit(
      []<class K>(const K& k) -> std::string {
        if constexpr (requires {
                        { k.over } -> std::convertible_to<const std::string&>;
                      })
          return k.over;
        else
          return {};
      },
      a);
}

std::vector<std::string> DrawnOverTables(const AnalysisSpec& a) {
  if (std::holds_alternative<ContinuationAnalysis>(a)) return {"maxima", "balance"};
  if (std::holds_alternative<BifurcationCurvesAnalysis>(a)) return {"map"};
  return {};
}

const ProtocolSource* ProtocolSourceOf(const AnalysisSpec& a) {
  return std::visit(
      []<class K>(const K& k) -> const ProtocolSource* {
        if constexpr (requires {
                        { k.source } -> std::convertible_to<const ProtocolSource&>;
                      })
          return &k.source;
        else
          return nullptr;
      },
      a);
}

std::vector<TableSchema> AnalysisTables(const AnalysisSpec& a) {
  return std::visit([](const auto& k) { return k.Tables(k); }, a);
}

std::vector<std::string> FigureKinds(const std::string& analysis_kind) {
  const KindInfo* k = FindKind(analysis_kind);
  if (k == nullptr) return {};
  return {k->figures.begin(), k->figures.end()};
}

AnalysisSpec ReadKind(const std::string& name, spec_detail::MapReader& m, const ExperimentSpec& s) {
  return Kinds::Read(name, m, s);
}

void ApplyQuick(AnalysisSpec* a) {
  std::visit([](auto& k) { k.Quick(); }, *a);
}

std::string SummaryMismatch(const AnalysisSpec& a, const nlohmann::json& summary) {
  return std::visit(
      [&](const auto& k) {
        using K = std::decay_t<decltype(k)>;
        return JsonMismatch<typename K::Summary>(
            summary, std::string("the summary of kind ") + K::kInfo.name);
      },
      a);
}

std::vector<std::pair<std::string, nlohmann::json>> SummarySchemas() { return Kinds::Summaries(); }

Cost EstimateKind(const AnalysisSpec& a, const ExperimentSpec& s) {
  return std::visit([&](const auto& k) { return k.Estimate(s); }, a);
}

}  // namespace magpend
