// Text in the frames (time label, legend, scale labels) from a real font through FreeType, drawn into the
// CPU copy of the image after the GL readback: the glyphs are alpha-blended at the final resolution, so
// they stay crisp whatever supersampling the geometry used.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "render/palette.h"

// FreeType's handles, so that this header does not pull in <ft2build.h>.
struct FT_LibraryRec_;
struct FT_FaceRec_;

namespace debrisbox {

class TextRenderer {
 public:
  // Debian's fonts-dejavu-core.
  static constexpr const char* kDefaultFont = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

  // Throws std::runtime_error naming the font file when it is missing or FreeType cannot read it.
  explicit TextRenderer(const std::string& font_path = kDefaultFont);
  ~TextRenderer();
  TextRenderer(const TextRenderer&) = delete;
  TextRenderer& operator=(const TextRenderer&) = delete;

  // Size of a UTF-8 line at `pixel_size` (the font's em in pixels): its advance width, and how far the
  // font's line box reaches above and below the baseline.
  struct Extent {
    int width, ascent, descent;
  };
  Extent measure(std::string_view utf8, int pixel_size);

  // Draws a UTF-8 line into a top-to-bottom RGB image (width*height*3 bytes) with its line box's top-left
  // corner at pixel (x, y_top), blending `colour` by the glyph coverage. Clipped to the image. Returns the
  // width drawn (the advance).
  int draw(std::uint8_t* rgb, int width, int height, std::string_view utf8, int x, int y_top, int pixel_size,
           Rgb colour);

 private:
  struct Glyph {
    int width = 0, rows = 0;  // bitmap size
    int left = 0, top = 0;    // bitmap offset from the pen position (top: above the baseline)
    int advance = 0;          // pixels
    std::vector<std::uint8_t> coverage;
  };
  const Glyph& glyph(char32_t code, int pixel_size);
  void set_size(int pixel_size);

  std::string path_;
  FT_LibraryRec_* library_ = nullptr;
  FT_FaceRec_* face_ = nullptr;
  int current_size_ = 0;
  std::map<std::pair<int, char32_t>, Glyph> cache_;  // rasterised once per size and character
};

// The code points of a UTF-8 string (an invalid byte becomes U+FFFD).
std::u32string decode_utf8(std::string_view s);

}  // namespace debrisbox
