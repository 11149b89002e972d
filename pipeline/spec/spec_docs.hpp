// spec_docs.hpp: docs/specs.md, the reference of every key of every spec, generated.
//
// The page is written from the same records as the spec's JSON Schema (schema.hpp: the keys as
// the spec reader asks for them, with their types, bounds and choices) and from each kind's
// descriptor (its one-line summary, the drive it needs, its figures, claims, tables and its
// smallest spec), so it cannot describe a key the reader does not read. `magpend schema --out
// schemas --docs docs/specs.md` writes it; a test fails while the committed copy differs.
//
//   WriteFileAtomically("docs/specs.md", SpecReferenceMarkdown());
#pragma once

#include <string>

namespace magpend {

// The whole of docs/specs.md.
std::string SpecReferenceMarkdown();

}  // namespace magpend
