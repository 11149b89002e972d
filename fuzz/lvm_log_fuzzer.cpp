// libFuzzer target: the LabVIEW LVM reader (core/io/lvm). The first byte picks the channel map
// (the rig's, an angle in degrees by name, or an angle in radians by index with one current) and
// the names' encoding (UTF-8 or Windows-1250); the rest is the file. Any input is either a log or
// a LogError naming the file and line.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/io/encoder_log.hpp"
#include "core/io/lvm.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  magpend::LvmChannels channels = magpend::WrittenLvmChannels(4000);
  if (data[0] % 3 == 1) channels = {.angle = "Theta", .angle_unit = "deg"};
  if (data[0] % 3 == 2) channels = {.angle = "#1", .angle_unit = "rad", .current_1 = "I1"};
  if ((data[0] / 3) % 2 == 1) channels.encoding = "windows-1250";
  try {
    magpend::ParseLvm(std::string(reinterpret_cast<const char*>(data) + 1, size - 1), "fuzz.lvm",
                      channels);
  } catch (const magpend::LogError&) {
  }
  return 0;
}
