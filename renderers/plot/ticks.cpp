#include "renderers/plot/ticks.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <limits>

namespace magpend::plot {

double ScaleForward(Scale scale, double value) {
  if (scale == Scale::kLinear) return value;
  return value > 0.0 ? std::log10(value) : std::numeric_limits<double>::quiet_NaN();
}

double ScaleInverse(Scale scale, double scaled) {
  return scale == Scale::kLinear ? scaled : std::pow(10.0, scaled);
}

double NiceStep(double lo, double hi, int target_count) {
  assert(hi > lo && target_count >= 2);
  const double span = hi - lo;
  const double raw = span / static_cast<double>(target_count - 1);
  const double base = std::pow(10.0, std::floor(std::log10(raw)));
  double best = 0.0;
  double best_score = std::numeric_limits<double>::infinity();
  // Candidates around the raw step; the tick count of each is what a reader sees.
  for (double decade : {base / 10.0, base, base * 10.0}) {
    for (double m : {1.0, 2.0, 5.0}) {
      const double step = m * decade;
      const double count = std::floor(hi / step + 1e-9) - std::ceil(lo / step - 1e-9) + 1.0;
      if (count < 2.0) continue;
      const double score = std::abs(count - static_cast<double>(target_count));
      if (score < best_score - 1e-12 || (std::abs(score - best_score) <= 1e-12 && step > best)) {
        best = step;
        best_score = score;
      }
    }
  }
  return best > 0.0 ? best : base;
}

namespace {

// Replaces a leading '-' by U+2212 (the typographic minus).
std::string WithMinus(std::string s) {
  if (!s.empty() && s[0] == '-') s.replace(0, 1, "\u2212");
  return s;
}

std::string Scientific(double value, double step) {
  if (value == 0.0) return "0";
  const int exponent = static_cast<int>(std::floor(std::log10(std::abs(value)) + 1e-9));
  const double mantissa = value / std::pow(10.0, exponent);
  // Enough mantissa digits to tell neighbouring ticks apart.
  int digits = std::max(0, exponent - static_cast<int>(std::floor(std::log10(step) + 1e-9)));
  digits = std::min(digits, 6);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, mantissa);
  std::string m = buf;
  if (m.find('.') != std::string::npos) {
    while (!m.empty() && m.back() == '0') m.pop_back();
    if (!m.empty() && m.back() == '.') m.pop_back();
  }
  std::string out = WithMinus(m);
  if (out == "1" || out == "\u22121") {
    out = out == "1" ? std::string() : std::string("\u2212");
  } else {
    out.append("×");
  }
  out.append("10<sup>");
  out.append(WithMinus(std::to_string(exponent)));
  out.append("</sup>");
  return out;
}

}  // namespace

std::string FormatLinearTick(double value, double step) {
  if (std::abs(value) < step * 1e-9) return "0";
  if (std::abs(value) >= 1e5 || step < 1e-3) return Scientific(value, step);
  const int decimals = std::max(0, -static_cast<int>(std::floor(std::log10(step) + 1e-9)));
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  return WithMinus(buf);
}

namespace {

TickSet LinearTicks(double lo, double hi, int target_count) {
  TickSet t;
  t.step = NiceStep(lo, hi, target_count);
  const double step = t.step;
  const long first = static_cast<long>(std::ceil(lo / step - 1e-9));
  const long last = static_cast<long>(std::floor(hi / step + 1e-9));
  for (long k = first; k <= last; ++k) {
    const double v = static_cast<double>(k) * step;
    t.major.push_back(v);
    t.labels.push_back(FormatLinearTick(v, step));
  }
  // A mantissa-2 step divides into 4 minors, 1 and 5 into 5.
  const double mantissa = step / std::pow(10.0, std::floor(std::log10(step) + 1e-9));
  const int parts = std::lround(mantissa) == 2 ? 4 : 5;
  const double minor_step = step / parts;
  const long mfirst = static_cast<long>(std::ceil(lo / minor_step - 1e-9));
  const long mlast = static_cast<long>(std::floor(hi / minor_step + 1e-9));
  for (long k = mfirst; k <= mlast; ++k) {
    if (k % parts == 0) continue;
    t.minor.push_back(static_cast<double>(k) * minor_step);
  }
  return t;
}

TickSet LogTicks(double lo, double hi, int target_count) {
  const double llo = std::log10(lo);
  const double lhi = std::log10(hi);
  const int kfirst = static_cast<int>(std::ceil(llo - 1e-9));
  const int klast = static_cast<int>(std::floor(lhi + 1e-9));
  if (klast - kfirst + 1 < 2) {
    // Less than two decades inside: linear ticks read better (matplotlib does the same).
    TickSet t = LinearTicks(lo, hi, target_count);
    t.minor.clear();
    for (int k = kfirst - 1; k <= klast; ++k) {
      for (int m = 1; m <= 9; ++m) {
        const double v = m * std::pow(10.0, k);
        if (v >= lo * (1 - 1e-12) && v <= hi * (1 + 1e-12)) t.minor.push_back(v);
      }
    }
    return t;
  }
  TickSet t;
  const int decades = klast - kfirst + 1;
  const int every = std::max(1, static_cast<int>(std::ceil(static_cast<double>(decades) /
                                                           static_cast<double>(target_count))));
  t.step = every;
  for (int k = kfirst; k <= klast; ++k) {
    const double v = std::pow(10.0, k);
    if ((k - kfirst) % every != 0) {
      t.minor.push_back(v);
      continue;
    }
    t.major.push_back(v);
    if (k == 0) {
      t.labels.emplace_back("1");
    } else {
      std::string label = "10<sup>";
      label.append(WithMinus(std::to_string(k)));
      label.append("</sup>");
      t.labels.push_back(std::move(label));
    }
  }
  if (every == 1) {
    for (int k = kfirst - 1; k <= klast; ++k) {
      for (int m = 2; m <= 9; ++m) {
        const double v = m * std::pow(10.0, k);
        if (v >= lo * (1 - 1e-12) && v <= hi * (1 + 1e-12)) t.minor.push_back(v);
      }
    }
    std::sort(t.minor.begin(), t.minor.end());
  }
  return t;
}

}  // namespace

TickSet ComputeTicks(Scale scale, double lo, double hi, int target_count) {
  assert(hi > lo);
  target_count = std::max(target_count, 2);
  return scale == Scale::kLinear ? LinearTicks(lo, hi, target_count)
                                 : LogTicks(lo, hi, target_count);
}

}  // namespace magpend::plot
