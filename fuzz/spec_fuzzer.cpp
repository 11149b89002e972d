// libFuzzer target: the spec reader (pipeline/spec: yaml-cpp, MapReader, every analysis kind's
// Read and Estimate). Any input is either a valid spec or a SpecError listing its problems.
#include <cstddef>
#include <cstdint>
#include <string>

#include "pipeline/spec/spec.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    magpend::ParseSpec(std::string(reinterpret_cast<const char*>(data), size), "fuzz.yaml");
  } catch (const magpend::SpecError&) {
  }
  return 0;
}
