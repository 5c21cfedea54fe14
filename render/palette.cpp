#include "render/palette.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace debrisbox {

Rgb class_colour(int c) {
  static constexpr std::array<Rgb, kClassCount> kPalette = {{
      {158, 202, 225},  // small: light blue
      {49, 130, 189},   // medium: blue
      {244, 165, 40},   // large: orange
      {139, 0, 0},      // boulder: dark red
  }};
  return kPalette[static_cast<std::size_t>(std::clamp(c, 0, kClassCount - 1))];
}

Rgb outline_of(Rgb fill) {
  auto dark = [](std::uint8_t v) { return static_cast<std::uint8_t>(v * 0.55); };
  return {dark(fill.r), dark(fill.g), dark(fill.b)};
}

Rgb viridis(double t) {
  // matplotlib's viridis at 0, 0.25, 0.5, 0.75, 1; linear in between.
  static constexpr std::array<std::array<double, 3>, 5> kStops = {{
      {68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}}};
  if (!(t > 0)) t = 0;  // also NaN
  if (t > 1) t = 1;
  const double s = t * 4;
  const auto i = std::min<std::size_t>(static_cast<std::size_t>(s), 3);
  const double f = s - static_cast<double>(i);
  auto mix = [&](int k) {
    const auto ku = static_cast<std::size_t>(k);
    return static_cast<std::uint8_t>(std::lround(kStops[i][ku] + f * (kStops[i + 1][ku] - kStops[i][ku])));
  };
  return {mix(0), mix(1), mix(2)};
}

}  // namespace debrisbox
