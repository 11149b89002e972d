// libFuzzer target: the LabVIEW LVM reader (core/io/encoder_log). The first byte picks the channel
// map (the rig's, or an angle in degrees or radians without currents); the rest is the file. Any
// input is either a log or a LogError naming the file and line.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/io/encoder_log.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  magpend::LvmChannels channels = magpend::WrittenLvmChannels(4000);
  if (data[0] % 3 == 1) channels = {.angle = "Theta", .angle_unit = "deg"};
  if (data[0] % 3 == 2) channels = {.angle = "Encoder", .angle_unit = "rad", .current_1 = "I1"};
  try {
    magpend::ParseLvm(std::string(reinterpret_cast<const char*>(data) + 1, size - 1), "fuzz.lvm",
                      channels);
  } catch (const magpend::LogError&) {
  }
  return 0;
}
