#pragma once
/// @file Internal: FreeType rendering of a string into a coverage bitmap.

#include <cstdint>
#include <string>
#include <vector>

namespace cograsp {
namespace internal {

/// A string rendered horizontally. Bitmap coordinates (u, v): u to the right
/// along the text, v downward; the pen starts at u = origin_u on the baseline
/// v = baseline_v. The layout box is u in [origin_u, origin_u + advance),
/// v in [baseline_v - ascender, baseline_v + descender).
struct TextBitmap {
  int width = 0;                   ///< bitmap columns.
  int height = 0;                  ///< bitmap rows.
  std::vector<std::uint8_t> alpha; ///< coverage 0..255, row-major.
  int origin_u = 0;                ///< column of the pen start.
  int baseline_v = 0;              ///< row of the baseline.
  int advance = 0;                 ///< advance width.
  int ascender = 0;                ///< pixels above the baseline.
  int descender = 0;               ///< pixels below the baseline (positive).
};

/// Renders @p text (UTF-8) at @p size_px with the default font.
TextBitmap RenderText(const std::string& text, double size_px);

}  // namespace internal
}  // namespace cograsp
