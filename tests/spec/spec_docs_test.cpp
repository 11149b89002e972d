// docs/specs.md is generated (pipeline/spec/spec_docs.hpp): the committed page must be the one
// the reader and the descriptors write today, and it must name every kind and key they know.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "core/io/atomic_file.hpp"
#include "pipeline/kinds/registry.hpp"
#include "pipeline/spec/spec_docs.hpp"

namespace magpend {
namespace {

TEST(SpecReference, CommittedPageIsCurrent) {
  const std::filesystem::path committed =
      std::filesystem::path(MAGPEND_SOURCE_DIR) / "docs/specs.md";
  ASSERT_TRUE(std::filesystem::exists(committed));
  EXPECT_TRUE(ReadFile(committed) == SpecReferenceMarkdown())
      << "docs/specs.md is stale: regenerate it with `build/magpend schema --out schemas --docs "
         "docs/specs.md`";
}

TEST(SpecReference, NamesEveryKindAndItsKeys) {
  const std::string page = SpecReferenceMarkdown();
  for (const std::string& k : AnalysisKindNames()) {
    EXPECT_NE(page.find("### `" + k + "`"), std::string::npos) << k;
    EXPECT_NE(page.find("analysis: {kind: " + k), std::string::npos) << k;  // its sample
  }
  for (const char* key :
       {"`analysis.frequency_hz`", "`analysis.kernel_method`", "`drive.phase_rad`",
        "`render.width_mm`", "`parameters.alpha_rad`", "`analysis.logs[].file`"})
    EXPECT_NE(page.find(key), std::string::npos) << key;
}

}  // namespace
}  // namespace magpend
