// composite.hpp: a composite figure (the paper's multi-panel figures): panels drawn from other
// experiments' folders, which must be complete, with the claims that compare experiments (claim
// 5's second half, claim 12 and the agreement of models with an experiment, Figs 17–21). Internal
// to pipeline/cli: RunExperiment dispatches here; nothing re-runs physics.
#pragma once

#include <chrono>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "core/io/csv.hpp"
#include "pipeline/cli/runner.hpp"

namespace magpend {

RunOutcome RunComposite(const ExperimentSpec& spec, const std::filesystem::path& out_root,
                        std::chrono::steady_clock::time_point start, RunOutcome o);

// Shared with runner.cpp: data/<name>.csv written into dir, and its entry for result.json
// "tables"; the status, message and provenance written and result.json saved (atomically, last).
nlohmann::json WriteTable(const Table& t, const std::filesystem::path& dir);
void FinishResult(const ExperimentSpec& spec, std::chrono::steady_clock::time_point start,
                  RunOutcome* o);

}  // namespace magpend
