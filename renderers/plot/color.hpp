// color.hpp: colours, the paper's period-code palette, viridis and a colour-blind-safe cycle.
//
// Colours are straight (non-premultiplied) RGBA in [0, 1]. `PeriodCodePalette()` reproduces the
// colour code of the paper's bifurcation/basin maps exactly (white = no oscillation, black = P1,
// magenta = P2, red = P3, green = P4, cyan = P5..P10, blue = P>10 or chaos) plus grey for a failed
// run. `Viridis()` is the 256-entry table of van der Walt & Smith (mpl-colormaps, CC0), linearly
// interpolated. `CycleStyle(i)` follows Okabe & Ito (2008), "Color Universal Design".
//
//   plot::Rgba c = plot::Viridis().At(0.5);                   // perceptually uniform ramp
//   plot::Rgba p2 = plot::PeriodCodePalette().colors[plot::PeriodCodeIndex(2)];  // magenta
//   plot::CycleEntry s = plot::CycleStyle(1, /*vary_dash_and_marker=*/true);
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace magpend::plot {

struct Rgba {
  double r = 0.0;  // red, [0, 1]
  double g = 0.0;  // green, [0, 1]
  double b = 0.0;  // blue, [0, 1]
  double a = 1.0;  // opacity, [0, 1]
  bool operator==(const Rgba&) const = default;
};

// From 0xRRGGBB (opaque).
Rgba FromHex(std::uint32_t rgb);
// Packs to 0xAARRGGBB with each channel rounded to 8 bits (what a PNG pixel holds).
std::uint32_t ToArgb32(const Rgba& c);

namespace colors {
inline constexpr Rgba kBlack{0, 0, 0, 1};
inline constexpr Rgba kWhite{1, 1, 1, 1};
inline constexpr Rgba kGrey{0.5, 0.5, 0.5, 1};
inline constexpr Rgba kLightGrey{0.85, 0.85, 0.85, 1};
inline constexpr Rgba kTransparent{0, 0, 0, 0};
}  // namespace colors

// A continuous colormap: anchors equally spaced on [0, 1], linear interpolation between them.
class Colormap {
 public:
  explicit Colormap(std::vector<Rgba> anchors, std::string name);
  // t outside [0, 1] is clamped; NaN gives `bad`.
  Rgba At(double t) const;
  const std::string& name() const { return name_; }
  Rgba bad = colors::kLightGrey;  // colour of NaN values

 private:
  std::vector<Rgba> anchors_;
  std::string name_;
};

const Colormap& Viridis();

// A categorical palette: index i has colors[i] and a legend name names[i] (Pango markup).
struct CategoricalPalette {
  std::vector<Rgba> colors{};        // one per category
  std::vector<std::string> names{};  // legend/colorbar label per category, same length as colors
  Rgba out_of_range = colors::kLightGrey;  // colour of an index outside [0, size)
  Rgba At(int index) const;
};

// Category indices of the period code, in palette order.
enum class PeriodCode : int {
  kNoOscillation = 0,    // white
  kP1 = 1,               // black
  kP2 = 2,               // magenta
  kP3 = 3,               // red
  kP4 = 4,               // green
  kP5To10 = 5,           // cyan
  kAboveP10OrChaos = 6,  // blue
  kFailed = 7,           // grey: the integration of this point failed
};
const CategoricalPalette& PeriodCodePalette();
// Palette index of a detected period: 0 → no oscillation, 1..4 → P1..P4, 5..10 → P5–P10,
// > 10 or negative (chaos, no period found) → P>10/chaos.
int PeriodCodeIndex(int period);

// A colour-blind-safe default cycle (Okabe–Ito, without yellow, which is too light on white).
enum class Dash { kSolid, kDashed, kDotted, kDashDot };
enum class MarkerShape { kNone, kCircle, kCross, kSquare, kTriangle, kPlus, kDiamond };
struct CycleEntry {
  Rgba color{};
  Dash dash = Dash::kSolid;
  MarkerShape marker = MarkerShape::kNone;
};
// Entry i (wraps). With vary_dash_and_marker the dash and marker change too, so that the series
// stay distinguishable in grey print.
CycleEntry CycleStyle(int index, bool vary_dash_and_marker = false);
int CycleSize();

}  // namespace magpend::plot
