#include "renderers/plot/markup.hpp"

#include <pango/pango.h>

namespace magpend::plot {

std::string MarkupProblem(const std::string& markup) {
  GError* error = nullptr;
  if (pango_parse_markup(markup.c_str(), static_cast<int>(markup.size()), 0, nullptr, nullptr,
                         nullptr, &error))
    return "";
  std::string why = error != nullptr ? error->message : "not valid markup";
  if (error != nullptr) g_error_free(error);
  return why;
}

}  // namespace magpend::plot
