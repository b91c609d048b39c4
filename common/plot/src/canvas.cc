#include <png.h>

#include <algorithm>
#include <cmath>
#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "cograsp/plot/plot.h"
#include "text.h"

namespace cograsp {
namespace {

double Clamp01(double v) { return std::min(1.0, std::max(0.0, v)); }

/// Distance from point (px, py) to the segment (x0, y0)-(x1, y1).
double DistanceToSegment(double px, double py, double x0, double y0, double x1, double y1) {
  const double dx = x1 - x0, dy = y1 - y0;
  const double length_sq = dx * dx + dy * dy;
  double t = length_sq > 0 ? ((px - x0) * dx + (py - y0) * dy) / length_sq : 0.0;
  t = Clamp01(t);
  return std::hypot(px - (x0 + t * dx), py - (y0 + t * dy));
}

}  // namespace

Canvas::Canvas(int width, int height, Rgb background)
    : width_(width), height_(height), clip_{0, 0, width, height} {
  if (width < 1 || height < 1 || width > 20000 || height > 20000) {
    throw std::invalid_argument("plot: canvas size " + std::to_string(width) + "x" +
                                std::to_string(height) + " is outside [1, 20000]");
  }
  rgb_.resize(static_cast<size_t>(width) * height * 3);
  for (size_t i = 0; i < rgb_.size(); i += 3) {
    rgb_[i] = background.r;
    rgb_[i + 1] = background.g;
    rgb_[i + 2] = background.b;
  }
}

Rgb Canvas::At(int x, int y) const {
  if (x < 0 || y < 0 || x >= width_ || y >= height_) {
    throw std::out_of_range("plot: pixel (" + std::to_string(x) + ", " + std::to_string(y) +
                            ") is outside the canvas");
  }
  const size_t i = (static_cast<size_t>(y) * width_ + x) * 3;
  return Rgb{rgb_[i], rgb_[i + 1], rgb_[i + 2]};
}

void Canvas::SetClip(const PixelRect& rect) {
  clip_ = PixelRect{std::max(0, rect.x0), std::max(0, rect.y0), std::min(width_, rect.x1),
                    std::min(height_, rect.y1)};
}

void Canvas::ResetClip() { clip_ = PixelRect{0, 0, width_, height_}; }

void Canvas::SetPixel(int x, int y, Rgb color) {
  if (!clip_.Contains(x, y)) return;
  const size_t i = (static_cast<size_t>(y) * width_ + x) * 3;
  rgb_[i] = color.r;
  rgb_[i + 1] = color.g;
  rgb_[i + 2] = color.b;
}

void Canvas::BlendPixel(int x, int y, Rgb color, double alpha) {
  if (!clip_.Contains(x, y)) return;
  alpha = Clamp01(alpha);
  if (alpha <= 0.0) return;
  const size_t i = (static_cast<size_t>(y) * width_ + x) * 3;
  const std::uint8_t src[3] = {color.r, color.g, color.b};
  for (int k = 0; k < 3; ++k) {
    rgb_[i + k] = static_cast<std::uint8_t>(
        std::lround(rgb_[i + k] * (1.0 - alpha) + src[k] * alpha));
  }
}

void Canvas::FillRect(const PixelRect& rect, Rgb color) {
  for (int y = std::max(0, rect.y0); y < std::min(height_, rect.y1); ++y) {
    for (int x = std::max(0, rect.x0); x < std::min(width_, rect.x1); ++x) SetPixel(x, y, color);
  }
}

void Canvas::BlendRect(const PixelRect& rect, Rgb color, double alpha) {
  for (int y = std::max(0, rect.y0); y < std::min(height_, rect.y1); ++y) {
    for (int x = std::max(0, rect.x0); x < std::min(width_, rect.x1); ++x) {
      BlendPixel(x, y, color, alpha);
    }
  }
}

void Canvas::StrokeRect(const PixelRect& rect, Rgb color) {
  if (rect.width() <= 0 || rect.height() <= 0) return;
  DrawHLine(rect.x0, rect.x1 - 1, rect.y0, color);
  DrawHLine(rect.x0, rect.x1 - 1, rect.y1 - 1, color);
  DrawVLine(rect.x0, rect.y0, rect.y1 - 1, color);
  DrawVLine(rect.x1 - 1, rect.y0, rect.y1 - 1, color);
}

void Canvas::DrawHLine(int x0, int x1, int y, Rgb color) {
  if (x0 > x1) std::swap(x0, x1);
  for (int x = x0; x <= x1; ++x) SetPixel(x, y, color);
}

void Canvas::DrawVLine(int x, int y0, int y1, Rgb color) {
  if (y0 > y1) std::swap(y0, y1);
  for (int y = y0; y <= y1; ++y) SetPixel(x, y, color);
}

void Canvas::DrawLine(double x0, double y0, double x1, double y1, Rgb color,
                      double thickness) {
  const double half = 0.5 * thickness;
  const int xa = std::max(0, static_cast<int>(std::floor(std::min(x0, x1) - half - 1)));
  const int xb = std::min(width_ - 1, static_cast<int>(std::ceil(std::max(x0, x1) + half + 1)));
  const int ya = std::max(0, static_cast<int>(std::floor(std::min(y0, y1) - half - 1)));
  const int yb = std::min(height_ - 1, static_cast<int>(std::ceil(std::max(y0, y1) + half + 1)));
  for (int y = ya; y <= yb; ++y) {
    for (int x = xa; x <= xb; ++x) {
      const double d = DistanceToSegment(x + 0.5, y + 0.5, x0, y0, x1, y1);
      BlendPixel(x, y, color, half + 0.5 - d);
    }
  }
}

void Canvas::DrawCircle(double cx, double cy, double radius, Rgb color, double thickness) {
  const double reach = radius + 0.5 * thickness + 1.0;
  for (int y = static_cast<int>(std::floor(cy - reach)); y <= std::ceil(cy + reach); ++y) {
    for (int x = static_cast<int>(std::floor(cx - reach)); x <= std::ceil(cx + reach); ++x) {
      const double d = std::hypot(x + 0.5 - cx, y + 0.5 - cy);
      BlendPixel(x, y, color, 0.5 * thickness + 0.5 - std::abs(d - radius));
    }
  }
}

void Canvas::FillCircle(double cx, double cy, double radius, Rgb color) {
  const double reach = radius + 1.0;
  for (int y = static_cast<int>(std::floor(cy - reach)); y <= std::ceil(cy + reach); ++y) {
    for (int x = static_cast<int>(std::floor(cx - reach)); x <= std::ceil(cx + reach); ++x) {
      const double d = std::hypot(x + 0.5 - cx, y + 0.5 - cy);
      BlendPixel(x, y, color, radius + 0.5 - d);
    }
  }
}

PixelRect Canvas::DrawText(const std::string& text, double x, double y, const TextStyle& style) {
  const internal::TextBitmap bitmap = internal::RenderText(text, style.size_px);
  const double along = style.align == TextAlign::kLeft     ? 0.0
                       : style.align == TextAlign::kCenter ? 0.5 * bitmap.advance
                                                           : bitmap.advance;
  const int line_height = bitmap.ascender + bitmap.descender;
  const double across = style.valign == TextVAlign::kTop      ? 0.0
                        : style.valign == TextVAlign::kMiddle ? 0.5 * line_height
                                                              : line_height;
  const int layout_top_v = bitmap.baseline_v - bitmap.ascender;  // bitmap row of the box top
  // Canvas position of bitmap pixel (0, 0) and the unit steps of u and v.
  int origin_x, origin_y, du_x, du_y, dv_x, dv_y;
  if (!style.rotated) {
    origin_x = static_cast<int>(std::lround(x - along)) - bitmap.origin_u;
    origin_y = static_cast<int>(std::lround(y - across)) - layout_top_v;
    du_x = 1; du_y = 0; dv_x = 0; dv_y = 1;
  } else {
    const int box_left = static_cast<int>(std::lround(x - across));
    const int box_bottom = static_cast<int>(std::lround(y + along));
    origin_x = box_left - layout_top_v;
    origin_y = box_bottom - 1 + bitmap.origin_u;
    du_x = 0; du_y = -1; dv_x = 1; dv_y = 0;
  }
  for (int v = 0; v < bitmap.height; ++v) {
    for (int u = 0; u < bitmap.width; ++u) {
      const std::uint8_t a = bitmap.alpha[v * bitmap.width + u];
      if (a == 0) continue;
      BlendPixel(origin_x + u * du_x + v * dv_x, origin_y + u * du_y + v * dv_y, style.color,
                 a / 255.0);
    }
  }
  const int ex = origin_x + (bitmap.width - 1) * du_x + (bitmap.height - 1) * dv_x;
  const int ey = origin_y + (bitmap.width - 1) * du_y + (bitmap.height - 1) * dv_y;
  return PixelRect{std::min(origin_x, ex), std::min(origin_y, ey), std::max(origin_x, ex) + 1,
                   std::max(origin_y, ey) + 1};
}

void Canvas::WritePng(const std::string& path) const {
  png_image image;
  std::memset(&image, 0, sizeof(image));
  image.version = PNG_IMAGE_VERSION;
  image.width = static_cast<png_uint_32>(width_);
  image.height = static_cast<png_uint_32>(height_);
  image.format = PNG_FORMAT_RGB;
  errno = 0;
  const int ok = png_image_write_to_file(&image, path.c_str(), 0, rgb_.data(), width_ * 3,
                                         nullptr);
  if (ok == 0) {
    const std::string reason = image.message[0] != '\0' ? image.message : "unknown error";
    const std::string errno_text = errno != 0 ? std::string(" (") + std::strerror(errno) + ")" : "";
    png_image_free(&image);
    throw std::runtime_error("plot: cannot write PNG '" + path + "': " + reason + errno_text);
  }
}

}  // namespace cograsp
