#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "chart_common.h"
#include "cograsp/plot/plot.h"

namespace cograsp {
namespace {

using internal::AxisMap;
using internal::kTickLength;
using internal::kTickSize;

constexpr Rgb kErrorBarColor{40, 40, 40};

void Validate(const BarChartSpec& spec) {
  internal::ValidateChartSize("bar chart", spec.width, spec.height);
  if (spec.groups.empty() || spec.series.empty()) {
    throw std::invalid_argument("plot: bar chart needs at least one group and one series");
  }
  for (const BarSeries& s : spec.series) {
    if (s.values.size() != spec.groups.size()) {
      throw std::invalid_argument("plot: bar series '" + s.name + "' values has " +
                                  std::to_string(s.values.size()) + " entries, expected " +
                                  std::to_string(spec.groups.size()) + " (one per group)");
    }
    if (!s.errors.empty() && s.errors.size() != s.values.size()) {
      throw std::invalid_argument("plot: bar series '" + s.name +
                                  "' errors must be empty or one per group");
    }
    for (size_t k = 0; k < s.values.size(); ++k) {
      const double e = s.errors.empty() ? 0.0 : s.errors[k];
      if (!std::isfinite(s.values[k]) || !std::isfinite(e) || e < 0) {
        throw std::invalid_argument("plot: bar series '" + s.name +
                                    "' has a non-finite value or a negative error");
      }
    }
  }
  if (spec.y_min && spec.y_max && !(*spec.y_min < *spec.y_max)) {
    throw std::invalid_argument("plot: bar chart y_min must be below y_max");
  }
}

/// Nice y range covering zero and every value +- error, unless the spec sets it.
std::pair<double, double> YRange(const BarChartSpec& spec) {
  double lo = 0.0, hi = 0.0;
  for (const BarSeries& s : spec.series) {
    for (size_t k = 0; k < s.values.size(); ++k) {
      const double e = s.errors.empty() ? 0.0 : s.errors[k];
      lo = std::min(lo, s.values[k] - e);
      hi = std::max(hi, s.values[k] + e);
    }
  }
  const auto nice = internal::NiceRange(lo, hi);
  return {spec.y_min.value_or(nice.first), spec.y_max.value_or(nice.second)};
}

void DrawGroupLabels(Canvas& canvas, const AxisMap& map, const std::vector<std::string>& groups) {
  TextStyle style;
  style.size_px = 14.0;
  style.align = TextAlign::kCenter;
  style.valign = TextVAlign::kTop;
  for (size_t k = 0; k < groups.size(); ++k) {
    const double x = map.X(k + 0.5);
    canvas.DrawVLine(static_cast<int>(x), map.plot.y1, map.plot.y1 + kTickLength - 1,
                     colors::kText);
    canvas.DrawText(groups[k], x, map.plot.y1 + kTickLength + 3, style);
  }
}

void DrawBars(Canvas& canvas, const AxisMap& map, const BarChartSpec& spec) {
  const double group_width = 0.8;
  const double bar_width = group_width / spec.series.size();
  const int zero_row = static_cast<int>(std::lround(map.Y(0.0)));
  for (size_t s = 0; s < spec.series.size(); ++s) {
    const BarSeries& series = spec.series[s];
    const Rgb color = series.color.value_or(SeriesColor(static_cast<int>(s)));
    for (size_t k = 0; k < series.values.size(); ++k) {
      const double left = k + 0.5 * (1.0 - group_width) + s * bar_width;
      const int x0 = static_cast<int>(std::lround(map.X(left)));
      const int x1 = static_cast<int>(std::lround(map.X(left + bar_width)));
      const int value_row = static_cast<int>(std::lround(map.Y(series.values[k])));
      const int gap = x1 - x0 > 6 ? 1 : 0;
      canvas.FillRect(PixelRect{x0 + gap, std::min(value_row, zero_row), x1 - gap,
                                std::max(value_row, zero_row)},
                      color);
    }
  }
}

void DrawErrorBars(Canvas& canvas, const AxisMap& map, const BarChartSpec& spec) {
  const double bar_width = 0.8 / spec.series.size();
  const double cap = std::min(12.0, 0.25 * bar_width * map.plot.width() / spec.groups.size());
  for (size_t s = 0; s < spec.series.size(); ++s) {
    const BarSeries& series = spec.series[s];
    for (size_t k = 0; k < series.errors.size(); ++k) {
      if (series.errors[k] <= 0.0) continue;
      const double x = map.X(k + 0.1 + (s + 0.5) * bar_width);
      const double y_lo = map.Y(series.values[k] - series.errors[k]);
      const double y_hi = map.Y(series.values[k] + series.errors[k]);
      canvas.DrawLine(x, y_lo, x, y_hi, kErrorBarColor, 1.5);
      canvas.DrawLine(x - cap, y_lo, x + cap, y_lo, kErrorBarColor, 1.5);
      canvas.DrawLine(x - cap, y_hi, x + cap, y_hi, kErrorBarColor, 1.5);
    }
  }
}

}  // namespace

ChartLayout WriteBarChart(const std::string& path, const BarChartSpec& spec) {
  FigureFormatOf(path);  // an unknown extension fails before any drawing
  Validate(spec);
  const auto [y_min, y_max] = YRange(spec);
  const std::vector<double> y_ticks = NiceTicks(y_min, y_max, 7);
  std::vector<internal::LegendEntry> entries;
  for (size_t s = 0; spec.show_legend && s < spec.series.size(); ++s) {
    entries.push_back({spec.series[s].name,
                       spec.series[s].color.value_or(SeriesColor(static_cast<int>(s))), true,
                       PointMarker::kNone, {}});
  }
  const int legend_w = entries.empty() ? 0 : internal::LegendSize(entries).first;
  ChartLayout layout;
  layout.image_width = spec.width;
  layout.image_height = spec.height;
  layout.plot = internal::ChartPlotRect(spec.width, spec.height, spec.title, spec.x_label,
                                        spec.y_label, internal::TickLabels(y_ticks), legend_w);
  layout.x_min = 0.0;
  layout.x_max = static_cast<double>(spec.groups.size());
  layout.y_min = y_min;
  layout.y_max = y_max;
  const AxisMap map{layout.plot, layout.x_min, layout.x_max, y_min, y_max};

  Canvas canvas(spec.width, spec.height);
  internal::DrawYTicks(canvas, map, y_ticks);
  canvas.SetClip(layout.plot);
  DrawBars(canvas, map, spec);
  if (y_min < 0.0 && y_max > 0.0) {
    canvas.DrawHLine(layout.plot.x0, layout.plot.x1 - 1,
                     static_cast<int>(std::lround(map.Y(0.0))) , colors::kText);
  }
  DrawErrorBars(canvas, map, spec);
  canvas.ResetClip();
  internal::DrawFrame(canvas, layout.plot);
  DrawGroupLabels(canvas, map, spec.groups);
  internal::DrawChartLabels(canvas, layout.plot, spec.title, spec.x_label, spec.y_label);
  if (!entries.empty()) {
    layout.legend = internal::DrawLegend(canvas, entries, layout.plot.x1 + 16, layout.plot.y0);
  }
  canvas.Write(path);
  return layout;
}

}  // namespace cograsp
