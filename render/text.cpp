#include "render/text.h"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <filesystem>
#include <stdexcept>

namespace debrisbox {

std::u32string decode_utf8(std::string_view s) {
  std::u32string out;
  for (std::size_t i = 0; i < s.size();) {
    const auto b = static_cast<unsigned char>(s[i]);
    int extra = b < 0x80 ? 0 : (b >> 5) == 0x6 ? 1 : (b >> 4) == 0xE ? 2 : (b >> 3) == 0x1E ? 3 : -1;
    if (extra < 0 || i + static_cast<std::size_t>(extra) >= s.size()) {  // bad lead byte or cut short
      out.push_back(U'\uFFFD');
      ++i;
      continue;
    }
    char32_t c = extra == 0 ? b : b & (0x3F >> extra);
    bool ok = true;
    for (int k = 1; k <= extra; ++k) {
      const auto t = static_cast<unsigned char>(s[i + static_cast<std::size_t>(k)]);
      if ((t & 0xC0) != 0x80) ok = false;
      c = (c << 6) | (t & 0x3F);
    }
    out.push_back(ok ? c : U'\uFFFD');
    i += ok ? static_cast<std::size_t>(extra) + 1 : 1;
  }
  return out;
}

TextRenderer::TextRenderer(const std::string& font_path) : path_(font_path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(font_path, ec)) {
    throw std::runtime_error("font " + font_path +
                             " not found (the renderer uses DejaVu Sans: apt-get install fonts-dejavu-core)");
  }
  if (FT_Init_FreeType(&library_) != 0) {
    library_ = nullptr;
    throw std::runtime_error("FreeType could not be initialised");
  }
  if (FT_New_Face(library_, font_path.c_str(), 0, &face_) != 0) {
    face_ = nullptr;
    FT_Done_FreeType(library_);
    throw std::runtime_error("FreeType cannot read the font " + font_path);
  }
}

TextRenderer::~TextRenderer() {
  if (face_) FT_Done_Face(face_);
  if (library_) FT_Done_FreeType(library_);
}

void TextRenderer::set_size(int pixel_size) {
  if (pixel_size == current_size_) return;
  if (FT_Set_Pixel_Sizes(face_, 0, static_cast<FT_UInt>(pixel_size)) != 0) {
    throw std::runtime_error("font " + path_ + " cannot be set to " + std::to_string(pixel_size) + " px");
  }
  current_size_ = pixel_size;
}

const TextRenderer::Glyph& TextRenderer::glyph(char32_t code, int pixel_size) {
  const auto key = std::make_pair(pixel_size, code);
  if (auto it = cache_.find(key); it != cache_.end()) return it->second;
  set_size(pixel_size);
  Glyph g;
  // Light hinting: sharp vertical metrics without distorting the shapes; a missing character draws the
  // font's .notdef box rather than failing the frame.
  if (FT_Load_Char(face_, code, FT_LOAD_RENDER | FT_LOAD_TARGET_LIGHT) == 0) {
    const FT_GlyphSlot slot = face_->glyph;
    const FT_Bitmap& bm = slot->bitmap;
    g.width = static_cast<int>(bm.width);
    g.rows = static_cast<int>(bm.rows);
    g.left = slot->bitmap_left;
    g.top = slot->bitmap_top;
    g.advance = static_cast<int>((slot->advance.x + 32) >> 6);
    if (bm.pixel_mode == FT_PIXEL_MODE_GRAY) {
      g.coverage.resize(static_cast<std::size_t>(g.width) * static_cast<std::size_t>(g.rows));
      for (int r = 0; r < g.rows; ++r) {
        const unsigned char* src = bm.buffer + static_cast<std::ptrdiff_t>(r) * bm.pitch;
        std::copy(src, src + g.width, g.coverage.begin() + static_cast<std::ptrdiff_t>(r) * g.width);
      }
    } else {
      g.width = g.rows = 0;  // not a grey bitmap (cannot happen with FT_LOAD_RENDER's default mode)
    }
  }
  return cache_.emplace(key, std::move(g)).first->second;
}

TextRenderer::Extent TextRenderer::measure(std::string_view utf8, int pixel_size) {
  set_size(pixel_size);
  const int ascent = static_cast<int>((face_->size->metrics.ascender + 63) >> 6);
  const int descent = static_cast<int>((-face_->size->metrics.descender + 63) >> 6);
  int width = 0;
  for (char32_t c : decode_utf8(utf8)) width += glyph(c, pixel_size).advance;
  return {width, ascent, descent};
}

int TextRenderer::draw(std::uint8_t* rgb, int width, int height, std::string_view utf8, int x, int y_top,
                       int pixel_size, Rgb colour) {
  const Extent e = measure(utf8, pixel_size);
  const int baseline = y_top + e.ascent;
  int pen = x;
  for (char32_t c : decode_utf8(utf8)) {
    const Glyph& g = glyph(c, pixel_size);
    const int x0 = pen + g.left, y0 = baseline - g.top;
    for (int r = 0; r < g.rows; ++r) {
      const int y = y0 + r;
      if (y < 0 || y >= height) continue;
      for (int k = 0; k < g.width; ++k) {
        const int px = x0 + k;
        if (px < 0 || px >= width) continue;
        const int a = g.coverage[static_cast<std::size_t>(r * g.width + k)];
        if (a == 0) continue;
        std::uint8_t* p = rgb + (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                                 static_cast<std::size_t>(px)) * 3;
        // Blending in sRGB values directly: what every simple text renderer does, and fine for dark ink.
        p[0] = static_cast<std::uint8_t>((colour.r * a + p[0] * (255 - a) + 127) / 255);
        p[1] = static_cast<std::uint8_t>((colour.g * a + p[1] * (255 - a) + 127) / 255);
        p[2] = static_cast<std::uint8_t>((colour.b * a + p[2] * (255 - a) + 127) / 255);
      }
    }
    pen += g.advance;
  }
  return pen - x;
}

}  // namespace debrisbox
