// markup.hpp: whether a label is valid Pango markup (every title, axis label and legend entry is
// drawn as markup: θ̇, I<sub>m</sub>), checked by Pango's own parser. Apart from the renderer, so
// that the spec reader can check a spec's labels before anything is drawn without Cairo.
//
//   if (std::string why = plot::MarkupProblem("I<sub>m"); !why.empty()) ...;  // unclosed tag
#pragma once

#include <string>

namespace magpend::plot {

// "" when `markup` is valid Pango markup, else Pango's reason.
std::string MarkupProblem(const std::string& markup);

}  // namespace magpend::plot
