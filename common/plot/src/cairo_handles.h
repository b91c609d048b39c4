#pragma once
/// @file Internal: owning handles for Cairo objects and the figures' font.

#include <cairo.h>

#include <memory>

namespace cograsp {
namespace internal {

/// Releases a cairo_surface_t reference.
struct SurfaceDeleter {
  void operator()(cairo_surface_t* surface) const { cairo_surface_destroy(surface); }
};
/// Releases a cairo_t reference.
struct ContextDeleter {
  void operator()(cairo_t* cr) const { cairo_destroy(cr); }
};

/// An owned Cairo surface.
using SurfacePtr = std::unique_ptr<cairo_surface_t, SurfaceDeleter>;
/// An owned Cairo context.
using ContextPtr = std::unique_ptr<cairo_t, ContextDeleter>;

/// A context drawing on @p surface (which it keeps a reference to).
ContextPtr MakeContext(cairo_surface_t* surface);

/// Selects kFontFamily at @p size_px on @p cr with unhinted metrics, so text
/// measures the same on the scratch surface, in PNG, SVG and PDF.
void SetFigureFont(cairo_t* cr, double size_px);

}  // namespace internal
}  // namespace cograsp
