// Text metrics and font selection through Cairo's toy text API (fontconfig
// finds kFontFamily; Cairo renders it with FreeType internally).

#include <cmath>

#include "cairo_handles.h"
#include "cograsp/plot/plot.h"

namespace cograsp {
namespace internal {

ContextPtr MakeContext(cairo_surface_t* surface) { return ContextPtr(cairo_create(surface)); }

void SetFigureFont(cairo_t* cr, double size_px) {
  cairo_select_font_face(cr, kFontFamily, CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size_px);
  cairo_font_options_t* options = cairo_font_options_create();
  cairo_font_options_set_hint_metrics(options, CAIRO_HINT_METRICS_OFF);
  cairo_font_options_set_antialias(options, CAIRO_ANTIALIAS_GRAY);
  cairo_set_font_options(cr, options);
  cairo_font_options_destroy(options);
}

}  // namespace internal

TextExtent MeasureText(const std::string& text, double size_px) {
  // One scratch context per thread: text is measured without drawing.
  thread_local const internal::SurfacePtr scratch(
      cairo_image_surface_create(CAIRO_FORMAT_A8, 1, 1));
  thread_local const internal::ContextPtr cr = internal::MakeContext(scratch.get());
  internal::SetFigureFont(cr.get(), size_px);
  cairo_font_extents_t font;
  cairo_font_extents(cr.get(), &font);
  cairo_text_extents_t ink;
  cairo_text_extents(cr.get(), text.c_str(), &ink);
  return TextExtent{static_cast<int>(std::ceil(ink.x_advance)),
                    static_cast<int>(std::ceil(font.ascent + font.descent))};
}

}  // namespace cograsp
