// Canvas on Cairo: drawing goes to a recording surface (vectors), and Write
// replays it onto an image surface (PNG), an SVG surface or a PDF surface.

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "cairo_handles.h"
#include "cograsp/plot/plot.h"

namespace cograsp {
namespace {

void SetSource(cairo_t* cr, Rgb color, double alpha = 1.0) {
  cairo_set_source_rgba(cr, color.r / 255.0, color.g / 255.0, color.b / 255.0,
                        std::clamp(alpha, 0.0, 1.0));
}

/// The open output file and the first error that happened writing it.
struct OutputFile {
  std::FILE* file = nullptr;
  int error = 0;  // errno of the first failed write, 0 if none
};

/// cairo_write_func_t appending to an OutputFile.
cairo_status_t WriteChunk(void* closure, const unsigned char* data, unsigned int length) {
  auto* out = static_cast<OutputFile*>(closure);
  if (std::fwrite(data, 1, length, out->file) != length) {
    if (out->error == 0) out->error = errno != 0 ? errno : EIO;
    return CAIRO_STATUS_WRITE_ERROR;
  }
  return CAIRO_STATUS_SUCCESS;
}

[[noreturn]] void ThrowWriteError(const std::string& path, const std::string& reason) {
  throw std::runtime_error("plot: cannot write '" + path + "': " + reason);
}

}  // namespace

FigureFormat FigureFormatOf(const std::string& path) {
  const size_t dot = path.find_last_of('.');
  const size_t slash = path.find_last_of('/');
  std::string ext;
  if (dot != std::string::npos && (slash == std::string::npos || dot > slash)) {
    ext = path.substr(dot + 1);
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  if (ext == "png") return FigureFormat::kPng;
  if (ext == "svg") return FigureFormat::kSvg;
  if (ext == "pdf") return FigureFormat::kPdf;
  throw std::invalid_argument("plot: '" + path +
                              "' has no figure extension (.png, .svg or .pdf)");
}

struct Canvas::Cairo {
  internal::SurfacePtr recording;
  internal::ContextPtr cr;
};

Canvas::Canvas(int width, int height, Rgb background) : width_(width), height_(height) {
  if (width < 1 || height < 1 || width > 20000 || height > 20000) {
    throw std::invalid_argument("plot: canvas size " + std::to_string(width) + "x" +
                                std::to_string(height) + " is outside [1, 20000]");
  }
  const cairo_rectangle_t extents{0.0, 0.0, static_cast<double>(width),
                                  static_cast<double>(height)};
  cairo_ = std::make_unique<Cairo>();
  cairo_->recording.reset(cairo_recording_surface_create(CAIRO_CONTENT_COLOR, &extents));
  cairo_->cr = internal::MakeContext(cairo_->recording.get());
  cairo_t* cr = cairo_->cr.get();
  SetSource(cr, background);
  cairo_paint(cr);
}

Canvas::~Canvas() = default;

void Canvas::SetClip(const PixelRect& rect) {
  cairo_t* cr = cairo_->cr.get();
  cairo_reset_clip(cr);
  cairo_rectangle(cr, rect.x0, rect.y0, std::max(0, rect.width()), std::max(0, rect.height()));
  cairo_clip(cr);
}

void Canvas::ResetClip() { cairo_reset_clip(cairo_->cr.get()); }

void Canvas::FillRect(const PixelRect& rect, Rgb color) { BlendRect(rect, color, 1.0); }

void Canvas::BlendRect(const PixelRect& rect, Rgb color, double alpha) {
  if (rect.width() <= 0 || rect.height() <= 0) return;
  cairo_t* cr = cairo_->cr.get();
  SetSource(cr, color, alpha);
  cairo_rectangle(cr, rect.x0, rect.y0, rect.width(), rect.height());
  cairo_fill(cr);
}

void Canvas::StrokeRect(const PixelRect& rect, Rgb color) {
  if (rect.width() <= 0 || rect.height() <= 0) return;
  // Four whole-pixel strips rather than a stroked path, so the outline is
  // exactly one pixel wide and sharp in the PNG.
  DrawHLine(rect.x0, rect.x1 - 1, rect.y0, color);
  DrawHLine(rect.x0, rect.x1 - 1, rect.y1 - 1, color);
  DrawVLine(rect.x0, rect.y0, rect.y1 - 1, color);
  DrawVLine(rect.x1 - 1, rect.y0, rect.y1 - 1, color);
}

void Canvas::DrawHLine(int x0, int x1, int y, Rgb color) {
  if (x0 > x1) std::swap(x0, x1);
  FillRect(PixelRect{x0, y, x1 + 1, y + 1}, color);
}

void Canvas::DrawVLine(int x, int y0, int y1, Rgb color) {
  if (y0 > y1) std::swap(y0, y1);
  FillRect(PixelRect{x, y0, x + 1, y1 + 1}, color);
}

void Canvas::DrawLine(double x0, double y0, double x1, double y1, Rgb color,
                      double thickness) {
  cairo_t* cr = cairo_->cr.get();
  SetSource(cr, color);
  cairo_set_line_width(cr, thickness);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_move_to(cr, x0, y0);
  cairo_line_to(cr, x1, y1);
  cairo_stroke(cr);
}

void Canvas::DrawCircle(double cx, double cy, double radius, Rgb color, double thickness) {
  cairo_t* cr = cairo_->cr.get();
  SetSource(cr, color);
  cairo_set_line_width(cr, thickness);
  cairo_new_path(cr);
  cairo_arc(cr, cx, cy, radius, 0.0, 2.0 * M_PI);
  cairo_stroke(cr);
}

void Canvas::FillCircle(double cx, double cy, double radius, Rgb color) {
  cairo_t* cr = cairo_->cr.get();
  SetSource(cr, color);
  cairo_new_path(cr);
  cairo_arc(cr, cx, cy, radius, 0.0, 2.0 * M_PI);
  cairo_fill(cr);
}

void Canvas::FillPolygon(const std::vector<std::pair<double, double>>& points, Rgb color,
                         double alpha) {
  if (points.size() < 3) return;
  cairo_t* cr = cairo_->cr.get();
  SetSource(cr, color, alpha);
  cairo_new_path(cr);
  for (const auto& [x, y] : points) cairo_line_to(cr, x, y);
  cairo_close_path(cr);
  cairo_fill(cr);
}

void Canvas::DrawImage(const PixelRect& rect, int columns, int rows,
                       const std::vector<Rgb>& pixels) {
  if (columns < 1 || rows < 1 || pixels.size() != static_cast<size_t>(columns) * rows) {
    throw std::invalid_argument("plot: image of " + std::to_string(columns) + "x" +
                                std::to_string(rows) + " needs that many pixels, got " +
                                std::to_string(pixels.size()));
  }
  if (rect.width() <= 0 || rect.height() <= 0) return;
  // Each source pixel is repeated into a block of the whole pixels it covers
  // (up to 4 million pixels in all), so the embedded image is drawn at about its own
  // size: SVG viewers, which may smooth a scaled image (Cairo's SVG surface
  // does not pass CAIRO_FILTER_NEAREST on), then still show flat cells.
  int block_x = std::max(1, rect.width() / columns), block_y = std::max(1, rect.height() / rows);
  if (static_cast<double>(columns) * block_x * rows * block_y > 4e6) block_x = block_y = 1;
  const int image_w = columns * block_x, image_h = rows * block_y;
  internal::SurfacePtr image(cairo_image_surface_create(CAIRO_FORMAT_RGB24, image_w, image_h));
  if (cairo_surface_status(image.get()) != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error(std::string("plot: cannot create an image: ") +
                             cairo_status_to_string(cairo_surface_status(image.get())));
  }
  cairo_surface_flush(image.get());
  unsigned char* data = cairo_image_surface_get_data(image.get());
  const int stride = cairo_image_surface_get_stride(image.get());
  for (int y = 0; y < image_h; ++y) {
    auto* row = reinterpret_cast<std::uint32_t*>(data + static_cast<size_t>(y) * stride);
    const size_t source_row = static_cast<size_t>(y / block_y) * columns;
    for (int x = 0; x < image_w; ++x) {
      const Rgb& p = pixels[source_row + x / block_x];
      row[x] = (std::uint32_t{p.r} << 16) | (std::uint32_t{p.g} << 8) | p.b;  // native xRGB
    }
  }
  cairo_surface_mark_dirty(image.get());
  cairo_t* cr = cairo_->cr.get();
  cairo_save(cr);
  cairo_translate(cr, rect.x0, rect.y0);
  cairo_scale(cr, static_cast<double>(rect.width()) / image_w,
              static_cast<double>(rect.height()) / image_h);
  cairo_set_source_surface(cr, image.get(), 0.0, 0.0);
  cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_NEAREST);
  cairo_rectangle(cr, 0.0, 0.0, image_w, image_h);
  cairo_fill(cr);
  cairo_restore(cr);
}

PixelRect Canvas::DrawText(const std::string& text, double x, double y, const TextStyle& style) {
  cairo_t* cr = cairo_->cr.get();
  internal::SetFigureFont(cr, style.size_px);
  cairo_font_extents_t font;
  cairo_font_extents(cr, &font);
  cairo_text_extents_t ink;
  cairo_text_extents(cr, text.c_str(), &ink);
  const double advance = ink.x_advance;
  const double line_height = font.ascent + font.descent;
  const double along = style.align == TextAlign::kLeft     ? 0.0
                       : style.align == TextAlign::kCenter ? 0.5 * advance
                                                           : advance;
  const double across = style.valign == TextVAlign::kTop      ? 0.0
                        : style.valign == TextVAlign::kMiddle ? 0.5 * line_height
                                                              : line_height;
  cairo_save(cr);
  cairo_translate(cr, x, y);
  if (style.rotated) cairo_rotate(cr, -0.5 * M_PI);  // reads upward
  // In text coordinates (u along the text, v down across it) the layout box is
  // [-along, advance - along) x [-across, line_height - across).
  cairo_move_to(cr, -along, font.ascent - across);
  SetSource(cr, style.color);
  cairo_show_text(cr, text.c_str());
  cairo_new_path(cr);
  cairo_restore(cr);

  double u0 = -along, u1 = advance - along, v0 = -across, v1 = line_height - across;
  double x0, x1, y0, y1;
  if (!style.rotated) {
    x0 = x + u0, x1 = x + u1, y0 = y + v0, y1 = y + v1;
  } else {  // (u, v) -> (x + v, y - u)
    x0 = x + v0, x1 = x + v1, y0 = y - u1, y1 = y - u0;
  }
  return PixelRect{static_cast<int>(std::floor(x0)), static_cast<int>(std::floor(y0)),
                   static_cast<int>(std::ceil(x1)), static_cast<int>(std::ceil(y1))};
}

void Canvas::Write(const std::string& path) const {
  const FigureFormat format = FigureFormatOf(path);
  const cairo_status_t drawn = cairo_status(cairo_->cr.get());
  if (drawn != CAIRO_STATUS_SUCCESS) {
    ThrowWriteError(path, std::string("drawing failed: ") + cairo_status_to_string(drawn));
  }
  errno = 0;
  OutputFile out;
  out.file = std::fopen(path.c_str(), "wb");
  if (out.file == nullptr) ThrowWriteError(path, std::strerror(errno));

  internal::SurfacePtr target;
  if (format == FigureFormat::kPng) {
    target.reset(cairo_image_surface_create(CAIRO_FORMAT_RGB24, width_, height_));
  } else if (format == FigureFormat::kSvg) {
    target.reset(cairo_svg_surface_create_for_stream(WriteChunk, &out, width_, height_));
  } else {
    target.reset(cairo_pdf_surface_create_for_stream(WriteChunk, &out, width_, height_));
  }
  {
    internal::ContextPtr cr = internal::MakeContext(target.get());
    cairo_set_source_surface(cr.get(), cairo_->recording.get(), 0.0, 0.0);
    cairo_paint(cr.get());
  }
  cairo_status_t status;
  if (format == FigureFormat::kPng) {
    cairo_surface_flush(target.get());
    status = cairo_surface_write_to_png_stream(target.get(), WriteChunk, &out);
  } else {
    cairo_surface_finish(target.get());  // SVG and PDF are written out here
    status = cairo_surface_status(target.get());
  }
  const bool closed = std::fclose(out.file) == 0;
  if (status != CAIRO_STATUS_SUCCESS || out.error != 0 || !closed) {
    std::remove(path.c_str());  // leave no truncated figure behind
    ThrowWriteError(path, out.error != 0 ? std::strerror(out.error)
                          : status != CAIRO_STATUS_SUCCESS ? cairo_status_to_string(status)
                                                           : std::strerror(errno));
  }
}

}  // namespace cograsp
