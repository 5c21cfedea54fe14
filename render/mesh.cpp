#include "render/mesh.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace debrisbox {
namespace {

using Point = Mesh::Point;

// The unit normal of the edge from a to b, on the left of a->b for sign -1 and on its right for +1 (the
// outside of a counter-clockwise polygon for +1); zero for a degenerate edge.
Point outward(const Point& a, const Point& b, double sign) {
  const double dx = b.x - a.x, dy = b.y - a.y, l = std::hypot(dx, dy);
  if (!(l > 0)) return {0, 0};
  return {sign * dy / l, -sign * dx / l};
}

// The offset of a corner that moves both of its edges (outward unit normals n1, n2) out by one unit,
// limited to 4 units so that a sharp corner does not throw a spike across the frame.
Point miter(Point n1, Point n2) {
  double mx = n1.x + n2.x, my = n1.y + n2.y;
  const double d = 1 + n1.x * n2.x + n1.y * n2.y;
  if (d > 1e-9) mx /= d, my /= d;
  const double len = std::hypot(mx, my);
  if (len > 4) mx *= 4 / len, my *= 4 / len;
  return {mx, my};
}

}  // namespace

void Mesh::clear(double feather) { v_.clear(), i_.clear(), feather_ = feather; }

void Mesh::outlined_disk(double cx, double cy, double r_out, double r_in, Rgb fill, Rgb edge, std::uint8_t a) {
  const double h = r_out + 2 * feather_;  // the quad reaches past the soft rim
  const auto k = static_cast<std::uint32_t>(v_.size());
  for (const auto& [sx, sy] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
    v_.push_back({static_cast<float>(cx + sx * h), static_cast<float>(cy + sy * h), static_cast<float>(sx * h),
                  static_cast<float>(sy * h), static_cast<float>(r_out), static_cast<float>(r_in), 0, fill.r, fill.g,
                  fill.b, a, edge.r, edge.g, edge.b, 0});
  }
  tri(k, k + 1, k + 2), tri(k, k + 2, k + 3);
}

void Mesh::capsule(double ax, double ay, double bx, double by, double r, Rgb c) {
  const double len = std::hypot(bx - ax, by - ay);
  const double ux = len > 0 ? (bx - ax) / len : 1.0, uy = len > 0 ? (by - ay) / len : 0.0;
  const double h = r + 2 * feather_;
  const auto k = static_cast<std::uint32_t>(v_.size());
  // Corners in the segment's frame (along from a, across), which is also what the shader measures in.
  for (const auto& [along, across] : {std::pair{-h, -h}, {len + h, -h}, {len + h, h}, {-h, h}}) {
    v_.push_back({static_cast<float>(ax + along * ux - across * uy), static_cast<float>(ay + along * uy + across * ux),
                  static_cast<float>(along), static_cast<float>(across), static_cast<float>(r), static_cast<float>(r),
                  static_cast<float>(len), c.r, c.g, c.b, 255, c.r, c.g, c.b, 0});
  }
  tri(k, k + 1, k + 2), tri(k, k + 2, k + 3);
}

void Mesh::polygon(const Point* p, int n, Rgb c) {
  if (n < 3) return;
  double area2 = 0;
  for (int i = 0; i < n; ++i) area2 += p[i].x * p[(i + 1) % n].y - p[(i + 1) % n].x * p[i].y;
  const double out = area2 > 0 ? 1.0 : -1.0;
  const auto base = static_cast<std::uint32_t>(v_.size());
  for (int i = 0; i < n; ++i) {
    const Point m = miter(outward(p[(i + n - 1) % n], p[i], out), outward(p[i], p[(i + 1) % n], out));
    add(p[i].x - feather_ * m.x, p[i].y - feather_ * m.y, c, 255);  // base + 2i: inner
    add(p[i].x + feather_ * m.x, p[i].y + feather_ * m.y, c, 0);    // base + 2i + 1: outer
  }
  const auto un = static_cast<std::uint32_t>(n);
  for (std::uint32_t i = 1; i + 1 < un; ++i) tri(base, base + 2 * i, base + 2 * (i + 1));
  for (std::uint32_t i = 0; i < un; ++i) {
    const std::uint32_t j = (i + 1) % un;
    tri(base + 2 * i, base + 2 * i + 1, base + 2 * j + 1);
    tri(base + 2 * i, base + 2 * j + 1, base + 2 * j);
  }
}

void Mesh::rect(double x0, double y0, double x1, double y1, Rgb c, std::uint8_t a) {
  const auto k = add(x0, y0, c, a);
  add(x1, y0, c, a);
  add(x1, y1, c, a);
  add(x0, y1, c, a);
  tri(k, k + 1, k + 2), tri(k, k + 2, k + 3);
}

void Mesh::polyline(const std::vector<Point>& p, double w, Rgb c, bool closed) {
  const auto n = static_cast<int>(p.size());
  if (n < 2) return;
  const std::uint8_t a = thin_alpha(w);
  const double h = 0.5 * w, f = feather_;
  const auto base = static_cast<std::uint32_t>(v_.size());
  for (int i = 0; i < n; ++i) {
    const bool first = i == 0 && !closed, last = i == n - 1 && !closed;
    const Point n1 = first ? outward(p[i], p[1], 1) : outward(p[(i + n - 1) % n], p[i], 1);
    const Point n2 = last ? n1 : outward(p[i], p[(i + 1) % n], 1);
    const Point m = miter(n1, n2);
    // Along the line, outward at an open end, so that the end is feathered too: the tangent of the normal
    // (nx, ny) is (-ny, nx).
    const double tx = first ? n1.y : last ? -n1.y : 0, ty = first ? -n1.x : last ? n1.x : 0;
    const double x = p[i].x, y = p[i].y;
    // Four rails: outer left (alpha 0), inner left, inner right, outer right.
    add(x + (h + f) * m.x + f * tx, y + (h + f) * m.y + f * ty, c, 0);
    add(x + (h - f) * m.x - f * tx, y + (h - f) * m.y - f * ty, c, a);
    add(x - (h - f) * m.x - f * tx, y - (h - f) * m.y - f * ty, c, a);
    add(x - (h + f) * m.x + f * tx, y - (h + f) * m.y + f * ty, c, 0);
  }
  const int pieces = closed ? n : n - 1;
  for (int i = 0; i < pieces; ++i) {
    const std::uint32_t u = base + 4 * static_cast<std::uint32_t>(i);
    const std::uint32_t v = base + 4 * static_cast<std::uint32_t>((i + 1) % n);
    for (std::uint32_t k = 0; k < 3; ++k) tri(u + k, v + k, v + k + 1), tri(u + k, v + k + 1, u + k + 1);
  }
  if (!closed) {  // the feathered square ends
    for (std::uint32_t e : {base, base + 4 * static_cast<std::uint32_t>(n - 1)}) {
      tri(e, e + 1, e + 2), tri(e, e + 2, e + 3);
    }
  }
}

void Mesh::arrow(double ax, double ay, double bx, double by, double w, double head, Rgb c) {
  const double len = std::hypot(bx - ax, by - ay);
  if (!(len > 0)) return;
  head = std::min(head, 0.35 * len);
  const double ux = (bx - ax) / len, uy = (by - ay) / len;
  const double hx = bx - ux * head, hy = by - uy * head;
  capsule(ax, ay, hx, hy, 0.5 * w, c);
  const double half = std::max(0.45 * head, 0.9 * w);
  const Point t[3] = {{bx, by}, {hx - uy * half, hy + ux * half}, {hx + uy * half, hy - ux * half}};
  polygon(t, 3, c);
}

// A line thinner than the soft band would lose its middle to the two ramps: it is widened to the band (w is
// changed), and the alpha returned keeps the ink it would have had.
std::uint8_t Mesh::thin_alpha(double& w) const {
  if (w >= 2 * feather_) return 255;
  const auto a = static_cast<std::uint8_t>(std::lround(255 * std::max(w, 0.0) / (2 * feather_)));
  w = 2 * feather_;
  return a;
}

std::uint32_t Mesh::add(double x, double y, Rgb c, std::uint8_t a) {
  v_.push_back({static_cast<float>(x), static_cast<float>(y), 0, 0, kNoDisk, kNoDisk, 0, c.r, c.g, c.b, a, c.r, c.g,
                c.b, 0});
  return static_cast<std::uint32_t>(v_.size() - 1);
}

void Mesh::tri(std::uint32_t a, std::uint32_t b, std::uint32_t c) { i_.insert(i_.end(), {a, b, c}); }

}  // namespace debrisbox
