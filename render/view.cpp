#include "render/view.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace debrisbox {

double pixels_per_metre(const View& v) { return v.width_px / v.width_m; }

double view_height_m(const View& v) { return v.width_m * v.height_px / v.width_px; }

PixelPoint to_pixel(const View& v, double x, double y) {
  // Rotate the world about the view centre, then scale; rows grow downwards.
  const double c = std::cos(v.rotation), s = std::sin(v.rotation);
  const double dx = x - v.cx, dy = y - v.cy;
  const double rx = c * dx - s * dy, ry = s * dx + c * dy;
  const double k = pixels_per_metre(v);
  return {0.5 * v.width_px + rx * k, 0.5 * v.height_px - ry * k};
}

void to_world(const View& v, PixelPoint p, double& x, double& y) {
  const double k = pixels_per_metre(v);
  const double rx = (p.col - 0.5 * v.width_px) / k, ry = (0.5 * v.height_px - p.row) / k;
  const double c = std::cos(v.rotation), s = std::sin(v.rotation);
  x = v.cx + c * rx + s * ry;
  y = v.cy - s * rx + c * ry;
}

View fit_view(double xmin, double ymin, double xmax, double ymax, int width_px, int height_px, double margin,
              double rotation) {
  // Extent of the box's corners in the rotated (screen-aligned) frame.
  const double c = std::cos(rotation), s = std::sin(rotation);
  double umin = std::numeric_limits<double>::infinity(), umax = -umin, wmin = umin, wmax = -umin;
  for (double x : {xmin, xmax}) {
    for (double y : {ymin, ymax}) {
      const double u = c * x - s * y, w = s * x + c * y;
      umin = std::min(umin, u), umax = std::max(umax, u);
      wmin = std::min(wmin, w), wmax = std::max(wmax, w);
    }
  }
  const double aspect = static_cast<double>(width_px) / height_px;
  double width = std::max(umax - umin, (wmax - wmin) * aspect);
  if (!(width > 0) || !std::isfinite(width)) width = 1.0;
  width /= std::max(1e-9, 1.0 - 2.0 * margin);  // margin is a fraction of the shown extent
  // The box centre, rotated back into the world.
  const double uc = 0.5 * (umin + umax), wc = 0.5 * (wmin + wmax);
  View v{c * uc + s * wc, -s * uc + c * wc, width, width_px, height_px, rotation};
  if (!std::isfinite(v.cx) || !std::isfinite(v.cy)) v.cx = v.cy = 0;
  return v;
}

View whole_domain_view(const FrameSnapshot& s, int width_px, int height_px, double margin, double rotation) {
  const double inf = std::numeric_limits<double>::infinity();
  double xmin = inf, ymin = inf, xmax = -inf, ymax = -inf;
  auto add = [&](double x, double y, double r) {
    xmin = std::min(xmin, x - r), xmax = std::max(xmax, x + r);
    ymin = std::min(ymin, y - r), ymax = std::max(ymax, y + r);
  };
  for (const auto& d : s.disks) add(d.x, d.y, d.r);
  for (const auto& g : s.segments) add(g.ax, g.ay, 0), add(g.bx, g.by, 0);
  if (xmin > xmax) return View{0, 0, 1.0, width_px, height_px, rotation};
  return fit_view(xmin, ymin, xmax, ymax, width_px, height_px, margin, rotation);
}

View front_view(const FrameSnapshot& s, double dir_x, double dir_y, double width_m, int width_px,
                int height_px, double rotation, double ahead) {
  View v{0, 0, width_m, width_px, height_px, rotation};
  const double n = std::hypot(dir_x, dir_y);
  if (s.disks.empty() || !(n > 0)) return v;
  const double ux = dir_x / n, uy = dir_y / n;  // along the direction
  const double px = -uy, py = ux;               // across it
  double front = -std::numeric_limits<double>::infinity();
  for (const auto& d : s.disks) front = std::max(front, d.x * ux + d.y * uy + d.r);
  // Across: the mean of the disks in the stretch the view shows behind the front, so the flow stays in frame
  // rather than the bed under the front disk being centred.
  const double behind = (1.0 - ahead) * width_m;
  double sum = 0;
  int count = 0;
  for (const auto& d : s.disks) {
    if (d.x * ux + d.y * uy >= front - behind) sum += d.x * px + d.y * py, ++count;
  }
  const double across = count > 0 ? sum / count : 0.0;
  const double along = front + (ahead - 0.5) * width_m;
  v.cx = along * ux + across * px;
  v.cy = along * uy + across * py;
  return v;
}

}  // namespace debrisbox
