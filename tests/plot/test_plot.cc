// Tests of cograsp_plot: every figure is written to a temporary directory and
// read back: PNG with Cairo's own PNG reader (cairo_image_surface_create_from_png)
// and checked pixel by pixel, SVG and PDF as files.

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cograsp/plot/plot.h"

namespace cograsp {
namespace {

namespace fs = std::filesystem;

/// An RGB image decoded from a PNG file.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;
  Rgb At(int x, int y) const {
    if (x < 0 || y < 0 || x >= width || y >= height) {
      throw std::out_of_range("test: pixel outside the image");
    }
    const size_t i = (static_cast<size_t>(y) * width + x) * 3;
    return Rgb{rgb[i], rgb[i + 1], rgb[i + 2]};
  }
};

Image ReadPng(const std::string& path) {
  cairo_surface_t* surface = cairo_image_surface_create_from_png(path.c_str());
  const cairo_status_t status = cairo_surface_status(surface);
  if (status != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(surface);
    throw std::runtime_error("test: cannot read " + path + ": " + cairo_status_to_string(status));
  }
  cairo_surface_flush(surface);
  const cairo_format_t format = cairo_image_surface_get_format(surface);
  Image out;
  out.width = cairo_image_surface_get_width(surface);
  out.height = cairo_image_surface_get_height(surface);
  const int stride = cairo_image_surface_get_stride(surface);
  const unsigned char* data = cairo_image_surface_get_data(surface);
  const bool ok = format == CAIRO_FORMAT_RGB24 || format == CAIRO_FORMAT_ARGB32;
  for (int y = 0; ok && y < out.height; ++y) {
    const auto* row = reinterpret_cast<const std::uint32_t*>(data + static_cast<size_t>(y) * stride);
    for (int x = 0; x < out.width; ++x) {
      out.rgb.push_back((row[x] >> 16) & 0xff);
      out.rgb.push_back((row[x] >> 8) & 0xff);
      out.rgb.push_back(row[x] & 0xff);
    }
  }
  cairo_surface_destroy(surface);
  if (!ok) throw std::runtime_error("test: " + path + " is not an RGB image");
  return out;
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

int CountOccurrences(const std::string& text, const std::string& what) {
  int count = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++count;
  return count;
}

/// A fresh directory for this test's files.
std::string TestDir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = fs::temp_directory_path() / "cograsp_plot_test" /
                       (std::string(info->test_suite_name()) + "_" + info->name());
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

bool IsWhite(Rgb c) { return c == colors::kWhite; }

int CountNonWhite(const Image& image, const PixelRect& rect) {
  int count = 0;
  for (int y = std::max(0, rect.y0); y < std::min(image.height, rect.y1); ++y) {
    for (int x = std::max(0, rect.x0); x < std::min(image.width, rect.x1); ++x) {
      if (!IsWhite(image.At(x, y))) ++count;
    }
  }
  return count;
}

int CountColor(const Image& image, const PixelRect& rect, Rgb color) {
  int count = 0;
  for (int y = std::max(0, rect.y0); y < std::min(image.height, rect.y1); ++y) {
    for (int x = std::max(0, rect.x0); x < std::min(image.width, rect.x1); ++x) {
      if (image.At(x, y) == color) ++count;
    }
  }
  return count;
}

double Luminance(Rgb c) { return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b; }

// ----------------------------------------------------------------- colormap

TEST(Colormap, EndpointsAreViridisEnds) {
  EXPECT_EQ(ColormapViridis(0.0), (Rgb{68, 1, 84}));
  EXPECT_EQ(ColormapViridis(1.0), (Rgb{253, 231, 37}));
  EXPECT_EQ(ColormapViridis(-3.0), ColormapViridis(0.0));
  EXPECT_EQ(ColormapViridis(7.0), ColormapViridis(1.0));
  EXPECT_EQ(ColormapViridis(std::nan("")), ColormapViridis(0.0));
}

TEST(Colormap, InterpolatesLinearlyBetweenKnots) {
  // Knots are at k/8; half way between two knots is their component mean.
  for (int k = 0; k < 8; ++k) {
    const Rgb a = ColormapViridis(k / 8.0), b = ColormapViridis((k + 1) / 8.0);
    const Rgb mid = ColormapViridis((k + 0.5) / 8.0);
    EXPECT_NEAR(mid.r, 0.5 * (a.r + b.r), 0.51) << k;
    EXPECT_NEAR(mid.g, 0.5 * (a.g + b.g), 0.51) << k;
    EXPECT_NEAR(mid.b, 0.5 * (a.b + b.b), 0.51) << k;
  }
}

TEST(Colormap, LuminanceIncreases) {
  double previous = -1.0;
  for (int k = 0; k <= 100; ++k) {
    const double lum = Luminance(ColormapViridis(k / 100.0));
    EXPECT_GE(lum, previous - 0.5) << k;
    previous = lum;
  }
  EXPECT_GT(Luminance(ColormapViridis(1.0)), Luminance(ColormapViridis(0.0)) + 150.0);
}

// -------------------------------------------------------------------- ticks

TEST(NiceTicks, SimpleRange) {
  EXPECT_EQ(NiceTicks(0.0, 10.0, 6), (std::vector<double>{0, 2, 4, 6, 8, 10}));
  EXPECT_EQ(NiceTicks(-1.0, 1.0, 5), (std::vector<double>{-1.0, -0.5, 0.0, 0.5, 1.0}));
}

TEST(NiceTicks, TicksAreMultiplesOfANiceStepInsideTheRange) {
  const std::vector<std::pair<double, double>> ranges = {
      {0.0, 1.0}, {-0.37, 1.2}, {3.0, 1234.0}, {-50.0, -2.0}, {1e-4, 3e-4}, {0.2, 0.25}};
  for (const auto& [lo, hi] : ranges) {
    const std::vector<double> ticks = NiceTicks(lo, hi, 6);
    ASSERT_GE(ticks.size(), 3u) << lo << " " << hi;
    EXPECT_LE(ticks.size(), 12u) << lo << " " << hi;
    const double step = ticks[1] - ticks[0];
    const double mantissa = step / std::pow(10.0, std::floor(std::log10(step) + 1e-9));
    const bool nice = std::abs(mantissa - 1) < 1e-6 || std::abs(mantissa - 2) < 1e-6 ||
                      std::abs(mantissa - 2.5) < 1e-6 || std::abs(mantissa - 5) < 1e-6;
    EXPECT_TRUE(nice) << "step " << step;
    for (double t : ticks) {
      EXPECT_GE(t, lo - 1e-9 * std::abs(hi - lo));
      EXPECT_LE(t, hi + 1e-9 * std::abs(hi - lo));
      EXPECT_NEAR(t / step, std::round(t / step), 1e-6);
    }
    EXPECT_LT(ticks.front() - lo, step + 1e-9);  // no tick missing at either end
    EXPECT_LT(hi - ticks.back(), step + 1e-9);
  }
}

// ------------------------------------------------------------ canvas / text

/// @p canvas written as PNG into this test's directory and read back.
Image Render(const Canvas& canvas) {
  const std::string path = TestDir() + "/canvas.png";
  canvas.Write(path);
  return ReadPng(path);
}

TEST(Canvas, PngRoundTripKeepsSizeAndPixels) {
  Canvas canvas(64, 40, Rgb{10, 20, 30});
  canvas.FillRect(PixelRect{5, 6, 15, 16}, Rgb{200, 100, 50});
  canvas.FillRect(PixelRect{63, 39, 64, 40}, Rgb{1, 2, 3});
  const Image image = Render(canvas);
  ASSERT_EQ(image.width, 64);
  ASSERT_EQ(image.height, 40);
  EXPECT_EQ(image.At(0, 0), (Rgb{10, 20, 30}));
  EXPECT_EQ(image.At(5, 6), (Rgb{200, 100, 50}));
  EXPECT_EQ(image.At(14, 15), (Rgb{200, 100, 50}));
  EXPECT_EQ(image.At(15, 15), (Rgb{10, 20, 30}));  // x1 is exclusive
  EXPECT_EQ(image.At(14, 16), (Rgb{10, 20, 30}));  // y1 is exclusive
  EXPECT_EQ(image.At(63, 39), (Rgb{1, 2, 3}));
}

TEST(Canvas, BlendMixesWithTheBackground) {
  Canvas canvas(10, 10);
  canvas.BlendRect(PixelRect{0, 0, 10, 10}, Rgb{0, 0, 255}, 0.25);
  const Rgb c = Render(canvas).At(5, 5);
  EXPECT_NEAR(c.r, 255 * 0.75, 1.5);
  EXPECT_NEAR(c.g, 255 * 0.75, 1.5);
  EXPECT_EQ(c.b, 255);
}

/// Expects @p action to throw @p Error whose message contains @p text.
template <typename Error, typename Action>
void ExpectErrorNaming(Action action, const std::string& text) {
  try {
    action();
    ADD_FAILURE() << "no exception";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
  }
}

TEST(Canvas, BadPathThrowsNamingTheFileInEveryFormat) {
  Canvas canvas(8, 8);
  for (const char* ext : {".png", ".svg", ".pdf"}) {
    const std::string path = std::string("/nonexistent_cograsp_dir/sub/figure") + ext;
    ExpectErrorNaming<std::runtime_error>([&] { canvas.Write(path); }, path);
  }
  // A directory is not a file either.
  const std::string dir = TestDir() + "/figure.png";
  fs::create_directories(dir);
  ExpectErrorNaming<std::runtime_error>([&] { canvas.Write(dir); }, dir);
}

TEST(Canvas, UnknownExtensionThrowsNamingTheFile) {
  EXPECT_EQ(FigureFormatOf("a/b.PNG"), FigureFormat::kPng);
  EXPECT_EQ(FigureFormatOf("b.svg"), FigureFormat::kSvg);
  EXPECT_EQ(FigureFormatOf("c.Pdf"), FigureFormat::kPdf);
  const std::string path = TestDir() + "/figure.jpg";
  ExpectErrorNaming<std::invalid_argument>([&] { Canvas(8, 8).Write(path); }, path);
  ExpectErrorNaming<std::invalid_argument>([] { FigureFormatOf("dir.png/figure"); },
                                           "dir.png/figure");
  EXPECT_FALSE(fs::exists(path));
}

TEST(Canvas, InvalidSizeThrows) {
  EXPECT_THROW(Canvas(0, 10), std::invalid_argument);
  EXPECT_THROW(Canvas(10, -1), std::invalid_argument);
}

TEST(Canvas, HorizontalLineCoversItsRowsOnly) {
  Canvas canvas(40, 20);
  canvas.DrawLine(5.0, 10.0, 35.0, 10.0, colors::kBlack, 2.0);
  const Image image = Render(canvas);
  // A 2-px line centred on y = 10 covers rows 9 and 10 fully, nothing beyond.
  EXPECT_EQ(image.At(20, 9), colors::kBlack);
  EXPECT_EQ(image.At(20, 10), colors::kBlack);
  EXPECT_EQ(image.At(20, 8), colors::kWhite);
  EXPECT_EQ(image.At(20, 11), colors::kWhite);
}

TEST(Canvas, DiagonalLineIsAntiAliased) {
  Canvas canvas(40, 40);
  canvas.DrawLine(5.0, 5.0, 35.0, 30.0, colors::kBlack, 1.0);
  const Image image = Render(canvas);
  int partial = 0;
  for (int y = 0; y < 40; ++y) {
    for (int x = 0; x < 40; ++x) {
      const int g = image.At(x, y).g;
      partial += g > 20 && g < 235;
    }
  }
  EXPECT_GT(partial, 20);  // grey edge pixels, not a staircase of black ones
}

TEST(Canvas, ImageCellsAreFlatBlocks) {
  Canvas canvas(30, 20);
  const std::vector<Rgb> pixels = {{255, 0, 0}, {0, 255, 0}, {0, 0, 255},
                                   {10, 20, 30}, {40, 50, 60}, {70, 80, 90}};
  canvas.DrawImage(PixelRect{0, 0, 30, 20}, 3, 2, pixels);
  const Image image = Render(canvas);
  for (int y = 0; y < 20; ++y) {
    for (int x = 0; x < 30; ++x) ASSERT_EQ(image.At(x, y), pixels[(y / 10) * 3 + x / 10]) << x << " " << y;
  }
  EXPECT_THROW(canvas.DrawImage(PixelRect{0, 0, 3, 3}, 2, 2, pixels), std::invalid_argument);
}

TEST(Canvas, ClipRectangleLimitsDrawing) {
  Canvas canvas(30, 30);
  canvas.SetClip(PixelRect{10, 10, 20, 20});
  canvas.FillRect(PixelRect{0, 0, 30, 30}, colors::kBlack);
  canvas.ResetClip();
  canvas.FillRect(PixelRect{0, 0, 1, 1}, colors::kBlack);
  const Image image = Render(canvas);
  EXPECT_EQ(image.At(10, 10), colors::kBlack);
  EXPECT_EQ(image.At(19, 19), colors::kBlack);
  EXPECT_EQ(image.At(9, 15), colors::kWhite);
  EXPECT_EQ(image.At(20, 15), colors::kWhite);
  EXPECT_EQ(image.At(0, 0), colors::kBlack);
}

TEST(Canvas, SvgAndPdfAreVectorFilesOfTheFigureSize) {
  Canvas canvas(120, 80);
  canvas.DrawLine(0, 0, 120, 80, colors::kBlack, 2.0);
  const std::string dir = TestDir();
  canvas.Write(dir + "/c.svg");
  canvas.Write(dir + "/c.pdf");
  const std::string svg = ReadFile(dir + "/c.svg");
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("viewBox=\"0 0 120 80\""), std::string::npos) << svg.substr(0, 400);
  EXPECT_NE(svg.find("<path"), std::string::npos);  // the line is a path, not pixels
  EXPECT_EQ(svg.find("<image"), std::string::npos);
  const std::string pdf = ReadFile(dir + "/c.pdf");
  EXPECT_EQ(pdf.rfind("%PDF-", 0), 0u);
  EXPECT_NE(pdf.find("/MediaBox [ 0 0 120 80 ]"), std::string::npos);
  EXPECT_NE(pdf.find("%%EOF"), std::string::npos);
}

TEST(Text, InkLiesInsideTheReturnedBox) {
  Canvas canvas(300, 120);
  TextStyle style;
  style.size_px = 20;
  style.color = colors::kBlack;
  const PixelRect box = canvas.DrawText("Hello, figures", 30, 60, style);
  const Image image = Render(canvas);
  const int inside = CountNonWhite(image, box);
  EXPECT_GT(inside, 100);
  EXPECT_EQ(CountNonWhite(image, PixelRect{0, 0, image.width, image.height}), inside);
  // Left-aligned, bottom-anchored: the box starts at x = 30 and ends at y = 60.
  EXPECT_EQ(box.x0, 30);
  EXPECT_EQ(box.y1, 60);
  EXPECT_NEAR(box.width(), MeasureText("Hello, figures", 20).width, 1);
  EXPECT_GT(box.width(), 100);
  EXPECT_LT(box.height(), 35);
}

TEST(Text, AlignmentMovesTheBox) {
  TextStyle style;
  style.size_px = 16;
  const TextExtent extent = MeasureText("centred", 16);
  Canvas canvas(300, 100);
  style.align = TextAlign::kCenter;
  style.valign = TextVAlign::kMiddle;
  const PixelRect centred = canvas.DrawText("centred", 150, 50, style);
  EXPECT_NEAR(0.5 * (centred.x0 + centred.x1), 150.0, 1.0);
  EXPECT_NEAR(0.5 * (centred.y0 + centred.y1), 50.0, 1.0);
  EXPECT_NEAR(centred.width(), extent.width, 2);
  style.align = TextAlign::kRight;
  const PixelRect right = canvas.DrawText("centred", 280, 20, style);
  EXPECT_EQ(right.x1, 280);
}

TEST(Text, WidthGrowsWithTextAndSize) {
  EXPECT_EQ(MeasureText("", 14).width, 0);
  EXPECT_GT(MeasureText("ab", 14).width, MeasureText("a", 14).width);
  const TextExtent small = MeasureText("quality", 10), large = MeasureText("quality", 20);
  EXPECT_NEAR(large.width, 2 * small.width, 2);  // unhinted metrics scale linearly
  EXPECT_NEAR(large.height, 2 * small.height, 2);
}

TEST(Text, GreekAndSymbolsRenderWithInk) {
  // UTF-8 input is decoded: one two-byte character has the width of one
  // glyph, two characters are wider, and the glyph leaves ink.
  const TextExtent rho = MeasureText("\u03c1", 20), delta = MeasureText("\u03b4\u00b1", 20);
  EXPECT_GT(rho.width, 5);
  EXPECT_GT(delta.width, rho.width);
  Canvas canvas(60, 40);
  TextStyle style;
  style.size_px = 20;
  const PixelRect box = canvas.DrawText("\u03c1", 10, 30, style);
  const Image image = Render(canvas);
  int ink = 0;
  for (int y = box.y0; y < box.y1; ++y) {
    for (int x = box.x0; x < box.x1; ++x) ink += image.At(x, y) != colors::kWhite;
  }
  EXPECT_GT(ink, 10);
}

TEST(Text, RotatedTextIsTallAndInsideItsBox) {
  Canvas canvas(100, 300);
  TextStyle style;
  style.size_px = 18;
  style.rotated = true;
  style.align = TextAlign::kCenter;
  style.valign = TextVAlign::kTop;
  const PixelRect box = canvas.DrawText("agent a1 hypothesis", 20, 150, style);
  EXPECT_GT(box.height(), 3 * box.width());
  EXPECT_EQ(box.x0, 20);
  EXPECT_NEAR(0.5 * (box.y0 + box.y1), 150.0, 1.0);
  const Image image = Render(canvas);
  const int inside = CountNonWhite(image, box);
  EXPECT_GT(inside, 100);
  EXPECT_EQ(CountNonWhite(image, PixelRect{0, 0, image.width, image.height}), inside);
}

TEST(Text, InvalidUtf8IsReportedByWrite) {
  Canvas canvas(40, 20);
  canvas.DrawText("\xff\xfe", 5, 15, TextStyle{});
  const std::string path = TestDir() + "/bad_text.png";
  ExpectErrorNaming<std::runtime_error>([&] { canvas.Write(path); }, path);
  EXPECT_FALSE(fs::exists(path));
}

TEST(Text, SvgHoldsOneGlyphUsePerCharacterAndPdfEmbedsTheFont) {
  // Cairo's SVG surface writes text as glyph outlines: one <symbol> per
  // distinct glyph plus the font's .notdef glyph (subset index 0), and one
  // <use> per drawn character (spaces included).
  const std::string text = "agent a2";
  Canvas canvas(200, 40);
  canvas.DrawText(text, 10, 30, TextStyle{});
  const std::string dir = TestDir();
  canvas.Write(dir + "/t.svg");
  canvas.Write(dir + "/t.pdf");
  const std::string svg = ReadFile(dir + "/t.svg");
  EXPECT_EQ(CountOccurrences(svg, "xlink:href=\"#glyph"), static_cast<int>(text.size()));
  EXPECT_EQ(CountOccurrences(svg, "<symbol overflow=\"visible\" id=\"glyph"),
            static_cast<int>(std::set<char>(text.begin(), text.end()).size()) + 1);
  const std::string pdf = ReadFile(dir + "/t.pdf");
  EXPECT_NE(pdf.find("DejaVuSans"), std::string::npos);  // fontconfig found DejaVu Sans
}

// ------------------------------------------------------------------ heatmap

HeatmapSpec SmallHeatmap() {
  HeatmapSpec spec;
  spec.Resize(20, 30);
  spec.title = "Joint quality";
  for (int i = 0; i < spec.rows; ++i) {
    for (int j = 0; j < spec.cols; ++j) {
      HeatmapCell& c = spec.cell(i, j);
      c.status = (i + j) % 7 == 0 ? CellStatus::kCollision
                 : (i * j) % 5 == 1 ? CellStatus::kNotForceClosure
                                    : CellStatus::kOk;
      c.value = 0.5 + 0.5 * std::sin(0.3 * i + 0.2 * j);  // in [0, 1]
    }
  }
  spec.cell(0, 0) = {CellStatus::kCollision, 5.0};  // a large value must not matter
  spec.cell(2, 3) = {CellStatus::kOk, 2.0};         // the maximum
  spec.cell(3, 3) = {CellStatus::kOk, -1.0};        // the minimum
  spec.cell(4, 4) = {CellStatus::kNotForceClosure, 0.0};
  spec.markers.push_back({2, 3, MarkerShape::kRing, Rgb{230, 30, 30}, "GO optimum"});
  spec.markers.push_back({15, 20, MarkerShape::kCross, Rgb{255, 0, 255}, "DE choice"});
  return spec;
}

Rgb CellCentre(const Image& image, const HeatmapLayout& layout, int i, int j) {
  return image.At(layout.matrix.x0 + j * layout.cell_px + layout.cell_px / 2,
                  layout.matrix.y0 + i * layout.cell_px + layout.cell_px / 2);
}

TEST(Heatmap, CellsHaveTheirCategoryAndColormapColours) {
  const std::string path = TestDir() + "/heatmap.png";
  const HeatmapSpec spec = SmallHeatmap();
  const HeatmapLayout layout = WriteQualityHeatmap(path, spec);
  const Image image = ReadPng(path);
  ASSERT_EQ(image.width, layout.image_width);
  ASSERT_EQ(image.height, layout.image_height);
  EXPECT_EQ(layout.matrix.width(), spec.cols * layout.cell_px);
  EXPECT_EQ(layout.matrix.height(), spec.rows * layout.cell_px);
  EXPECT_DOUBLE_EQ(layout.value_min, -1.0);
  EXPECT_DOUBLE_EQ(layout.value_max, 2.0);
  EXPECT_EQ(CellCentre(image, layout, 0, 0), kHeatmapCollisionColor);
  EXPECT_EQ(CellCentre(image, layout, 4, 4), kHeatmapNotClosureColor);
  EXPECT_EQ(CellCentre(image, layout, 3, 3), ColormapViridis(0.0));
  // (2, 3) holds the maximum but carries the ring marker over its centre; its
  // corner pixel shows the cell colour.
  EXPECT_EQ(image.At(layout.matrix.x0 + 3 * layout.cell_px, layout.matrix.y0 + 2 * layout.cell_px),
            ColormapViridis(1.0));
  // Every cell's centre, away from the markers, has the colour its status and value say.
  for (int i = 0; i < spec.rows; ++i) {
    for (int j = 0; j < spec.cols; ++j) {
      if (std::abs(i - 2) + std::abs(j - 3) < 4 || std::abs(i - 15) + std::abs(j - 20) < 4) continue;
      const HeatmapCell& c = spec.cell(i, j);
      const Rgb expected = c.status == CellStatus::kCollision ? kHeatmapCollisionColor
                           : c.status == CellStatus::kNotForceClosure
                               ? kHeatmapNotClosureColor
                               : ColormapViridis((c.value + 1.0) / 3.0);
      ASSERT_EQ(CellCentre(image, layout, i, j), expected) << i << " " << j;
    }
  }
}

TEST(Heatmap, LegendColorbarAndMarkersAreDrawn) {
  const std::string path = TestDir() + "/heatmap.png";
  const HeatmapSpec spec = SmallHeatmap();
  const HeatmapLayout layout = WriteQualityHeatmap(path, spec);
  const Image image = ReadPng(path);
  EXPECT_GE(layout.legend.x0, layout.matrix.x1);  // legend beside, not over, the matrix
  EXPECT_LE(layout.legend.x1, image.width);
  EXPECT_LE(layout.legend.y1, image.height);
  EXPECT_GT(CountNonWhite(image, layout.legend), 1000);
  // Colour bar: top row near the colormap's top, bottom row near its bottom.
  const int mid_x = (layout.colorbar.x0 + layout.colorbar.x1) / 2;
  const Rgb top = image.At(mid_x, layout.colorbar.y0);
  const Rgb bottom = image.At(mid_x, layout.colorbar.y1 - 1);
  EXPECT_NEAR(top.g, ColormapViridis(1.0).g, 3);
  EXPECT_NEAR(top.r, ColormapViridis(1.0).r, 6);
  EXPECT_NEAR(bottom.r, ColormapViridis(0.0).r, 3);
  EXPECT_NEAR(bottom.b, ColormapViridis(0.0).b, 3);
  // Legend swatches of both categories.
  const PixelRect below_bar{layout.legend.x0, layout.colorbar.y1 + 1, layout.legend.x1,
                            layout.legend.y1};
  EXPECT_GT(CountColor(image, below_bar, kHeatmapCollisionColor), 100);
  EXPECT_GT(CountColor(image, below_bar, kHeatmapNotClosureColor), 100);
  // Each marker colour appears near its cell and in the legend.
  for (const HeatmapMarker& m : spec.markers) {
    const int cx = layout.matrix.x0 + m.col * layout.cell_px + layout.cell_px / 2;
    const int cy = layout.matrix.y0 + m.row * layout.cell_px + layout.cell_px / 2;
    const int reach = std::max(10, layout.cell_px);
    EXPECT_GT(CountColor(image, PixelRect{cx - reach, cy - reach, cx + reach, cy + reach}, m.color), 5)
        << m.label;
    EXPECT_GT(CountColor(image, below_bar, m.color), 3) << m.label;
  }
}

TEST(Heatmap, LargeMatrixKeepsTwoPixelsPerCell) {
  const std::string path = TestDir() + "/heatmap500.png";
  HeatmapSpec spec;
  spec.Resize(500, 500);
  for (int i = 0; i < 500; ++i) {
    for (int j = 0; j < 500; ++j) {
      spec.cell(i, j) = {(i * 31 + j * 17) % 11 == 0 ? CellStatus::kCollision : CellStatus::kOk,
                         static_cast<double>(i + j)};
    }
  }
  const HeatmapLayout layout = WriteQualityHeatmap(path, spec);
  const Image image = ReadPng(path);
  EXPECT_GE(layout.cell_px, 2);
  EXPECT_LE(image.width, 1500);
  EXPECT_GE(image.width, 800);
  EXPECT_EQ(CellCentre(image, layout, 499, 499), ColormapViridis(1.0));
  EXPECT_EQ(CellCentre(image, layout, 0, 1), ColormapViridis(1.0 / 998.0));
  EXPECT_EQ(CellCentre(image, layout, 0, 0), kHeatmapCollisionColor);
}

TEST(Heatmap, BadSpecThrows) {
  const std::string dir = TestDir();
  HeatmapSpec spec = SmallHeatmap();
  spec.cells.pop_back();
  EXPECT_THROW(WriteQualityHeatmap(dir + "/a.png", spec), std::invalid_argument);
  spec = SmallHeatmap();
  spec.markers.push_back({20, 0, MarkerShape::kRing, Rgb{}, "outside"});
  EXPECT_THROW(WriteQualityHeatmap(dir + "/b.png", spec), std::invalid_argument);
  EXPECT_THROW(spec.cell(20, 0), std::out_of_range);
  try {
    WriteQualityHeatmap("/nonexistent_cograsp_dir/h.png", SmallHeatmap());
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent_cograsp_dir/h.png"), std::string::npos);
  }
}

TEST(Heatmap, SvgDrawsTheAxisLabelsAsGlyphsAndCellsAsOneImage) {
  // The SVG keeps text as vector glyphs: one <use> per character, so a label
  // six characters longer adds exactly six glyph uses.
  const std::string dir = TestDir();
  HeatmapSpec spec = SmallHeatmap();
  spec.x_label = "j";
  const HeatmapLayout layout = WriteQualityHeatmap(dir + "/short.svg", spec);
  spec.x_label = "j of a2";
  WriteQualityHeatmap(dir + "/long.svg", spec);
  const std::string short_svg = ReadFile(dir + "/short.svg");
  const std::string long_svg = ReadFile(dir + "/long.svg");
  EXPECT_EQ(CountOccurrences(long_svg, "xlink:href=\"#glyph") -
                CountOccurrences(short_svg, "xlink:href=\"#glyph"),
            6);
  EXPECT_NE(short_svg.find("viewBox=\"0 0 " + std::to_string(layout.image_width) + " " +
                           std::to_string(layout.image_height) + "\""),
            std::string::npos);
  // The 20 x 30 cells and the colour bar are two embedded images, not 600 paths.
  EXPECT_EQ(CountOccurrences(short_svg, "<image"), 2);
  // The cells' image has one pixel per figure pixel, so viewers need not scale it.
  EXPECT_NE(short_svg.find("width=\"" + std::to_string(layout.matrix.width()) + "\" height=\"" +
                           std::to_string(layout.matrix.height()) + "\""),
            std::string::npos);
}

TEST(Heatmap, PdfOutputIsAPdf) {
  const std::string path = TestDir() + "/heatmap.pdf";
  const HeatmapLayout layout = WriteQualityHeatmap(path, SmallHeatmap());
  const std::string pdf = ReadFile(path);
  EXPECT_EQ(pdf.rfind("%PDF-", 0), 0u);
  EXPECT_NE(pdf.find("/MediaBox [ 0 0 " + std::to_string(layout.image_width) + " " +
                     std::to_string(layout.image_height) + " ]"),
            std::string::npos);
}

// ---------------------------------------------------------------- bar chart

BarChartSpec SmallBarChart() {
  BarChartSpec spec;
  spec.title = "Decrease from GO";
  spec.y_label = "% change";
  spec.groups = {"T1", "T2", "T3"};
  spec.series = {{"DI", {2.0, 4.0, -3.0}, {}, std::nullopt},
                 {"DA", {5.0, 1.0, 0.5}, {1.0, 0.5, 0.25}, std::nullopt}};
  spec.y_min = -5.0;
  spec.y_max = 10.0;
  return spec;
}

/// First row from the top (or bottom) of column @p x inside @p plot with @p color.
int FirstRowWithColor(const Image& image, const PixelRect& plot, int x, Rgb color, bool from_top) {
  for (int k = 0; k < plot.height(); ++k) {
    const int y = from_top ? plot.y0 + k : plot.y1 - 1 - k;
    if (image.At(x, y) == color) return y;
  }
  return -1;
}

TEST(BarChart, BarEdgesSitAtTheirValues) {
  const std::string path = TestDir() + "/bars.png";
  const BarChartSpec spec = SmallBarChart();
  const ChartLayout layout = WriteBarChart(path, spec);
  const Image image = ReadPng(path);
  ASSERT_EQ(image.width, spec.width);
  ASSERT_EQ(image.height, spec.height);
  EXPECT_DOUBLE_EQ(layout.y_min, -5.0);
  EXPECT_DOUBLE_EQ(layout.y_max, 10.0);
  const PixelRect& plot = layout.plot;
  auto row_of = [&](double v) { return plot.y1 - (v + 5.0) / 15.0 * plot.height(); };
  auto column_of = [&](int group, int series) {
    // Group g spans [g, g+1) of x in [0, 3]; bars fill its middle 80 %.
    const double x = group + 0.1 + (series + 0.5) * 0.4;
    return static_cast<int>(plot.x0 + x / 3.0 * plot.width());
  };
  const Rgb di = SeriesColor(0);
  // Positive bars: top edge at the value's row, bottom at zero.
  for (int g = 0; g < 2; ++g) {
    const int x = column_of(g, 0);
    EXPECT_NEAR(FirstRowWithColor(image, plot, x, di, true), row_of(spec.series[0].values[g]), 1.5);
    EXPECT_NEAR(FirstRowWithColor(image, plot, x, di, false) + 1, row_of(0.0), 1.5);
  }
  // Negative bar: top at zero, bottom edge at the value's row.
  const int x_neg = column_of(2, 0);
  EXPECT_NEAR(FirstRowWithColor(image, plot, x_neg, di, true), row_of(0.0), 1.5);
  EXPECT_NEAR(FirstRowWithColor(image, plot, x_neg, di, false) + 1, row_of(-3.0), 1.5);
  // Heights are proportional to the values: 4 is twice 2.
  const double zero = row_of(0.0);
  const double h2 = zero - FirstRowWithColor(image, plot, column_of(0, 0), di, true);
  const double h4 = zero - FirstRowWithColor(image, plot, column_of(1, 0), di, true);
  EXPECT_NEAR(h4 / h2, 2.0, 0.05);
}

TEST(BarChart, ErrorBarsAndLegend) {
  const std::string path = TestDir() + "/bars.png";
  const BarChartSpec spec = SmallBarChart();
  const ChartLayout layout = WriteBarChart(path, spec);
  const Image image = ReadPng(path);
  const PixelRect& plot = layout.plot;
  // DA in T1: value 5 +- 1, so the whisker reaches row(6) above the bar top row(5).
  const int x = static_cast<int>(plot.x0 + (0.1 + 1.5 * 0.4) / 3.0 * plot.width());
  auto row_of = [&](double v) { return plot.y1 - (v + 5.0) / 15.0 * plot.height(); };
  int top_dark = -1;
  for (int y = plot.y0; y < plot.y1 && top_dark < 0; ++y) {
    if (Luminance(image.At(x, y)) < 90) top_dark = y;
  }
  EXPECT_NEAR(top_dark, row_of(6.0), 2.0);
  EXPECT_GE(layout.legend.x0, plot.x1);
  EXPECT_GT(CountColor(image, layout.legend, SeriesColor(0)), 100);
  EXPECT_GT(CountColor(image, layout.legend, SeriesColor(1)), 100);
}

TEST(BarChart, DefaultRangeCoversTheDataAndZero) {
  const std::string path = TestDir() + "/bars_auto.png";
  BarChartSpec spec = SmallBarChart();
  spec.y_min.reset();
  spec.y_max.reset();
  const ChartLayout layout = WriteBarChart(path, spec);
  EXPECT_LE(layout.y_min, -3.0);
  EXPECT_GE(layout.y_max, 6.0);  // 5 + error 1
  EXPECT_GT(layout.y_min, -10.0);
  EXPECT_LT(layout.y_max, 12.0);
}

TEST(BarChart, LongTitleIsShrunkToStayInsideTheImage) {
  const std::string path = TestDir() + "/long_title.png";
  BarChartSpec spec = SmallBarChart();
  spec.width = 400;
  spec.height = 300;
  spec.title = "A very long title that would never fit into a chart only four hundred pixels wide";
  const ChartLayout layout = WriteBarChart(path, spec);
  const Image image = ReadPng(path);
  const PixelRect title_band{0, 0, image.width, layout.plot.y0 - 2};
  EXPECT_GT(CountNonWhite(image, title_band), 300);
  EXPECT_EQ(CountNonWhite(image, PixelRect{0, 0, 3, title_band.y1}), 0);
  EXPECT_EQ(CountNonWhite(image, PixelRect{image.width - 3, 0, image.width, title_band.y1}), 0);
}

TEST(BarChart, BadSpecThrows) {
  BarChartSpec spec = SmallBarChart();
  spec.series[1].values.pop_back();
  EXPECT_THROW(WriteBarChart(TestDir() + "/x.png", spec), std::invalid_argument);
  ExpectErrorNaming<std::runtime_error>(
      [] { WriteBarChart("/nonexistent_cograsp_dir/b.svg", SmallBarChart()); },
      "/nonexistent_cograsp_dir/b.svg");
}

TEST(BarChart, EveryFormatIsWrittenAndAnUnknownOneIsRefusedFirst) {
  const std::string dir = TestDir();
  for (const char* ext : {".png", ".svg", ".pdf"}) WriteBarChart(dir + "/b" + ext, SmallBarChart());
  EXPECT_EQ(ReadPng(dir + "/b.png").width, 1000);
  EXPECT_EQ(ReadFile(dir + "/b.svg").rfind("<?xml", 0), 0u);
  EXPECT_EQ(ReadFile(dir + "/b.pdf").rfind("%PDF-", 0), 0u);
  // The extension is checked before the spec.
  BarChartSpec bad = SmallBarChart();
  bad.groups.clear();
  ExpectErrorNaming<std::invalid_argument>([&] { WriteBarChart(dir + "/b.gif", bad); },
                                           dir + "/b.gif");
}

// ---------------------------------------------------------------- line plot

TEST(LinePlot, PointsAndBandsAreWhereTheDataSays) {
  const std::string path = TestDir() + "/lines.png";
  LinePlotSpec spec;
  spec.title = "Quality vs. hypotheses";
  spec.x_label = "N";
  spec.y_label = "quality";
  LineSeries line;
  line.name = "2x";
  for (int k = 0; k <= 10; ++k) {
    line.x.push_back(k);
    line.y.push_back(2.0 * k);
    line.y_error.push_back(1.0);
  }
  line.color = Rgb{200, 30, 30};
  spec.series.push_back(line);
  spec.x_min = 0.0;
  spec.x_max = 10.0;
  spec.y_min = -2.0;
  spec.y_max = 22.0;
  const ChartLayout layout = WriteLinePlot(path, spec);
  const Image image = ReadPng(path);
  const PixelRect& p = layout.plot;
  auto px = [&](double x) { return p.x0 + x / 10.0 * p.width(); };
  auto py = [&](double y) { return p.y1 - (y + 2.0) / 24.0 * p.height(); };
  // Marker centres have the series colour.
  for (int k : {1, 5, 9}) {
    EXPECT_EQ(image.At(static_cast<int>(px(k)), static_cast<int>(py(2.0 * k))), *line.color) << k;
  }
  // Inside the band (0.6 above the line at x = 2.5, between grid lines) the
  // pixel is a light tint of the colour; well outside (3 above) it is background.
  const int x = static_cast<int>(px(2.5));
  for (double tick : NiceTicks(0.0, 10.0, 8)) ASSERT_GT(std::abs(px(tick) - x), 2.0);
  const Rgb tint = image.At(x, static_cast<int>(py(5.6)));
  EXPECT_NEAR(tint.r, 255 + 0.22 * (200 - 255), 3);
  EXPECT_NEAR(tint.g, 255 + 0.22 * (30 - 255), 3);
  EXPECT_EQ(image.At(x, static_cast<int>(py(8.0))), colors::kWhite);
  EXPECT_GT(CountColor(image, layout.legend, *line.color), 20);
}

TEST(LinePlot, DataOutsideAGivenRangeIsClippedToThePlot) {
  const std::string path = TestDir() + "/clipped.png";
  LinePlotSpec spec;
  LineSeries line{"steep", {0, 1, 2, 3}, {0, 10, 20, 30}, {}, ErrorStyle::kNone,
                  PointMarker::kSquare, Rgb{0, 150, 0}, 3.0};
  spec.series.push_back(line);
  spec.y_min = 0.0;
  spec.y_max = 12.0;
  spec.show_legend = false;
  const ChartLayout layout = WriteLinePlot(path, spec);
  const Image image = ReadPng(path);
  const PixelRect& p = layout.plot;
  EXPECT_GT(CountColor(image, p, Rgb{0, 150, 0}), 50);
  EXPECT_EQ(CountColor(image, PixelRect{0, 0, image.width, p.y0 - 1}, Rgb{0, 150, 0}), 0);
}

TEST(LinePlot, DefaultRangeLeavesRoomAroundTheData) {
  const std::string path = TestDir() + "/auto.png";
  LinePlotSpec spec;
  spec.series.push_back(LineSeries{"a", {1, 2, 4}, {10, -5, 3}, {1, 1, 2}, ErrorStyle::kBars,
                                   PointMarker::kCircle, std::nullopt, 2.0});
  const ChartLayout layout = WriteLinePlot(path, spec);
  EXPECT_LT(layout.x_min, 1.0);
  EXPECT_GT(layout.x_max, 4.0);
  EXPECT_LT(layout.y_min, -6.0);  // -5 - error 1
  EXPECT_GT(layout.y_max, 11.0);  // 10 + error 1
  EXPECT_LT(layout.x_max - layout.x_min, 4.0);
  EXPECT_LT(layout.y_max - layout.y_min, 22.0);
}

TEST(LinePlot, BadSpecThrows) {
  LinePlotSpec spec;
  spec.series.push_back(LineSeries{"bad", {0, 1}, {0}, {}, ErrorStyle::kNone,
                                   PointMarker::kCircle, std::nullopt, 2.0});
  EXPECT_THROW(WriteLinePlot(TestDir() + "/x.png", spec), std::invalid_argument);
  spec.series[0].y = {0, 1};
  ExpectErrorNaming<std::runtime_error>([&] { WriteLinePlot("/nonexistent_cograsp_dir/l.pdf", spec); },
                                        "/nonexistent_cograsp_dir/l.pdf");
}

}  // namespace
}  // namespace cograsp
