#include "yuv420.h"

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

void rgb_to_i420(const std::uint8_t* rgb, int width, int height, std::vector<std::uint8_t>& yuv) {
  const auto w = static_cast<std::size_t>(width), h = static_cast<std::size_t>(height);
  yuv.resize(w * h * 3 / 2);
  std::uint8_t* yp = yuv.data();
  std::uint8_t* up = yp + w * h;
  std::uint8_t* vp = up + (w / 2) * (h / 2);
  for (std::size_t j = 0; j < h; ++j) {
    const std::uint8_t* s = rgb + j * w * 3;
    std::uint8_t* d = yp + j * w;
    for (std::size_t i = 0; i < w; ++i, s += 3) {
      d[i] = static_cast<std::uint8_t>(16 + ((kYr * s[0] + kYg * s[1] + kYb * s[2] + kHalf) >> 16));
    }
  }
  for (std::size_t j = 0; j < h / 2; ++j) {
    const std::uint8_t* a = rgb + 2 * j * w * 3;
    const std::uint8_t* b = a + w * 3;
    for (std::size_t i = 0; i < w / 2; ++i, a += 6, b += 6) {
      const int r = a[0] + a[3] + b[0] + b[3], g = a[1] + a[4] + b[1] + b[4], bl = a[2] + a[5] + b[2] + b[5];
      // The sums are 4x the mean: shift by 18 instead of 16.
      const int u = kUr * r + kUg * g + kUb * bl + 4 * kHalf, v = kVr * r + kVg * g + kVb * bl + 4 * kHalf;
      up[j * (w / 2) + i] = static_cast<std::uint8_t>(128 + (u >> 18));
      vp[j * (w / 2) + i] = static_cast<std::uint8_t>(128 + (v >> 18));
    }
  }
}

}  // namespace debrisbox
