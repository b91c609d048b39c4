#pragma once
/// @file Internal: shared pieces of the charts (ranges, tick labels, axes,
/// titles and legends).

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "cograsp/plot/plot.h"

namespace cograsp {
namespace internal {

/// Font sizes (px) used by every figure.
inline constexpr double kTitleSize = 20.0;
inline constexpr double kLabelSize = 16.0;
inline constexpr double kTickSize = 13.0;
inline constexpr double kLegendSize = 14.0;
inline constexpr int kTickLength = 5;

/// [lo, hi] widened to the enclosing multiples of the nice tick step; a zero
/// or invalid span is widened around its value first.
std::pair<double, double> NiceRange(double lo, double hi, int target_count = 6);

/// @p text with every '-' replaced by the minus sign U+2212.
std::string TypographicMinus(const std::string& text);

/// Spacing of @p ticks (1 when fewer than two).
double TickStep(const std::vector<double>& ticks);

/// @p value printed with as many decimals as @p step needs ("-0" avoided).
std::string FormatTick(double value, double step);

/// @p value printed with 3 significant digits.
std::string FormatValue(double value);

/// Maps data to pixel coordinates inside a chart's plot rectangle.
struct AxisMap {
  PixelRect plot;
  double x_min, x_max, y_min, y_max;
  double X(double x) const { return plot.x0 + (x - x_min) / (x_max - x_min) * plot.width(); }
  double Y(double y) const { return plot.y1 - (y - y_min) / (y_max - y_min) * plot.height(); }
};

/// Widest rendered width of @p labels at @p size_px.
int MaxTextWidth(const std::vector<std::string>& labels, double size_px);

/// Tick labels of @p ticks.
std::vector<std::string> TickLabels(const std::vector<double>& ticks);

/// Draws the title centred over [x0, x1) with its top at row @p top.
void DrawTitle(Canvas& canvas, const std::string& title, int x0, int x1, int top);

/// Horizontal grid lines and left-axis ticks and labels at @p ticks.
void DrawYTicks(Canvas& canvas, const AxisMap& map, const std::vector<double>& ticks);

/// Vertical grid lines and bottom-axis ticks and labels at @p ticks.
void DrawXTicks(Canvas& canvas, const AxisMap& map, const std::vector<double>& ticks);

/// The frame around the plot rectangle.
void DrawFrame(Canvas& canvas, const PixelRect& plot);

/// Rotated y label centred on the plot's rows, left edge at column @p left.
void DrawYLabel(Canvas& canvas, const std::string& label, int left, const PixelRect& plot);

/// What a legend entry's swatch looks like.
struct LegendEntry {
  std::string label;
  Rgb color;
  bool box = true;  ///< true: filled box; false: line (with optional marker).
  PointMarker marker = PointMarker::kNone;
  /// When set, draws the symbol centred at (cx, cy) instead of box / line.
  std::function<void(Canvas& canvas, double cx, double cy)> symbol;
};

/// Size of the legend box for @p entries.
std::pair<int, int> LegendSize(const std::vector<LegendEntry>& entries);

/// Draws a framed legend with its top-left corner at (x, y); returns its box.
PixelRect DrawLegend(Canvas& canvas, const std::vector<LegendEntry>& entries, int x, int y);

/// Draws a point marker of half-size @p radius centred at (cx, cy).
void DrawPointMarker(Canvas& canvas, PointMarker marker, double cx, double cy, double radius,
                     Rgb color);

}  // namespace internal
}  // namespace cograsp

namespace cograsp {
namespace internal {

/// The data rectangle of a chart of @p width x @p height leaving room for the
/// title, axis labels, the widest y tick label and a legend of @p legend_width
/// (0: none) to the right.
PixelRect ChartPlotRect(int width, int height, const std::string& title,
                        const std::string& x_label, const std::string& y_label,
                        const std::vector<std::string>& y_tick_labels, int legend_width);

/// Title, y label, x label (centred under the plot, below one row of tick
/// labels) for a chart laid out by ChartPlotRect.
void DrawChartLabels(Canvas& canvas, const PixelRect& plot, const std::string& title,
                     const std::string& x_label, const std::string& y_label);

/// Throws std::invalid_argument unless the chart size is in [200, 8000].
void ValidateChartSize(const char* what, int width, int height);

}  // namespace internal
}  // namespace cograsp
