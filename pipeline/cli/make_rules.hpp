// make_rules.hpp: the makefile that rebuilds exactly what a change touches (`magpend deps`).
//
// One rule per spec: its result.json depends on the spec file, the magpend binary, the log files
// it reads and the result.json of every experiment whose outputs it reads (composite panels, a
// fit's rig logs, `from_fit` sources: SpecDependencies), and its recipe runs that one spec. A
// spec whose last run failed (or never finished) is always rerun. Each recipe writes only its own
// folder, so `make -j` is safe. Target `all` is every result.
//
//   std::string mk = MakeRules(specs, files, "build/out", "quick", "build/magpend", &why);
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "pipeline/spec/spec.hpp"

namespace magpend {

// `spec_files[k]` is the path of specs[k] as make should name it. Returns "" with *why when a
// path cannot be written in a makefile (spaces) or a dependency is not among the specs.
std::string MakeRules(const std::vector<ExperimentSpec>& specs,
                      const std::vector<std::string>& spec_files,
                      const std::filesystem::path& out_dir, const std::string& profile,
                      const std::string& magpend, std::string* why);

}  // namespace magpend
