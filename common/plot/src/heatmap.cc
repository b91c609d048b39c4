#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "chart_common.h"
#include "cograsp/plot/plot.h"

namespace cograsp {

void HeatmapSpec::Resize(int num_rows, int num_cols) {
  if (num_rows < 0 || num_cols < 0) {
    throw std::invalid_argument("plot: heatmap size must not be negative");
  }
  rows = num_rows;
  cols = num_cols;
  cells.assign(static_cast<size_t>(num_rows) * num_cols, HeatmapCell{});
}

HeatmapCell& HeatmapSpec::cell(int i, int j) {
  return const_cast<HeatmapCell&>(static_cast<const HeatmapSpec&>(*this).cell(i, j));
}

const HeatmapCell& HeatmapSpec::cell(int i, int j) const {
  if (i < 0 || j < 0 || i >= rows || j >= cols ||
      cells.size() != static_cast<size_t>(rows) * cols) {
    throw std::out_of_range("plot: heatmap cell (" + std::to_string(i) + ", " +
                            std::to_string(j) + ") is outside the " + std::to_string(rows) +
                            "x" + std::to_string(cols) + " matrix");
  }
  return cells[static_cast<size_t>(i) * cols + j];
}

namespace {

using internal::AxisMap;
using internal::kLabelSize;
using internal::kLegendSize;
using internal::kTickLength;
using internal::kTickSize;
using internal::kTitleSize;

constexpr int kMaxCells = 2000;
constexpr int kColorbarWidth = 22;
constexpr int kLegendGap = 36;

void Validate(const HeatmapSpec& spec) {
  if (spec.rows < 1 || spec.cols < 1 || spec.rows > kMaxCells || spec.cols > kMaxCells) {
    throw std::invalid_argument("plot: heatmap rows/cols " + std::to_string(spec.rows) + "x" +
                                std::to_string(spec.cols) + " outside [1, 2000]");
  }
  if (spec.cells.size() != static_cast<size_t>(spec.rows) * spec.cols) {
    throw std::invalid_argument("plot: heatmap cells has " + std::to_string(spec.cells.size()) +
                                " entries, expected rows*cols");
  }
  for (const HeatmapMarker& m : spec.markers) {
    if (m.row < 0 || m.col < 0 || m.row >= spec.rows || m.col >= spec.cols) {
      throw std::invalid_argument("plot: heatmap marker '" + m.label + "' at (" +
                                  std::to_string(m.row) + ", " + std::to_string(m.col) +
                                  ") is outside the matrix");
    }
  }
  if (spec.value_min && spec.value_max && !(*spec.value_min < *spec.value_max)) {
    throw std::invalid_argument("plot: heatmap value_min must be below value_max");
  }
}

/// The colour range: the spec's, else min / max over ok cells (0..1 if none).
std::pair<double, double> ValueRange(const HeatmapSpec& spec) {
  double lo = INFINITY, hi = -INFINITY;
  for (const HeatmapCell& c : spec.cells) {
    if (c.status != CellStatus::kOk || !std::isfinite(c.value)) continue;
    lo = std::min(lo, c.value);
    hi = std::max(hi, c.value);
  }
  if (lo > hi) lo = 0.0, hi = 1.0;
  return {spec.value_min.value_or(lo), spec.value_max.value_or(hi)};
}

Rgb CellColor(const HeatmapCell& cell, double lo, double hi) {
  if (cell.status == CellStatus::kCollision) return kHeatmapCollisionColor;
  if (cell.status == CellStatus::kNotForceClosure) return kHeatmapNotClosureColor;
  if (!(hi > lo)) return ColormapViridis(1.0);
  return ColormapViridis((cell.value - lo) / (hi - lo));
}

/// Integer indices in [0, n-1] for axis ticks.
std::vector<double> IndexTicks(int n) {
  std::vector<double> ticks;
  if (n <= 16) {
    for (int k = 0; k < n; ++k) ticks.push_back(k);
    return ticks;
  }
  for (double t : NiceTicks(0.0, n - 1, 8)) {
    if (std::abs(t - std::round(t)) < 1e-9) ticks.push_back(std::round(t));
  }
  return ticks;
}

void DrawMarkerSymbol(Canvas& canvas, MarkerShape shape, Rgb color, double cx, double cy,
                      double r) {
  if (shape == MarkerShape::kRing) {
    canvas.DrawCircle(cx, cy, r, colors::kWhite, 4.5);
    canvas.DrawCircle(cx, cy, r, color, 2.5);
    return;
  }
  const double a = r * 0.75;
  for (const auto& [width, c] : {std::pair<double, Rgb>{5.0, colors::kWhite}, {2.5, color}}) {
    canvas.DrawLine(cx - a, cy - a, cx + a, cy + a, c, width);
    canvas.DrawLine(cx - a, cy + a, cx + a, cy - a, c, width);
  }
}

std::vector<internal::LegendEntry> CategoryEntries(const HeatmapSpec& spec) {
  std::vector<internal::LegendEntry> entries;
  entries.push_back({"collision", kHeatmapCollisionColor, true, PointMarker::kNone, {}});
  entries.push_back({"not force closure", kHeatmapNotClosureColor, true, PointMarker::kNone,
                     [](Canvas& canvas, double cx, double cy) {
                       const PixelRect box{static_cast<int>(cx) - 14, static_cast<int>(cy) - 7,
                                           static_cast<int>(cx) + 14, static_cast<int>(cy) + 7};
                       canvas.FillRect(box, kHeatmapNotClosureColor);
                       canvas.StrokeRect(box, Rgb{150, 150, 150});
                     }});
  for (const HeatmapMarker& m : spec.markers) {
    if (m.label.empty()) continue;
    entries.push_back({m.label, m.color, false, PointMarker::kNone,
                       [m](Canvas& canvas, double cx, double cy) {
                         canvas.FillRect(PixelRect{static_cast<int>(cx) - 9, static_cast<int>(cy) - 9,
                                                   static_cast<int>(cx) + 9, static_cast<int>(cy) + 9},
                                         ColormapViridis(0.5));
                         DrawMarkerSymbol(canvas, m.shape, m.color, cx, cy, 6.0);
                       }});
  }
  return entries;
}

/// Draws the colour bar with its label above and tick labels to the right;
/// returns the gradient's rectangle.
PixelRect DrawColorbar(Canvas& canvas, const HeatmapSpec& spec, int x, int y, int height,
                       double lo, double hi) {
  TextStyle label_style;
  label_style.size_px = kLegendSize;
  label_style.valign = TextVAlign::kTop;
  const PixelRect label_box = canvas.DrawText(spec.colorbar_label, x, y, label_style);
  const int top = spec.colorbar_label.empty() ? y : label_box.y1 + 8;
  const PixelRect bar{x, top, x + kColorbarWidth, top + height};
  std::vector<Rgb> gradient;  // one colour per pixel row, the maximum at the top
  for (int row = 0; row < height; ++row) gradient.push_back(ColormapViridis(1.0 - (row + 0.5) / height));
  canvas.DrawImage(bar, 1, height, gradient);
  canvas.StrokeRect(PixelRect{bar.x0 - 1, bar.y0 - 1, bar.x1 + 1, bar.y1 + 1}, colors::kText);
  TextStyle tick_style;
  tick_style.size_px = kTickSize;
  tick_style.valign = TextVAlign::kMiddle;
  auto tick = [&](double value, const std::string& text) {
    const double t = hi > lo ? (value - lo) / (hi - lo) : 1.0;
    const int row = std::min(bar.y1 - 1, static_cast<int>(std::floor(bar.y1 - t * height)));
    canvas.DrawHLine(bar.x1, bar.x1 + kTickLength - 1, row, colors::kText);
    canvas.DrawText(text, bar.x1 + kTickLength + 4, row + 0.5, tick_style);
  };
  tick(lo, internal::FormatValue(lo));
  tick(hi, internal::FormatValue(hi));
  if (hi > lo) {
    const std::vector<double> inner = NiceTicks(lo, hi, 5);
    const double step = internal::TickStep(inner);
    for (double v : inner) {
      const double gap_px = std::min(v - lo, hi - v) / (hi - lo) * height;
      if (gap_px >= 20.0) tick(v, internal::FormatTick(v, step));
    }
  }
  return bar;
}

int ColorbarLabelWidth(double lo, double hi) {
  std::vector<std::string> labels = {internal::FormatValue(lo), internal::FormatValue(hi)};
  if (hi > lo) {
    const std::vector<double> inner = NiceTicks(lo, hi, 5);
    for (double v : inner) labels.push_back(internal::FormatTick(v, internal::TickStep(inner)));
  }
  return kColorbarWidth + kTickLength + 4 + internal::MaxTextWidth(labels, kTickSize);
}

void DrawMatrixAxes(Canvas& canvas, const HeatmapSpec& spec, const PixelRect& matrix,
                    int cell_px) {
  TextStyle x_style;
  x_style.size_px = kTickSize;
  x_style.align = TextAlign::kCenter;
  x_style.valign = TextVAlign::kTop;
  for (double j : IndexTicks(spec.cols)) {
    const int col = matrix.x0 + static_cast<int>(j) * cell_px + cell_px / 2;
    canvas.DrawVLine(col, matrix.y1 + 1, matrix.y1 + kTickLength, colors::kText);
    canvas.DrawText(std::to_string(static_cast<int>(j)), col + 0.5,
                    matrix.y1 + kTickLength + 3, x_style);
  }
  TextStyle y_style = x_style;
  y_style.align = TextAlign::kRight;
  y_style.valign = TextVAlign::kMiddle;
  for (double i : IndexTicks(spec.rows)) {
    const int row = matrix.y0 + static_cast<int>(i) * cell_px + cell_px / 2;
    canvas.DrawHLine(matrix.x0 - kTickLength - 1, matrix.x0 - 2, row, colors::kText);
    canvas.DrawText(std::to_string(static_cast<int>(i)), matrix.x0 - kTickLength - 5, row + 0.5,
                    y_style);
  }
}

}  // namespace

HeatmapLayout WriteQualityHeatmap(const std::string& path, const HeatmapSpec& spec) {
  FigureFormatOf(path);  // an unknown extension fails before any drawing
  Validate(spec);
  const auto [lo, hi] = ValueRange(spec);
  HeatmapLayout layout;
  layout.value_min = lo;
  layout.value_max = hi;
  layout.cell_px = std::max(2, 800 / std::max(spec.rows, spec.cols));
  const int matrix_w = spec.cols * layout.cell_px;
  const int matrix_h = spec.rows * layout.cell_px;

  // Margins from the measured text.
  const int label_h = MeasureText("Ag", kLabelSize).height;
  const int tick_h = MeasureText("0", kTickSize).height;
  const int y_tick_w = MeasureText(std::to_string(spec.rows - 1), kTickSize).width;
  const int title_h = spec.title.empty() ? 0 : MeasureText(spec.title, kTitleSize).height + 14;
  const int left = 16 + label_h + 10 + y_tick_w + kTickLength + 8;
  const int top = 18 + title_h;
  const int bottom = kTickLength + 3 + tick_h + 10 + label_h + 16;

  const std::vector<internal::LegendEntry> entries = CategoryEntries(spec);
  const auto [legend_w, legend_h] = internal::LegendSize(entries);
  const int colorbar_h = std::clamp(static_cast<int>(0.45 * matrix_h), 160, 320);
  const int colorbar_label_h =
      spec.colorbar_label.empty() ? 0 : MeasureText(spec.colorbar_label, kLegendSize).height + 8;
  const int column_w =
      std::max({legend_w, ColorbarLabelWidth(lo, hi),
                spec.colorbar_label.empty() ? 0 : MeasureText(spec.colorbar_label, kLegendSize).width});
  const int column_h = colorbar_label_h + colorbar_h + 28 + legend_h;

  layout.image_width = left + matrix_w + kLegendGap + column_w + 20;
  layout.image_height = top + std::max(matrix_h, column_h) + bottom;
  Canvas canvas(layout.image_width, layout.image_height);
  layout.matrix = PixelRect{left, top, left + matrix_w, top + matrix_h};

  // One image pixel per cell, scaled up without smoothing: exact flat cells
  // in the PNG, and a single embedded image (not rows*cols paths) in SVG/PDF.
  std::vector<Rgb> cell_colors;
  cell_colors.reserve(spec.cells.size());
  for (const HeatmapCell& c : spec.cells) cell_colors.push_back(CellColor(c, lo, hi));
  canvas.DrawImage(layout.matrix, spec.cols, spec.rows, cell_colors);
  internal::DrawFrame(canvas, layout.matrix);
  DrawMatrixAxes(canvas, spec, layout.matrix, layout.cell_px);
  const double marker_r = std::max(7.0, 0.45 * layout.cell_px);
  for (const HeatmapMarker& m : spec.markers) {
    DrawMarkerSymbol(canvas, m.shape, m.color, left + (m.col + 0.5) * layout.cell_px,
                     top + (m.row + 0.5) * layout.cell_px, marker_r);
  }
  internal::DrawTitle(canvas, spec.title, layout.matrix.x0, layout.matrix.x1, 16);
  internal::DrawYLabel(canvas, spec.y_label, 16, layout.matrix);
  TextStyle x_label_style;
  x_label_style.size_px = kLabelSize;
  x_label_style.align = TextAlign::kCenter;
  x_label_style.valign = TextVAlign::kTop;
  canvas.DrawText(spec.x_label, 0.5 * (layout.matrix.x0 + layout.matrix.x1),
                  layout.matrix.y1 + kTickLength + 3 + tick_h + 10, x_label_style);

  const int column_x = layout.matrix.x1 + kLegendGap;
  layout.colorbar = DrawColorbar(canvas, spec, column_x, top, colorbar_h, lo, hi);
  const PixelRect legend_box =
      internal::DrawLegend(canvas, entries, column_x, layout.colorbar.y1 + 28);
  layout.legend = PixelRect{column_x, top, column_x + column_w, legend_box.y1};
  canvas.Write(path);
  return layout;
}

}  // namespace cograsp
