#include "pipeline/spec/limits.hpp"

#include <algorithm>
#include <cstdlib>

#include "core/model/expression.hpp"
#include "renderers/figures/render_spec.hpp"

namespace magpend {
namespace {

std::string Megabytes(double bytes) { return Cost::Num(bytes / (1024.0 * 1024.0)) + " MB"; }

}  // namespace

CostLimits LimitsFromEnvironment(std::vector<std::string>* problems) {
  CostLimits l;
  for (auto [name, field] : {std::pair{"MAGPEND_MAX_STEPS", &CostLimits::max_steps},
                             std::pair{"MAGPEND_MAX_MEMORY_MB", &CostLimits::max_memory_mb},
                             std::pair{"MAGPEND_MAX_PIXELS", &CostLimits::max_pixels}}) {
    const char* text = std::getenv(name);
    if (text == nullptr || *text == '\0') continue;
    try {
      const double v = EvaluateExpression(text);
      if (v > 0) {
        l.*field = v;
        continue;
      }
    } catch (const ExpressionError&) {
    }
    problems->push_back(std::string("environment variable ") + name + "='" + text +
                        "' is not a positive number");
  }
  return l;
}

Cost RenderCost(const RenderSpec& r) {
  Cost c;
  if (!r.enabled) return c;
  // The page, as the PNG surface (and a dense scatter's image in SVG or PDF) is drawn.
  const double page = (r.width_mm / 25.4 * r.dpi) * (r.height_mm / 25.4 * r.dpi);
  c.pixels = page;
  c.bytes = 4.0 * page;
  // 3-D panels: at most 1800 × 1800 pixels, supersampled up to 4096 pixels a side.
  if (std::any_of(r.figures.begin(), r.figures.end(), figures::IsSceneFigure)) {
    const double side = std::min(1800.0 * r.scene.supersample, 4096.0);
    c.pixels = std::max(c.pixels, side * side);
    c.bytes += 4.0 * side * side;
  }
  // An animation keeps its frames (520 × at most 720 pixels) until they are encoded.
  if (r.scene.animation) c.bytes += r.scene.animation_frames * 520.0 * 720.0 * 4.0;
  return c;
}

std::string CheckCost(const Cost& cost, const CostLimits& limits, std::string* part) {
  const std::string how = cost.what.empty() ? "" : " (" + cost.what + ")";
  if (cost.steps > limits.max_steps) {
    *part = "steps";
    return "estimated at about " + Cost::Num(cost.steps) + " integration steps" + how +
           ", more than the limit of " + Cost::Num(limits.max_steps) +
           "; make the grid, sweep or window smaller, or raise the limit with limits.max_steps in "
           "the spec or MAGPEND_MAX_STEPS in the environment";
  }
  if (cost.pixels > limits.max_pixels) {
    *part = "pixels";
    return "the figure would be drawn on about " + Cost::Num(cost.pixels) +
           " pixels, more than the limit of " + Cost::Num(limits.max_pixels) +
           "; lower width_mm, height_mm or dpi, or raise the limit with limits.max_pixels in the "
           "spec or MAGPEND_MAX_PIXELS in the environment";
  }
  if (cost.bytes > limits.max_memory_mb * 1024.0 * 1024.0) {
    *part = "memory";
    return "estimated to need about " + Megabytes(cost.bytes) + " of memory" + how +
           ", more than the limit of " + Cost::Num(limits.max_memory_mb) +
           " MB; make it smaller, or raise the limit with limits.max_memory_mb in the spec or "
           "MAGPEND_MAX_MEMORY_MB in the environment";
  }
  return "";
}

std::string DescribeCost(const Cost& cost) {
  std::string s = "about " + Cost::Num(cost.steps) + " integration steps";
  if (!cost.what.empty()) s += " (" + cost.what + ")";
  s += ", " + Megabytes(cost.bytes) + " of memory";
  if (cost.pixels > 0) s += ", " + Cost::Num(cost.pixels) + " pixels";
  return s;
}

}  // namespace magpend
