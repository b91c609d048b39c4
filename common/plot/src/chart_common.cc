#include "chart_common.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace cograsp {
namespace {

/// The nice step (1, 2, 2.5, 5 x 10^k) nearest to @p raw (on a log scale).
double NiceStep(double raw) {
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw) + 1e-12));
  const double f = raw / magnitude;
  const double nice = f < 1.45 ? 1.0 : f < 2.25 ? 2.0 : f < 3.5 ? 2.5 : f < 7.5 ? 5.0 : 10.0;
  return nice * magnitude;
}

}  // namespace

Rgb SeriesColor(int index) {
  static constexpr Rgb kPalette[] = {{31, 119, 180}, {255, 127, 14}, {44, 160, 44},
                                     {214, 39, 40},  {148, 103, 189}, {140, 86, 75},
                                     {227, 119, 194}, {127, 127, 127}};
  constexpr int n = sizeof(kPalette) / sizeof(kPalette[0]);
  return kPalette[((index % n) + n) % n];
}

std::vector<double> NiceTicks(double lo, double hi, int target_count) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) {
    throw std::invalid_argument("plot: tick range is not finite");
  }
  if (hi < lo) std::swap(lo, hi);
  if (hi == lo) return {lo};
  const double step = NiceStep((hi - lo) / std::max(1, target_count - 1));
  std::vector<double> ticks;
  const long first = static_cast<long>(std::ceil(lo / step - 1e-9));
  const long last = static_cast<long>(std::floor(hi / step + 1e-9));
  for (long k = first; k <= last; ++k) ticks.push_back(k == 0 ? 0.0 : k * step);
  return ticks;
}

namespace internal {

std::pair<double, double> NiceRange(double lo, double hi, int target_count) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) {
    throw std::invalid_argument("plot: data range is not finite");
  }
  if (hi < lo) std::swap(lo, hi);
  if (hi - lo <= 1e-12 * std::max(1.0, std::abs(lo))) {
    const double pad = lo != 0.0 ? 0.1 * std::abs(lo) : 1.0;
    lo -= pad;
    hi += pad;
  }
  const double step = NiceStep((hi - lo) / std::max(1, target_count - 1));
  return {std::floor(lo / step + 1e-9) * step, std::ceil(hi / step - 1e-9) * step};
}

std::string TypographicMinus(const std::string& text) {
  std::string out;
  for (char c : text) out += c == '-' ? std::string("\u2212") : std::string(1, c);
  return out;
}

double TickStep(const std::vector<double>& ticks) {
  return ticks.size() >= 2 ? ticks[1] - ticks[0] : 1.0;
}

std::string FormatTick(double value, double step) {
  char buffer[64];
  step = std::abs(step);
  if (std::abs(value) < 1e-9 * std::max(step, 1e-300)) value = 0.0;
  if (std::abs(value) >= 1e6 || (step > 0 && step < 1e-5)) {
    std::snprintf(buffer, sizeof(buffer), "%g", value);
    return TypographicMinus(buffer);
  }
  int decimals = 0;
  while (decimals < 6) {
    const double scaled = step * std::pow(10.0, decimals);
    if (std::abs(scaled - std::round(scaled)) < 1e-6 * std::max(1.0, scaled)) break;
    ++decimals;
  }
  std::snprintf(buffer, sizeof(buffer), "%.*f", decimals, value);
  std::string text = buffer;
  if (text.find_first_not_of("-0.") == std::string::npos && text[0] == '-') text.erase(0, 1);
  return TypographicMinus(text);
}

std::string FormatValue(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.3g", value == 0.0 ? 0.0 : value);
  return TypographicMinus(buffer);
}

int MaxTextWidth(const std::vector<std::string>& labels, double size_px) {
  int width = 0;
  for (const std::string& label : labels) width = std::max(width, MeasureText(label, size_px).width);
  return width;
}

std::vector<std::string> TickLabels(const std::vector<double>& ticks) {
  std::vector<std::string> labels;
  const double step = TickStep(ticks);
  for (double t : ticks) labels.push_back(FormatTick(t, step));
  return labels;
}

void DrawTitle(Canvas& canvas, const std::string& title, int x0, int x1, int top) {
  if (title.empty()) return;
  TextStyle style;
  style.size_px = kTitleSize;
  style.align = TextAlign::kCenter;
  style.valign = TextVAlign::kTop;
  // Centred over the plot, but kept inside the image; a title wider than the
  // image is set smaller, in half-pixel steps down to 8 px.
  const int available = canvas.width() - 8;
  while (style.size_px > 8.0 && MeasureText(title, style.size_px).width > available) {
    style.size_px -= 0.5;
  }
  const double half = 0.5 * MeasureText(title, style.size_px).width;
  const double centre = std::min(canvas.width() - half - 4.0,
                                 std::max(half + 4.0, 0.5 * (x0 + x1)));
  canvas.DrawText(title, centre, top, style);
}

void DrawYTicks(Canvas& canvas, const AxisMap& map, const std::vector<double>& ticks) {
  const std::vector<std::string> labels = TickLabels(ticks);
  TextStyle style;
  style.size_px = kTickSize;
  style.align = TextAlign::kRight;
  style.valign = TextVAlign::kMiddle;
  for (size_t k = 0; k < ticks.size(); ++k) {
    const int row = static_cast<int>(std::floor(map.Y(ticks[k])));
    const int clamped = std::min(map.plot.y1 - 1, std::max(map.plot.y0, row));
    canvas.DrawHLine(map.plot.x0 + 1, map.plot.x1 - 2, clamped, colors::kGrid);
    canvas.DrawHLine(map.plot.x0 - kTickLength, map.plot.x0 - 1, clamped, colors::kText);
    canvas.DrawText(labels[k], map.plot.x0 - kTickLength - 4, clamped + 0.5, style);
  }
}

void DrawXTicks(Canvas& canvas, const AxisMap& map, const std::vector<double>& ticks) {
  const std::vector<std::string> labels = TickLabels(ticks);
  TextStyle style;
  style.size_px = kTickSize;
  style.align = TextAlign::kCenter;
  style.valign = TextVAlign::kTop;
  for (size_t k = 0; k < ticks.size(); ++k) {
    const int col = static_cast<int>(std::floor(map.X(ticks[k])));
    const int clamped = std::min(map.plot.x1 - 1, std::max(map.plot.x0, col));
    canvas.DrawVLine(clamped, map.plot.y0 + 1, map.plot.y1 - 2, colors::kGrid);
    canvas.DrawVLine(clamped, map.plot.y1, map.plot.y1 + kTickLength - 1, colors::kText);
    canvas.DrawText(labels[k], clamped + 0.5, map.plot.y1 + kTickLength + 3, style);
  }
}

void DrawFrame(Canvas& canvas, const PixelRect& plot) {
  canvas.StrokeRect(PixelRect{plot.x0 - 1, plot.y0 - 1, plot.x1 + 1, plot.y1 + 1}, colors::kText);
}

void DrawYLabel(Canvas& canvas, const std::string& label, int left, const PixelRect& plot) {
  if (label.empty()) return;
  TextStyle style;
  style.size_px = kLabelSize;
  style.align = TextAlign::kCenter;
  style.valign = TextVAlign::kTop;
  style.rotated = true;
  canvas.DrawText(label, left, 0.5 * (plot.y0 + plot.y1), style);
}

namespace {
constexpr int kLegendPad = 8;
constexpr int kLegendRow = 22;
constexpr int kSwatchWidth = 28;
}  // namespace

std::pair<int, int> LegendSize(const std::vector<LegendEntry>& entries) {
  std::vector<std::string> labels;
  for (const LegendEntry& e : entries) labels.push_back(e.label);
  const int width = 2 * kLegendPad + kSwatchWidth + 8 + MaxTextWidth(labels, kLegendSize);
  const int height = 2 * kLegendPad + static_cast<int>(entries.size()) * kLegendRow;
  return {width, height};
}

PixelRect DrawLegend(Canvas& canvas, const std::vector<LegendEntry>& entries, int x, int y) {
  const auto [width, height] = LegendSize(entries);
  const PixelRect box{x, y, x + width, y + height};
  canvas.FillRect(box, colors::kWhite);
  canvas.StrokeRect(box, Rgb{160, 160, 160});
  TextStyle style;
  style.size_px = kLegendSize;
  style.valign = TextVAlign::kMiddle;
  for (size_t k = 0; k < entries.size(); ++k) {
    const LegendEntry& e = entries[k];
    const double cy = y + kLegendPad + (k + 0.5) * kLegendRow;
    const int sx = x + kLegendPad;
    if (e.symbol) {
      e.symbol(canvas, sx + 0.5 * kSwatchWidth, cy);
    } else if (e.box) {
      canvas.FillRect(PixelRect{sx, static_cast<int>(cy) - 7, sx + kSwatchWidth,
                                static_cast<int>(cy) + 7},
                      e.color);
    } else {
      canvas.DrawLine(sx, cy, sx + kSwatchWidth, cy, e.color, 2.0);
      DrawPointMarker(canvas, e.marker, sx + 0.5 * kSwatchWidth, cy, 4.0, e.color);
    }
    canvas.DrawText(e.label, sx + kSwatchWidth + 8, cy, style);
  }
  return box;
}

void DrawPointMarker(Canvas& canvas, PointMarker marker, double cx, double cy, double radius,
                     Rgb color) {
  switch (marker) {
    case PointMarker::kNone:
      return;
    case PointMarker::kCircle:
      canvas.FillCircle(cx, cy, radius, color);
      return;
    case PointMarker::kSquare: {
      const double a = 0.9 * radius;
      canvas.FillPolygon({{cx - a, cy - a}, {cx + a, cy - a}, {cx + a, cy + a}, {cx - a, cy + a}},
                         color);
      return;
    }
    case PointMarker::kDiamond: {
      const double a = 1.35 * radius;
      canvas.FillPolygon({{cx, cy - a}, {cx + a, cy}, {cx, cy + a}, {cx - a, cy}}, color);
      return;
    }
  }
}

}  // namespace internal
}  // namespace cograsp

namespace cograsp {
namespace internal {
namespace {
constexpr int kOuterMargin = 16;
constexpr int kLabelGap = 10;

int TitleBlock(const std::string& title) {
  return title.empty() ? 0 : MeasureText(title, kTitleSize).height + 14;
}
int TickRowHeight() { return kTickLength + 3 + MeasureText("0", kTickSize).height; }
}  // namespace

PixelRect ChartPlotRect(int width, int height, const std::string& title,
                        const std::string& x_label, const std::string& y_label,
                        const std::vector<std::string>& y_tick_labels, int legend_width) {
  const int label_h = MeasureText("Ag", kLabelSize).height;
  const int left = kOuterMargin + (y_label.empty() ? 0 : label_h + kLabelGap) +
                   MaxTextWidth(y_tick_labels, kTickSize) + kTickLength + 6;
  const int top = kOuterMargin + TitleBlock(title) + 4;
  const int bottom = TickRowHeight() + (x_label.empty() ? 0 : kLabelGap + label_h) + kOuterMargin;
  const int right = legend_width > 0 ? legend_width + 2 * kOuterMargin : 2 * kOuterMargin;
  const PixelRect plot{left, top, width - right, height - bottom};
  if (plot.width() < 50 || plot.height() < 50) {
    throw std::invalid_argument("plot: chart " + std::to_string(width) + "x" +
                                std::to_string(height) + " leaves no room for the data area");
  }
  return plot;
}

void DrawChartLabels(Canvas& canvas, const PixelRect& plot, const std::string& title,
                     const std::string& x_label, const std::string& y_label) {
  DrawTitle(canvas, title, plot.x0, plot.x1, kOuterMargin);
  DrawYLabel(canvas, y_label, kOuterMargin, plot);
  if (x_label.empty()) return;
  TextStyle style;
  style.size_px = kLabelSize;
  style.align = TextAlign::kCenter;
  style.valign = TextVAlign::kTop;
  canvas.DrawText(x_label, 0.5 * (plot.x0 + plot.x1), plot.y1 + TickRowHeight() + kLabelGap,
                  style);
}

void ValidateChartSize(const char* what, int width, int height) {
  if (width < 200 || height < 200 || width > 8000 || height > 8000) {
    throw std::invalid_argument(std::string("plot: ") + what + " width/height " +
                                std::to_string(width) + "x" + std::to_string(height) +
                                " outside [200, 8000]");
  }
}

}  // namespace internal
}  // namespace cograsp
