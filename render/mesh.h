// What a frame is made of before OpenGL sees it: indexed triangles in supersampled GL pixels (origin bottom
// left, y up), sent by the renderer with one glDrawElements. Edges are anti-aliased analytically, so that a
// frame needs no supersampling (llvmpipe's cost grows with pixels and triangles: 3x3 supersampling of
// 60-triangle disks took 40 ms a frame):
// - a disk, with its outline, is one quad; the renderer's fragment shader computes each pixel's distance from
//   the centre and covers it by how far inside the rim it is (a one-pixel ramp), and picks the outline or fill
//   colour the same way; a capsule (an arrow's shaft) is the same with the distance to a segment, a disk being
//   a capsule of length zero;
// - a straight-edged shape is its polygon inset by the feather at full alpha, in a band twice the feather
//   wide along its outline whose alpha falls to zero ("feathering"); the shader leaves it alone (its radius is
//   kNoDisk).
// Only geometry lives here: no GL call, so that it can be checked vertex by vertex.
#pragma once

#include <cstdint>
#include <vector>

#include "render/palette.h"

namespace debrisbox {

class Mesh {
 public:
  // The layout the renderer's shader reads: texture coordinate 0 is (dx, dy, r_out, r_in), texture
  // coordinate 1 is `length`, the primary colour (r, g, b, a), the secondary colour (er, eg, eb).
  struct Vertex {
    float x, y;
    float dx, dy, r_out, r_in;     // offset from the disk's centre and its radii, GL pixels
    float length;                  // of a capsule's segment, along dx from its start
    std::uint8_t r, g, b, a;       // fill colour and coverage
    std::uint8_t er, eg, eb, pad;  // outline colour
  };
  struct Point {
    double x, y;
  };
  // The radius given to straight-edged shapes: far enough that the shader covers every pixel fully.
  static constexpr float kNoDisk = 1e30f;

  // `feather`: half the width of the soft band along straight edges, in GL pixels (half a final pixel).
  void clear(double feather);

  // A disk of colour `fill` inside an outline band of colour `edge` between r_in and r_out.
  void outlined_disk(double cx, double cy, double r_out, double r_in, Rgb fill, Rgb edge, std::uint8_t a = 255);
  // The points within r of the segment from a to b (a line of width 2r with round ends): one quad.
  void capsule(double ax, double ay, double bx, double by, double r, Rgb c);
  // A convex polygon (either orientation) with feathered edges.
  void polygon(const Point* p, int n, Rgb c);
  // An axis-aligned rectangle with hard edges (overlay boxes on whole pixels).
  void rect(double x0, double y0, double x1, double y1, Rgb c, std::uint8_t a = 255);
  // A polyline of width w (walls: chains of elements) with mitred joins, so that consecutive pieces share
  // their edges instead of overlapping (overlapping soft edges would darken every joint). Open ends are cut
  // square; `closed` joins the last point to the first. A line thinner than the soft band is drawn as wide
  // as the band, fainter in proportion.
  void polyline(const std::vector<Point>& p, double w, Rgb c, bool closed);
  // An arrow from a to b: a shaft of width w and a triangular head of the given length.
  void arrow(double ax, double ay, double bx, double by, double w, double head, Rgb c);

  const std::vector<Vertex>& vertices() const { return v_; }
  const std::vector<std::uint32_t>& indices() const { return i_; }  // three per triangle

 private:
  std::uint8_t thin_alpha(double& w) const;
  std::uint32_t add(double x, double y, Rgb c, std::uint8_t a);
  void tri(std::uint32_t a, std::uint32_t b, std::uint32_t c);

  std::vector<Vertex> v_;
  std::vector<std::uint32_t> i_;
  double feather_ = 0.5;
};

}  // namespace debrisbox
