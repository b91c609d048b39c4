#pragma once
/// @file Figures for researchers, drawn with Cairo and written as PNG, SVG or
/// PDF by the file's extension: a canvas, the joint-quality heatmap (paper
/// Fig. 5), grouped bar charts and line plots. Depends on Cairo only.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace cograsp {

/// An 8-bit RGB colour.
struct Rgb {
  std::uint8_t r = 0;  ///< red.
  std::uint8_t g = 0;  ///< green.
  std::uint8_t b = 0;  ///< blue.
  /// Component-wise equality.
  bool operator==(const Rgb& other) const {
    return r == other.r && g == other.g && b == other.b;
  }
  /// Component-wise inequality.
  bool operator!=(const Rgb& other) const { return !(*this == other); }
};

/// Common colours.
namespace colors {
inline constexpr Rgb kWhite{255, 255, 255};  ///< white (default background).
inline constexpr Rgb kBlack{0, 0, 0};        ///< black.
inline constexpr Rgb kText{25, 25, 25};      ///< near-black used for text and axes.
inline constexpr Rgb kGrid{225, 225, 225};   ///< light grid lines.
}  // namespace colors

/// The i-th colour (cycled) of the default palette for series.
Rgb SeriesColor(int index);

/// Viridis-like perceptual colormap at @p t in [0, 1] (clamped): dark purple
/// (68, 1, 84) at 0 to yellow (253, 231, 37) at 1, luminance increasing.
Rgb ColormapViridis(double t);

/// A half-open pixel rectangle [x0, x1) x [y0, y1); y grows downward.
struct PixelRect {
  int x0 = 0;  ///< left column (inclusive).
  int y0 = 0;  ///< top row (inclusive).
  int x1 = 0;  ///< right column (exclusive).
  int y1 = 0;  ///< bottom row (exclusive).
  /// Width x1 - x0.
  int width() const { return x1 - x0; }
  /// Height y1 - y0.
  int height() const { return y1 - y0; }
  /// True when (x, y) lies inside.
  bool Contains(int x, int y) const { return x >= x0 && x < x1 && y >= y0 && y < y1; }
};

/// Where along the text direction the anchor point lies.
enum class TextAlign { kLeft, kCenter, kRight };

/// Where across the text line the anchor point lies (top = ascender line,
/// bottom = descender line of the font).
enum class TextVAlign { kTop, kMiddle, kBottom };

/// How a string is placed relative to its anchor point.
struct TextStyle {
  double size_px = 14.0;                     ///< font size (em) in pixels.
  Rgb color = colors::kText;                 ///< ink colour.
  TextAlign align = TextAlign::kLeft;        ///< along the text direction.
  TextVAlign valign = TextVAlign::kBottom;   ///< across the text line.
  bool rotated = false;  ///< true: rotated 90 degrees counter-clockwise (reads upward).
};

/// Size of a rendered string before rotation: advance width and line height.
struct TextExtent {
  int width = 0;   ///< advance width in pixels.
  int height = 0;  ///< ascender - descender in pixels.
};

/// Font family of all text, found through fontconfig (DejaVu Sans: Debian
/// package fonts-dejavu-core). Fontconfig substitutes its default sans-serif
/// font when the family is not installed.
inline constexpr const char* kFontFamily = "DejaVu Sans";

/// Width and line height of @p text (UTF-8) at @p size_px, from Cairo's font
/// metrics with unhinted advances, so a layout is the same in every format.
TextExtent MeasureText(const std::string& text, double size_px);

/// Output format of a figure file, chosen by its extension.
enum class FigureFormat { kPng, kSvg, kPdf };

/// The format named by @p path's extension (.png, .svg or .pdf, any case).
/// Throws std::invalid_argument naming the file for any other extension.
FigureFormat FigureFormatOf(const std::string& path);

/// A figure being drawn with Cairo. Coordinates are pixels (one PDF/SVG point
/// each), x to the right, y downward; pixel (x, y) covers [x, x+1) x [y, y+1).
/// Drawing is recorded as vectors and written by Write in the format of the
/// file's extension: PNG rasterises it (anti-aliased), SVG and PDF keep lines
/// and text as vectors. Drawing outside the image or the clip rectangle is
/// dropped.
class Canvas {
 public:
  /// A @p width x @p height figure filled with @p background. Throws
  /// std::invalid_argument unless both sizes are in [1, 20000].
  Canvas(int width, int height, Rgb background = colors::kWhite);
  ~Canvas();
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;

  /// Image width in pixels.
  int width() const { return width_; }
  /// Image height in pixels.
  int height() const { return height_; }

  /// Restricts all later drawing to @p rect (intersected with the image).
  void SetClip(const PixelRect& rect);
  /// Allows drawing on the whole image again.
  void ResetClip();

  /// Fills @p rect with @p color.
  void FillRect(const PixelRect& rect, Rgb color);
  /// Fills @p rect with @p color at opacity @p alpha in [0, 1].
  void BlendRect(const PixelRect& rect, Rgb color, double alpha);
  /// Draws the 1-pixel-wide outline just inside @p rect.
  void StrokeRect(const PixelRect& rect, Rgb color);
  /// Anti-aliased line from (x0, y0) to (x1, y1) of @p thickness pixels with
  /// round caps.
  void DrawLine(double x0, double y0, double x1, double y1, Rgb color,
                double thickness = 1.0);
  /// Sharp axis-aligned 1-pixel line covering whole pixels, e.g. for axes and
  /// grid lines: row @p y from column @p x0 to @p x1 inclusive.
  void DrawHLine(int x0, int x1, int y, Rgb color);
  /// Column @p x from row @p y0 to @p y1 inclusive.
  void DrawVLine(int x, int y0, int y1, Rgb color);
  /// Anti-aliased circle outline of radius @p radius centred at (cx, cy).
  void DrawCircle(double cx, double cy, double radius, Rgb color, double thickness = 1.0);
  /// Anti-aliased filled disc.
  void FillCircle(double cx, double cy, double radius, Rgb color);
  /// Anti-aliased filled polygon through @p points ({x, y} each) at opacity @p alpha.
  void FillPolygon(const std::vector<std::pair<double, double>>& points, Rgb color,
                   double alpha = 1.0);
  /// Draws the @p columns x @p rows image @p pixels (row-major) scaled to fill
  /// @p rect without smoothing, so each source pixel stays one flat block.
  void DrawImage(const PixelRect& rect, int columns, int rows, const std::vector<Rgb>& pixels);

  /// Draws @p text (UTF-8) anchored at (x, y) and returns its layout box
  /// (advance width by ascender + descender, after rotation), grown to
  /// whole pixels. Text that is not valid UTF-8 stops all later drawing, and
  /// Write then throws std::runtime_error saying so.
  PixelRect DrawText(const std::string& text, double x, double y, const TextStyle& style);

  /// Writes the figure to @p path in the format of its extension (see
  /// FigureFormatOf); may be called more than once. Throws
  /// std::invalid_argument for an unknown extension and std::runtime_error
  /// naming @p path when the file cannot be written.
  void Write(const std::string& path) const;

 private:
  struct Cairo;  // the recording surface and its context (canvas.cc)
  int width_;
  int height_;
  std::unique_ptr<Cairo> cairo_;
};

// ---------------------------------------------------------------------------
// Joint-quality heatmap (paper Fig. 5).

/// Status of one joint grasp in the heatmap.
enum class CellStatus : std::uint8_t {
  kCollision,        ///< the hands collide: drawn in kHeatmapCollisionColor.
  kNotForceClosure,  ///< feasible but not force closure: kHeatmapNotClosureColor.
  kOk,               ///< force closure: value drawn on the colormap.
};

/// Colour of collision cells.
inline constexpr Rgb kHeatmapCollisionColor{40, 40, 40};
/// Colour of not-force-closure cells.
inline constexpr Rgb kHeatmapNotClosureColor{218, 218, 218};

/// One cell of the heatmap.
struct HeatmapCell {
  CellStatus status = CellStatus::kNotForceClosure;  ///< category.
  double value = 0.0;  ///< quality; used only for kOk cells.
};

/// Shape of a heatmap marker.
enum class MarkerShape { kRing, kCross };

/// A cell to mark (e.g. the GO optimum, or the cell a strategy chose).
struct HeatmapMarker {
  int row = 0;                  ///< agent a1's hypothesis i.
  int col = 0;                  ///< agent a2's hypothesis j.
  MarkerShape shape = MarkerShape::kRing;  ///< symbol.
  Rgb color{230, 30, 30};       ///< symbol colour (drawn over a white halo).
  std::string label;            ///< legend text, e.g. "GO optimum".
};

/// Everything WriteQualityHeatmap draws. Rows are agent a1's hypotheses i
/// (top to bottom), columns agent a2's hypotheses j (left to right).
struct HeatmapSpec {
  int rows = 0;                    ///< number of a1 hypotheses.
  int cols = 0;                    ///< number of a2 hypotheses.
  std::vector<HeatmapCell> cells;  ///< row-major, rows * cols entries.
  std::string title;               ///< figure title (may be empty).
  std::string x_label = "agent a2 hypothesis j";  ///< below the matrix.
  std::string y_label = "agent a1 hypothesis i";  ///< left of the matrix, rotated.
  std::string colorbar_label = "joint quality";   ///< above the colour bar.
  /// Colour range of ok cells; unset: minimum / maximum over ok cells.
  std::optional<double> value_min, value_max;
  std::vector<HeatmapMarker> markers;  ///< symbols over cells, listed in the legend.

  /// Sets the size and fills every cell with a default HeatmapCell.
  void Resize(int num_rows, int num_cols);
  /// Cell (i, j); throws std::out_of_range outside the matrix.
  HeatmapCell& cell(int i, int j);
  /// Cell (i, j); throws std::out_of_range outside the matrix.
  const HeatmapCell& cell(int i, int j) const;
};

/// Where WriteQualityHeatmap put things (for tests and annotations).
struct HeatmapLayout {
  int image_width = 0;   ///< figure width in pixels.
  int image_height = 0;  ///< figure height in pixels.
  PixelRect matrix;      ///< the cells; cell (i, j) starts at (x0 + j*cell_px, y0 + i*cell_px).
  int cell_px = 0;       ///< side of one (square) cell in pixels, at least 2.
  PixelRect colorbar;    ///< the colour bar gradient (max at the top).
  PixelRect legend;      ///< the whole legend column (colour bar, swatches, markers).
  double value_min = 0;  ///< value drawn at the bottom of the colour bar.
  double value_max = 0;  ///< value drawn at the top of the colour bar.
};

/// Draws the heatmap of @p spec and writes it to @p path (PNG, SVG or PDF
/// by the extension, see FigureFormatOf). Throws
/// std::invalid_argument for an inconsistent spec (sizes, marker outside the
/// matrix, more than 2000 rows or columns) and std::runtime_error naming the
/// file if it cannot be written.
HeatmapLayout WriteQualityHeatmap(const std::string& path, const HeatmapSpec& spec);

// ---------------------------------------------------------------------------
// Charts with numeric axes.

/// Where a chart's data area is and which data range it spans.
struct ChartLayout {
  int image_width = 0;   ///< figure width in pixels.
  int image_height = 0;  ///< figure height in pixels.
  PixelRect plot;        ///< data area; x_min at column plot.x0, x_max at plot.x1.
  double x_min = 0;      ///< data x at the left edge (bar charts: 0).
  double x_max = 1;      ///< data x at the right edge (bar charts: number of groups).
  double y_min = 0;      ///< data y at the bottom edge (row plot.y1).
  double y_max = 1;      ///< data y at the top edge (row plot.y0).
  PixelRect legend;      ///< legend box (empty when there is no legend).
};

/// One series (method) of a grouped bar chart.
struct BarSeries {
  std::string name;            ///< legend text, e.g. "DI".
  std::vector<double> values;  ///< one value per group; may be negative.
  /// Symmetric error half-widths (e.g. 95 % interval); empty = no error bars.
  std::vector<double> errors;
  std::optional<Rgb> color;    ///< unset: SeriesColor(series index).
};

/// Everything WriteBarChart draws.
struct BarChartSpec {
  std::string title;                ///< figure title (may be empty).
  std::string x_label;              ///< below the group labels (may be empty).
  std::string y_label;              ///< rotated, left of the axis.
  std::vector<std::string> groups;  ///< group labels, e.g. "T1".."T6".
  std::vector<BarSeries> series;    ///< bars within each group, left to right.
  std::optional<double> y_min, y_max;  ///< unset: nice range covering 0 and the data.
  bool show_legend = true;          ///< legend of the series to the right of the plot.
  int width = 1000;                 ///< image width in pixels.
  int height = 600;                 ///< image height in pixels.
};

/// Draws the grouped bar chart of @p spec and writes it to @p path (PNG, SVG or PDF
/// by the extension, see FigureFormatOf). Throws
/// std::invalid_argument for an inconsistent spec and std::runtime_error
/// naming the file if it cannot be written.
ChartLayout WriteBarChart(const std::string& path, const BarChartSpec& spec);

/// How a line series shows its uncertainty.
enum class ErrorStyle { kNone, kBand, kBars };

/// Symbol drawn at each point of a line series.
enum class PointMarker { kNone, kCircle, kSquare, kDiamond };

/// One series of a line plot.
struct LineSeries {
  std::string name;             ///< legend text.
  std::vector<double> x;        ///< abscissae.
  std::vector<double> y;        ///< ordinates, same length as x.
  std::vector<double> y_error;  ///< symmetric half-widths; empty = none.
  ErrorStyle error_style = ErrorStyle::kBand;  ///< used when y_error is given.
  PointMarker marker = PointMarker::kCircle;   ///< point symbol.
  std::optional<Rgb> color;     ///< unset: SeriesColor(series index).
  double line_width = 2.0;      ///< 0 = points only.
};

/// Everything WriteLinePlot draws.
struct LinePlotSpec {
  std::string title;                ///< figure title (may be empty).
  std::string x_label;              ///< below the axis.
  std::string y_label;              ///< rotated, left of the axis.
  std::vector<LineSeries> series;   ///< drawn in order.
  /// Axis ranges; unset: the data range (y including errors) plus a small margin.
  std::optional<double> x_min, x_max, y_min, y_max;
  bool show_legend = true;          ///< legend of the named series to the right of the plot.
  int width = 1000;                 ///< image width in pixels.
  int height = 600;                 ///< image height in pixels.
};

/// Draws the line plot of @p spec and writes it to @p path (PNG, SVG or PDF
/// by the extension, see FigureFormatOf). Throws
/// std::invalid_argument for an inconsistent spec and std::runtime_error
/// naming the file if it cannot be written.
ChartLayout WriteLinePlot(const std::string& path, const LinePlotSpec& spec);

/// "Nice" tick values (multiples of 1, 2, 2.5 or 5 times a power of ten) in
/// [lo, hi], about @p target_count of them.
std::vector<double> NiceTicks(double lo, double hi, int target_count = 6);

}  // namespace cograsp
