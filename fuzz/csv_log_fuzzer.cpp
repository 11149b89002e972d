// libFuzzer target: magpend's CSV log reader (core/io/encoder_log). Any input is either a log or a
// LogError naming the file and line.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/io/encoder_log.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    magpend::ParseEncoderLog(std::string(reinterpret_cast<const char*>(data), size), "fuzz.csv");
  } catch (const magpend::LogError&) {
  }
  return 0;
}
