#include "renderers/plot/figure.hpp"

#include <cassert>
#include <string>

namespace magpend::plot {

Axes& Axes::Add(Artist artist) {
  artists_.push_back(std::move(artist));
  return *this;
}

bool FigureOptions::IsValid(std::string* why) const {
  auto fail = [why](const char* msg) {
    if (why != nullptr) *why = msg;
    return false;
  };
  if (!(width_mm > 10.0 && width_mm < 2000.0)) return fail("width_mm must be in (10, 2000)");
  if (!(height_mm > 10.0 && height_mm < 2000.0)) return fail("height_mm must be in (10, 2000)");
  if (!(dpi >= 10.0 && dpi <= 2400.0)) return fail("dpi must be in [10, 2400]");
  if (!(font_size_pt >= 3.0 && font_size_pt <= 72.0))
    return fail("font_size_pt must be in [3, 72]");
  if (!(padding_mm >= 0.0 && padding_mm < 50.0)) return fail("padding_mm must be in [0, 50)");
  if (font_family.empty()) return fail("font_family is empty");
  return true;
}

Figure::Figure(FigureOptions options, int rows, int cols)
    : options_(std::move(options)), rows_(rows), cols_(cols) {
  assert(rows >= 1 && cols >= 1);
  axes_.resize(static_cast<std::size_t>(rows) * cols);
}

Axes& Figure::At(int row, int col) {
  assert(row >= 0 && row < rows_ && col >= 0 && col < cols_);
  return axes_[static_cast<std::size_t>(row) * cols_ + col];
}

const Axes& Figure::At(int row, int col) const {
  assert(row >= 0 && row < rows_ && col >= 0 && col < cols_);
  return axes_[static_cast<std::size_t>(row) * cols_ + col];
}

namespace {

struct ArtistCheck {
  std::string* msg;
  bool operator()(const Line& a) const { return Same(a.x.size(), a.y.size(), "Line"); }
  bool operator()(const Scatter& a) const { return Same(a.x.size(), a.y.size(), "Scatter"); }
  bool operator()(const Stem& a) const { return Same(a.x.size(), a.y.size(), "Stem"); }
  bool operator()(const FilledBand& a) const {
    return Same(a.x.size(), a.y_low.size(), "FilledBand") &&
           Same(a.x.size(), a.y_high.size(), "FilledBand");
  }
  bool operator()(const Heatmap& a) const {
    if (a.nx == 0 || a.ny == 0 || a.values.size() != a.nx * a.ny) {
      *msg = "Heatmap: values.size() must be nx * ny > 0";
      return false;
    }
    if (!(a.x_max > a.x_min) || !(a.y_max > a.y_min)) {
      *msg = "Heatmap: extent must have x_max > x_min and y_max > y_min";
      return false;
    }
    if (a.mapping == Heatmap::Mapping::kCategorical && a.palette.colors.empty()) {
      *msg = "Heatmap: categorical mapping needs a non-empty palette";
      return false;
    }
    return true;
  }
  bool operator()(const Text&) const { return true; }
  bool operator()(const Image& a) const {
    if (a.width <= 0 || a.height <= 0 ||
        a.argb.size() != static_cast<std::size_t>(a.width) * static_cast<std::size_t>(a.height)) {
      *msg = "Image: argb.size() must be width * height > 0";
      return false;
    }
    if (!(a.x_max > a.x_min) || !(a.y_max > a.y_min)) {
      *msg = "Image: extent must have x_max > x_min and y_max > y_min";
      return false;
    }
    return true;
  }
  bool Same(std::size_t a, std::size_t b, const char* what) const {
    if (a == b) return true;
    *msg = what;
    msg->append(": x and y arrays differ in length (");
    msg->append(std::to_string(a));
    msg->append(" vs ");
    msg->append(std::to_string(b));
    msg->append(")");
    return false;
  }
};

}  // namespace

bool Figure::IsValid(std::string* why) const {
  std::string msg;
  auto fail = [&](std::string prefix) {
    if (why != nullptr) *why = prefix.append(msg);
    return false;
  };
  if (!options_.IsValid(&msg)) return fail("FigureOptions: ");
  for (std::size_t i = 0; i < axes_.size(); ++i) {
    const Axes& ax = axes_[i];
    std::string panel = "panel ";
    panel.append(std::to_string(i));
    panel.append(": ");
    for (const AxisOptions* o : {&ax.x, &ax.y}) {
      const bool fixed = !std::isnan(o->min) && !std::isnan(o->max);
      if ((fixed && !(o->max > o->min)) ||
          (o->scale == Scale::kLog &&
           ((!std::isnan(o->min) && o->min <= 0.0) || (!std::isnan(o->max) && o->max <= 0.0)))) {
        msg = "axis limits must satisfy min < max (and > 0 on a log scale)";
        return fail(panel);
      }
    }
    for (const Artist& a : ax.artists()) {
      const auto* h = std::get_if<Heatmap>(&a);
      if (h != nullptr && ((ax.x.scale == Scale::kLog && h->x_min <= 0.0) ||
                           (ax.y.scale == Scale::kLog && h->y_min <= 0.0))) {
        msg = "Heatmap extent must be > 0 along a log axis";
        return fail(panel);
      }
      if (!std::visit(ArtistCheck{&msg}, a)) return fail(panel);
    }
  }
  return true;
}

}  // namespace magpend::plot
