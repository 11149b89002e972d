// sha256.hpp: SHA-256 (FIPS 180-4) of bytes, as 64 lowercase hex digits.
//
// For the report's manifest and provenance (spec hashes, artifact hashes). Small enough that a
// library dependency would not serve better; tested against the FIPS 180-2 example vectors.
//
//   std::string h = Sha256Hex("abc");  // "ba7816bf…15ad"
#pragma once

#include <string>
#include <string_view>

namespace magpend {

std::string Sha256Hex(std::string_view bytes);

}  // namespace magpend
