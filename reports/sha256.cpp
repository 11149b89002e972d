#include "reports/sha256.hpp"

#include <glib.h>

#include <algorithm>
#include <memory>
#include <stdexcept>

namespace magpend {

std::string Sha256Hex(std::string_view bytes) {
  // g_checksum_update takes a signed length: fed in chunks, any size fits.
  std::unique_ptr<GChecksum, void (*)(GChecksum*)> c(g_checksum_new(G_CHECKSUM_SHA256),
                                                     g_checksum_free);
  if (!c) throw std::runtime_error("GLib has no SHA-256");
  constexpr std::size_t kChunk = std::size_t{1} << 30;
  for (std::size_t at = 0; at < bytes.size(); at += kChunk) {
    const std::size_t n = std::min(kChunk, bytes.size() - at);
    g_checksum_update(c.get(), reinterpret_cast<const guchar*>(bytes.data() + at),
                      static_cast<gssize>(n));
  }
  return g_checksum_get_string(c.get());
}

}  // namespace magpend
