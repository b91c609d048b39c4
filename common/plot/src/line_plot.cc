#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "chart_common.h"
#include "cograsp/plot/plot.h"

namespace cograsp {
namespace {

using internal::AxisMap;

void Validate(const LinePlotSpec& spec) {
  internal::ValidateChartSize("line plot", spec.width, spec.height);
  if (spec.series.empty()) throw std::invalid_argument("plot: line plot needs a series");
  for (const LineSeries& s : spec.series) {
    if (s.x.empty() || s.x.size() != s.y.size()) {
      throw std::invalid_argument("plot: line series '" + s.name +
                                  "' needs x and y of the same, non-zero length");
    }
    if (!s.y_error.empty() && s.y_error.size() != s.y.size()) {
      throw std::invalid_argument("plot: line series '" + s.name +
                                  "' y_error must be empty or one per point");
    }
    for (size_t k = 0; k < s.x.size(); ++k) {
      const double e = s.y_error.empty() ? 0.0 : s.y_error[k];
      if (!std::isfinite(s.x[k]) || !std::isfinite(s.y[k]) || !std::isfinite(e) || e < 0) {
        throw std::invalid_argument("plot: line series '" + s.name +
                                    "' has a non-finite coordinate or a negative error");
      }
    }
  }
  if ((spec.x_min && spec.x_max && !(*spec.x_min < *spec.x_max)) ||
      (spec.y_min && spec.y_max && !(*spec.y_min < *spec.y_max))) {
    throw std::invalid_argument("plot: line plot axis minimum must be below its maximum");
  }
}

double ErrorAt(const LineSeries& s, size_t k) {
  return s.y_error.empty() || s.error_style == ErrorStyle::kNone ? 0.0 : s.y_error[k];
}

/// [lo, hi] widened by @p margin of its span on each side (a nice range
/// around the value when the span is zero), so no point sits on the frame.
std::pair<double, double> PaddedRange(double lo, double hi, double margin) {
  if (hi - lo <= 1e-12 * std::max(1.0, std::abs(lo))) return internal::NiceRange(lo, hi);
  return {lo - margin * (hi - lo), hi + margin * (hi - lo)};
}

/// Padded ranges of the data (y including the errors), unless the spec sets them.
AxisMap DataRanges(const LinePlotSpec& spec) {
  double x_lo = INFINITY, x_hi = -INFINITY, y_lo = INFINITY, y_hi = -INFINITY;
  for (const LineSeries& s : spec.series) {
    for (size_t k = 0; k < s.x.size(); ++k) {
      x_lo = std::min(x_lo, s.x[k]);
      x_hi = std::max(x_hi, s.x[k]);
      y_lo = std::min(y_lo, s.y[k] - ErrorAt(s, k));
      y_hi = std::max(y_hi, s.y[k] + ErrorAt(s, k));
    }
  }
  const auto x = PaddedRange(x_lo, x_hi, 0.03);
  const auto y = PaddedRange(y_lo, y_hi, 0.06);
  return AxisMap{PixelRect{}, spec.x_min.value_or(x.first), spec.x_max.value_or(x.second),
                 spec.y_min.value_or(y.first), spec.y_max.value_or(y.second)};
}

/// Shaded band between y - e and y + e: one polygon along the upper edge in
/// x order and back along the lower edge.
void DrawBand(Canvas& canvas, const AxisMap& map, const LineSeries& s, Rgb color) {
  std::vector<size_t> order(s.x.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&s](size_t a, size_t b) { return s.x[a] < s.x[b]; });
  std::vector<std::pair<double, double>> outline;
  for (size_t k : order) outline.emplace_back(map.X(s.x[k]), map.Y(s.y[k] + s.y_error[k]));
  for (auto it = order.rbegin(); it != order.rend(); ++it) {
    outline.emplace_back(map.X(s.x[*it]), map.Y(s.y[*it] - s.y_error[*it]));
  }
  canvas.FillPolygon(outline, color, 0.22);
}

void DrawErrorBars(Canvas& canvas, const AxisMap& map, const LineSeries& s, Rgb color) {
  for (size_t k = 0; k < s.x.size(); ++k) {
    const double x = map.X(s.x[k]);
    const double lo = map.Y(s.y[k] - s.y_error[k]), hi = map.Y(s.y[k] + s.y_error[k]);
    canvas.DrawLine(x, lo, x, hi, color, 1.5);
    canvas.DrawLine(x - 5, lo, x + 5, lo, color, 1.5);
    canvas.DrawLine(x - 5, hi, x + 5, hi, color, 1.5);
  }
}

void DrawSeries(Canvas& canvas, const AxisMap& map, const LineSeries& s, Rgb color) {
  if (!s.y_error.empty() && s.error_style == ErrorStyle::kBand) DrawBand(canvas, map, s, color);
  if (!s.y_error.empty() && s.error_style == ErrorStyle::kBars) {
    DrawErrorBars(canvas, map, s, color);
  }
  if (s.line_width > 0) {
    for (size_t k = 0; k + 1 < s.x.size(); ++k) {
      canvas.DrawLine(map.X(s.x[k]), map.Y(s.y[k]), map.X(s.x[k + 1]), map.Y(s.y[k + 1]), color,
                      s.line_width);
    }
  }
  for (size_t k = 0; k < s.x.size(); ++k) {
    internal::DrawPointMarker(canvas, s.marker, map.X(s.x[k]), map.Y(s.y[k]), 4.0, color);
  }
}

}  // namespace

ChartLayout WriteLinePlot(const std::string& path, const LinePlotSpec& spec) {
  FigureFormatOf(path);  // an unknown extension fails before any drawing
  Validate(spec);
  AxisMap map = DataRanges(spec);
  const std::vector<double> x_ticks = NiceTicks(map.x_min, map.x_max, 8);
  const std::vector<double> y_ticks = NiceTicks(map.y_min, map.y_max, 7);
  std::vector<internal::LegendEntry> entries;
  for (size_t s = 0; s < spec.series.size(); ++s) {
    if (!spec.show_legend || spec.series[s].name.empty()) continue;
    entries.push_back({spec.series[s].name,
                       spec.series[s].color.value_or(SeriesColor(static_cast<int>(s))), false,
                       spec.series[s].marker, {}});
  }
  ChartLayout layout;
  layout.image_width = spec.width;
  layout.image_height = spec.height;
  const int legend_w = entries.empty() ? 0 : internal::LegendSize(entries).first;
  map.plot = internal::ChartPlotRect(spec.width, spec.height, spec.title, spec.x_label,
                                     spec.y_label, internal::TickLabels(y_ticks), legend_w);
  layout.plot = map.plot;
  layout.x_min = map.x_min;
  layout.x_max = map.x_max;
  layout.y_min = map.y_min;
  layout.y_max = map.y_max;

  Canvas canvas(spec.width, spec.height);
  internal::DrawYTicks(canvas, map, y_ticks);
  internal::DrawXTicks(canvas, map, x_ticks);
  canvas.SetClip(layout.plot);
  for (size_t s = 0; s < spec.series.size(); ++s) {
    DrawSeries(canvas, map, spec.series[s],
               spec.series[s].color.value_or(SeriesColor(static_cast<int>(s))));
  }
  canvas.ResetClip();
  internal::DrawFrame(canvas, layout.plot);
  internal::DrawChartLabels(canvas, layout.plot, spec.title, spec.x_label, spec.y_label);
  if (!entries.empty()) {
    layout.legend = internal::DrawLegend(canvas, entries, layout.plot.x1 + 16, layout.plot.y0);
  }
  canvas.Write(path);
  return layout;
}

}  // namespace cograsp
