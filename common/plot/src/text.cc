#include "text.h"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <stdexcept>

#include "cograsp/plot/plot.h"

namespace cograsp {
namespace internal {
namespace {

/// The FreeType library and the default face, loaded once per process.
class FontFace {
 public:
  static FontFace& Get() {
    static FontFace instance;
    return instance;
  }
  FT_Face face() {
    if (face_ == nullptr) Load();
    return face_;
  }
  void SetPath(const std::string& path) {
    if (face_ != nullptr) FT_Done_Face(face_);
    face_ = nullptr;
    path_ = path;
  }
  std::mutex& mutex() { return mutex_; }

 private:
  FontFace() = default;
  ~FontFace() {
    if (face_ != nullptr) FT_Done_Face(face_);
    if (library_ != nullptr) FT_Done_FreeType(library_);
  }
  void Load() {
    const std::string& path = path_;
    std::FILE* probe = std::fopen(path.c_str(), "rb");
    if (probe == nullptr) {
      throw std::runtime_error("plot: font file '" + path +
                               "' not found (install the Debian package fonts-dejavu-core)");
    }
    std::fclose(probe);
    if (library_ == nullptr && FT_Init_FreeType(&library_) != 0) {
      library_ = nullptr;
      throw std::runtime_error("plot: FreeType initialisation failed");
    }
    if (FT_New_Face(library_, path.c_str(), 0, &face_) != 0) {
      face_ = nullptr;
      throw std::runtime_error("plot: font file '" + path + "' cannot be loaded by FreeType");
    }
  }
  FT_Library library_ = nullptr;
  FT_Face face_ = nullptr;
  std::string path_ = kDefaultFontPath;
  std::mutex mutex_;
};

/// Decodes UTF-8; invalid bytes become U+FFFD.
std::vector<char32_t> DecodeUtf8(const std::string& text) {
  std::vector<char32_t> out;
  size_t i = 0;
  while (i < text.size()) {
    const auto c = static_cast<unsigned char>(text[i]);
    int extra = -1;
    char32_t code = 0;
    if (c < 0x80) { extra = 0; code = c; }
    else if ((c & 0xE0) == 0xC0) { extra = 1; code = c & 0x1F; }
    else if ((c & 0xF0) == 0xE0) { extra = 2; code = c & 0x0F; }
    else if ((c & 0xF8) == 0xF0) { extra = 3; code = c & 0x07; }
    bool valid = extra >= 0 && i + extra < text.size();
    for (int k = 1; valid && k <= extra; ++k) {
      const auto next = static_cast<unsigned char>(text[i + k]);
      valid = (next & 0xC0) == 0x80;
      code = (code << 6) | (next & 0x3F);
    }
    out.push_back(valid ? code : 0xFFFD);
    i += valid ? extra + 1 : 1;
  }
  return out;
}

/// One rendered glyph and where its bitmap's top-left corner goes (pen space,
/// baseline at v = 0).
struct PlacedGlyph {
  int left = 0;
  int top = 0;
  int width = 0;
  int rows = 0;
  std::vector<std::uint8_t> coverage;
};

PlacedGlyph CopyGlyph(FT_GlyphSlot slot, int pen_u) {
  PlacedGlyph glyph;
  glyph.left = pen_u + slot->bitmap_left;
  glyph.top = -slot->bitmap_top;
  glyph.width = static_cast<int>(slot->bitmap.width);
  glyph.rows = static_cast<int>(slot->bitmap.rows);
  glyph.coverage.resize(static_cast<size_t>(glyph.width) * glyph.rows);
  for (int r = 0; r < glyph.rows; ++r) {
    const std::uint8_t* row = slot->bitmap.buffer + r * slot->bitmap.pitch;
    std::copy(row, row + glyph.width, glyph.coverage.begin() + r * glyph.width);
  }
  return glyph;
}

}  // namespace

TextBitmap RenderText(const std::string& text, double size_px) {
  if (!(size_px >= 1.0 && size_px <= 500.0)) {
    throw std::invalid_argument("plot: text size " + std::to_string(size_px) +
                                " px is outside [1, 500]");
  }
  FontFace& font = FontFace::Get();
  std::lock_guard<std::mutex> lock(font.mutex());
  FT_Face face = font.face();
  FT_Set_Char_Size(face, 0, static_cast<FT_F26Dot6>(std::lround(size_px * 64.0)), 72, 72);
  TextBitmap out;
  out.ascender = static_cast<int>(std::lround(face->size->metrics.ascender / 64.0));
  out.descender = static_cast<int>(std::lround(-face->size->metrics.descender / 64.0));

  std::vector<PlacedGlyph> glyphs;
  long pen_26_6 = 0;
  FT_UInt previous = 0;
  for (char32_t code : DecodeUtf8(text)) {
    const FT_UInt index = FT_Get_Char_Index(face, code);
    if (previous != 0 && index != 0 && FT_HAS_KERNING(face)) {
      FT_Vector kerning;
      FT_Get_Kerning(face, previous, index, FT_KERNING_DEFAULT, &kerning);
      pen_26_6 += kerning.x;
    }
    if (FT_Load_Glyph(face, index, FT_LOAD_RENDER) != 0) continue;
    glyphs.push_back(CopyGlyph(face->glyph, static_cast<int>(std::lround(pen_26_6 / 64.0))));
    pen_26_6 += face->glyph->advance.x;
    previous = index;
  }
  out.advance = static_cast<int>(std::lround(pen_26_6 / 64.0));

  // Bounds in pen space: the layout box united with every glyph's ink.
  int u0 = 0, u1 = out.advance, v0 = -out.ascender, v1 = out.descender;
  for (const PlacedGlyph& g : glyphs) {
    if (g.width == 0 || g.rows == 0) continue;
    u0 = std::min(u0, g.left);
    u1 = std::max(u1, g.left + g.width);
    v0 = std::min(v0, g.top);
    v1 = std::max(v1, g.top + g.rows);
  }
  out.width = std::max(1, u1 - u0);
  out.height = std::max(1, v1 - v0);
  out.origin_u = -u0;
  out.baseline_v = -v0;
  out.alpha.assign(static_cast<size_t>(out.width) * out.height, 0);
  for (const PlacedGlyph& g : glyphs) {
    for (int r = 0; r < g.rows; ++r) {
      for (int c = 0; c < g.width; ++c) {
        std::uint8_t& dst = out.alpha[(g.top + r - v0) * out.width + (g.left + c - u0)];
        dst = std::max(dst, g.coverage[r * g.width + c]);
      }
    }
  }
  return out;
}

}  // namespace internal

void SetFontPath(const std::string& path) {
  internal::FontFace& font = internal::FontFace::Get();
  std::lock_guard<std::mutex> lock(font.mutex());
  font.SetPath(path);
}

TextExtent MeasureText(const std::string& text, double size_px) {
  const internal::TextBitmap bitmap = internal::RenderText(text, size_px);
  return TextExtent{bitmap.advance, bitmap.ascender + bitmap.descender};
}

}  // namespace cograsp
