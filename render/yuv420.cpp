#include "render/yuv420.h"

#include <array>
#include <cstddef>

namespace debrisbox {
namespace {

// BT.709 (Kr = 0.2126, Kb = 0.0722) scaled to 219 levels of luma and 224 of chroma, in 16-bit fixed point,
// rounded so that each chroma row sums to zero (grey has no chroma); within 0.6 of the exact code values.
constexpr int kYr = 11966, kYg = 40254, kYb = 4064;
constexpr int kUr = -6596, kUg = -22188, kUb = 28784;
constexpr int kVr = 28785, kVg = -26145, kVb = -2640;
constexpr int kHalf = 1 << 15;

}  // namespace

Yuv bt709_limited(int r, int g, int b) {
  // >> of a negative int is a floor division in C++20; with half a unit added first, rounding to nearest.
  return {16 + ((kYr * r + kYg * g + kYb * b + kHalf) >> 16), 128 + ((kUr * r + kUg * g + kUb * b + kHalf) >> 16),
          128 + ((kVr * r + kVg * g + kVb * b + kHalf) >> 16)};
}

namespace {

// Luma as three table lookups (the products, with the offset and rounding folded into the red table).
struct LumaTables {
  std::array<int, 256> r, g, b;
};
const LumaTables& luma_tables() {
  static const LumaTables t = [] {
    LumaTables t{};
    for (int i = 0; i < 256; ++i) t.r[i] = kYr * i + kHalf + (16 << 16), t.g[i] = kYg * i, t.b[i] = kYb * i;
    return t;
  }();
  return t;
}

std::uint32_t rgb_bits(const std::uint8_t* p) { return p[0] | (p[1] << 8) | (p[2] << 16); }

}  // namespace

void rgb_to_i420(const std::uint8_t* rgb, int width, int height, std::vector<std::uint8_t>& yuv) {
  const auto w = static_cast<std::size_t>(width), h = static_cast<std::size_t>(height);
  yuv.resize(w * h * 3 / 2);
  std::uint8_t* yp = yuv.data();
  std::uint8_t* up = yp + w * h;
  std::uint8_t* vp = up + (w / 2) * (h / 2);
  const LumaTables& t = luma_tables();
  auto luma = [&t](const std::uint8_t* p) {
    return static_cast<std::uint8_t>((t.r[p[0]] + t.g[p[1]] + t.b[p[2]]) >> 16);
  };
  // One pass over each pair of rows: the luma of a 2x2 block's pixels and the block's chroma, so that the
  // frame is read once. Most blocks of a frame are one colour (background, disk interiors): those are
  // converted once.
  for (std::size_t j = 0; j < h / 2; ++j) {
    const std::uint8_t* a = rgb + 2 * j * w * 3;
    const std::uint8_t* b = a + w * 3;
    std::uint8_t* ya = yp + 2 * j * w;
    std::uint8_t* yb = ya + w;
    std::uint8_t* u = up + j * (w / 2);
    std::uint8_t* v = vp + j * (w / 2);
    for (std::size_t i = 0; i < w / 2; ++i, a += 6, b += 6) {
      const std::uint32_t c = rgb_bits(a);
      if (rgb_bits(a + 3) == c && rgb_bits(b) == c && rgb_bits(b + 3) == c) {
        const Yuv one = bt709_limited(a[0], a[1], a[2]);
        ya[2 * i] = ya[2 * i + 1] = yb[2 * i] = yb[2 * i + 1] = static_cast<std::uint8_t>(one.y);
        u[i] = static_cast<std::uint8_t>(one.cb);
        v[i] = static_cast<std::uint8_t>(one.cr);
        continue;
      }
      ya[2 * i] = luma(a), ya[2 * i + 1] = luma(a + 3);
      yb[2 * i] = luma(b), yb[2 * i + 1] = luma(b + 3);
      const int r = a[0] + a[3] + b[0] + b[3], g = a[1] + a[4] + b[1] + b[4], bl = a[2] + a[5] + b[2] + b[5];
      // The sums are 4x the mean: shift by 18 instead of 16.
      u[i] = static_cast<std::uint8_t>(128 + ((kUr * r + kUg * g + kUb * bl + 4 * kHalf) >> 18));
      v[i] = static_cast<std::uint8_t>(128 + ((kVr * r + kVg * g + kVb * bl + 4 * kHalf) >> 18));
    }
  }
}

}  // namespace debrisbox
