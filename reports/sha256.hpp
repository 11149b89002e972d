// sha256.hpp: SHA-256 (FIPS 180-4) of bytes, as 64 lowercase hex digits, computed by GLib's
// GChecksum (GLib comes with Pango, which the figures and the PDF use already).
//
// For the report's manifest and provenance (spec hashes, artifact hashes). It lives in reports/,
// the only user, because core/ does not depend on GLib; tested against the FIPS 180-2 examples.
//
//   std::string h = Sha256Hex("abc");  // "ba7816bf…15ad"
#pragma once

#include <string>
#include <string_view>

namespace magpend {

std::string Sha256Hex(std::string_view bytes);

}  // namespace magpend
