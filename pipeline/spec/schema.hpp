// schema.hpp: JSON Schemas of specs, result.json and manifest.json (`magpend schema`).
//
// The spec schema is not a second description of the keys: it is recorded from the spec reader
// itself (yaml_reader.hpp, SchemaRecording) while it reads sample specs (each analysis kind's
// sample from its descriptor, a composite, the drives, a 3-D scene, a log source), so every key,
// type, bound and choice in it is the reader's. Editors use it through the comment
//   # yaml-language-server: $schema=../schemas/spec.schema.json
// at the top of each spec in experiments/; tests/spec/schema_test.py validates every shipped spec
// and every result of the quick profile against the schemas with python3-jsonschema.
#pragma once

#include <nlohmann/json.hpp>

namespace magpend {

// JSON Schema (draft-07) of an experiment spec as YAML parses it (numbers may be expressions
// such as "pi/6", so a number is a number or a string).
nlohmann::json SpecSchema();
// JSON Schema of result.json (the keys every result has, and their types).
nlohmann::json ResultSchema();
// JSON Schema of a report's manifest.json.
nlohmann::json ManifestSchema();

}  // namespace magpend
