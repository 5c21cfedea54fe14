// The renderer's colours: a fixed palette for the radius classes (boulders dark red so they stand out
// against the blues and orange of the ordinary disks) and a perceptual colormap for speed (viridis,
// approximated by 5 stops, readable in grey and by colour-blind readers).
#pragma once

#include <cstdint>

namespace debrisbox {

struct Rgb {
  std::uint8_t r, g, b;
  friend bool operator==(const Rgb&, const Rgb&) = default;
};

inline constexpr Rgb kBackground{255, 255, 255};
inline constexpr Rgb kWallColour{64, 64, 64};     // dark grey
inline constexpr Rgb kInkColour{0, 0, 0};         // text, scale bar, arrows' outline
inline constexpr Rgb kVelocityColour{20, 20, 20}; // velocity arrows
inline constexpr Rgb kForceColour{200, 30, 160};  // wall-force arrows (magenta: distinct from every class)

inline constexpr int kClassCount = 4;  // 0 small, 1 medium, 2 large, 3 boulder

// The fill colour of radius class c (classes beyond the palette reuse its last colours, negative ones the first).
Rgb class_colour(int c);
// The outline of a disk of fill colour `fill`: the same hue, darker.
Rgb outline_of(Rgb fill);
// Viridis at t in [0, 1] (clamped): dark purple at 0, yellow at 1.
Rgb viridis(double t);

}  // namespace debrisbox
