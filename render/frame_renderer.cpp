#include "frame_renderer.h"

#include <GL/osmesa.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <unordered_map>
#include <utility>

#include "palette.h"
#include "text.h"

#if defined(__SANITIZE_ADDRESS__)
// LeakSanitizer (the -DDEBRISBOX_SANITIZE=ON build): Mesa's OSMesa never frees a few hundred bytes of
// framebuffer bookkeeping per context (its own leak, nothing this code can release), which would otherwise
// fail every process that renders a frame. This hook is LSan's way for a program to ship its suppressions;
// it lives in the renderer so that every executable that draws frames gets it.
extern "C" const char* __lsan_default_suppressions() { return "leak:libOSMesa.so\n"; }
#endif

namespace debrisbox {

double round_down_nice(double x) {
  if (!(x > 0) || !std::isfinite(x)) return 1.0;
  const double p = std::pow(10.0, std::floor(std::log10(x)));
  // Guard against log10 rounding (e.g. x = 1000 giving p = 100 and a ratio of 10).
  const double m = x / p * (1 + 1e-12);
  return (m >= 10 ? 10 : m >= 5 ? 5 : m >= 2 ? 2 : 1) * p;
}

namespace {

constexpr double kPi = 3.14159265358979323846;

// A value as a label: "10", "0.5", "12.3" (about 3 significant digits, trailing zeros dropped; an exponent
// only outside 0.001 to 10^6).
std::string number(double v) {
  char buf[32];
  const double a = std::fabs(v);
  if (a != 0 && (a < 1e-3 || a >= 1e6)) std::snprintf(buf, sizeof buf, "%.3g", v);
  else std::snprintf(buf, sizeof buf, "%.*f", a >= 100 || a == std::floor(a) ? 0 : a >= 10 ? 1 : a >= 1 ? 2 : 3,
                     v);
  // Drop trailing zeros of a decimal part ("0.500" -> "0.5").
  std::string s = buf;
  if (s.find('.') != std::string::npos && s.find('e') == std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  return s;
}

// A force per metre with an SI prefix: "1 MN/m", "200 kN/m", "50 N/m".
std::string force_label(double f) {
  if (f >= 1e9) return number(f / 1e9) + " GN/m";
  if (f >= 1e6) return number(f / 1e6) + " MN/m";
  if (f >= 1e3) return number(f / 1e3) + " kN/m";
  return number(f) + " N/m";
}

// Indexed triangles of one colour each, in supersampled GL pixels (origin bottom left, y up), drawn with one
// glDrawElements: vertex arrays of OpenGL 1.1, which any OSMesa context has. Flat shading, since no
// primitive has a gradient.
class Mesh {
 public:
  struct Vertex {
    float x, y;
    std::uint8_t r, g, b, a;
  };

  void clear() { v_.clear(), i_.clear(); }

  void triangle(double x0, double y0, double x1, double y1, double x2, double y2, Rgb c, std::uint8_t a = 255) {
    const auto k = add(x0, y0, c, a);
    add(x1, y1, c, a);
    add(x2, y2, c, a);
    tri(k, k + 1, k + 2);
  }
  void quad(double x0, double y0, double x1, double y1, double x2, double y2, double x3, double y3, Rgb c,
            std::uint8_t a = 255) {
    const auto k = add(x0, y0, c, a);
    add(x1, y1, c, a);
    add(x2, y2, c, a);
    add(x3, y3, c, a);
    tri(k, k + 1, k + 2);
    tri(k, k + 2, k + 3);
  }
  void rect(double x0, double y0, double x1, double y1, Rgb c, std::uint8_t a = 255) {
    quad(x0, y0, x1, y0, x1, y1, x0, y1, c, a);
  }
  // A filled circle: a fan of n triangles around its centre.
  void disk(double cx, double cy, double r, int n, Rgb c) {
    const auto& u = unit_circle(n);
    const auto rim = static_cast<std::uint32_t>(v_.size());
    for (const auto& [cs, sn] : u) add(cx + r * cs, cy + r * sn, c, 255);
    const auto centre = add(cx, cy, c, 255);
    const auto un = static_cast<std::uint32_t>(n);
    for (std::uint32_t i = 0; i < un; ++i) tri(rim + i, rim + (i + 1) % un, centre);
  }
  // A disk filled with `fill` inside an outline band of colour `edge` between r_in and r_out: the fill fan
  // painted over a fan of the outline colour (2n triangles; a separate band would take 3n, and llvmpipe's
  // cost is per triangle, set up on one thread).
  void outlined_disk(double cx, double cy, double r_out, double r_in, int n, Rgb fill, Rgb edge) {
    disk(cx, cy, r_out, n, edge);
    disk(cx, cy, r_in, n, fill);
  }
  // A line of width w as a rectangle (GL's wide lines have implementation-defined limits), optionally with
  // round caps so that consecutive wall elements join without notches.
  void line(double ax, double ay, double bx, double by, double w, Rgb c, bool round_caps) {
    const double len = std::hypot(bx - ax, by - ay);
    if (len > 0) {
      const double nx = -(by - ay) / len * 0.5 * w, ny = (bx - ax) / len * 0.5 * w;
      quad(ax + nx, ay + ny, bx + nx, by + ny, bx - nx, by - ny, ax - nx, ay - ny, c);
    }
    if (round_caps) {
      disk(ax, ay, 0.5 * w, 12, c);
      disk(bx, by, 0.5 * w, 12, c);
    }
  }
  // An arrow from a to b: a shaft of width w and a triangular head of the given length.
  void arrow(double ax, double ay, double bx, double by, double w, double head, Rgb c) {
    const double len = std::hypot(bx - ax, by - ay);
    if (!(len > 0)) return;
    head = std::min(head, 0.35 * len);
    const double ux = (bx - ax) / len, uy = (by - ay) / len;
    const double hx = bx - ux * head, hy = by - uy * head;
    line(ax, ay, hx, hy, w, c, false);
    const double half = std::max(0.45 * head, 0.9 * w);
    triangle(bx, by, hx - uy * half, hy + ux * half, hx + uy * half, hy - ux * half, c);
  }

  void draw() const {
    if (i_.empty()) return;
    glShadeModel(GL_FLAT);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(2, GL_FLOAT, sizeof(Vertex), &v_[0].x);
    glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(Vertex), &v_[0].r);
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(i_.size()), GL_UNSIGNED_INT, i_.data());
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
  }

 private:
  std::uint32_t add(double x, double y, Rgb c, std::uint8_t a) {
    v_.push_back({static_cast<float>(x), static_cast<float>(y), c.r, c.g, c.b, a});
    return static_cast<std::uint32_t>(v_.size() - 1);
  }
  void tri(std::uint32_t a, std::uint32_t b, std::uint32_t c) { i_.insert(i_.end(), {a, b, c}); }
  // cos/sin of n angles around the circle, computed once per n.
  const std::vector<std::pair<double, double>>& unit_circle(int n) {
    auto it = circles_.find(n);
    if (it != circles_.end()) return it->second;
    std::vector<std::pair<double, double>> u(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
      u[static_cast<std::size_t>(i)] = {std::cos(2 * kPi * i / n), std::sin(2 * kPi * i / n)};
    }
    return circles_.emplace(n, std::move(u)).first->second;
  }

  std::vector<Vertex> v_;
  std::vector<std::uint32_t> i_;
  std::unordered_map<int, std::vector<std::pair<double, double>>> circles_;
};

// Averages S x S blocks of the RGBA supersampled buffer (bottom row first) into top-down RGB rows of a
// W x H image. S is a template parameter so that the inner loops unroll (3x faster than a run-time S).
template <int S>
void box_filter(const std::uint8_t* rgba, int W, int H, std::uint8_t* rgb) {
  const std::size_t stride = static_cast<std::size_t>(W) * S * 4;
  const int Hs = H * S;
  std::vector<std::uint32_t> acc(static_cast<std::size_t>(W) * 3);
  for (int j = 0; j < H; ++j) {
    std::fill(acc.begin(), acc.end(), 0u);
    for (int q = 0; q < S; ++q) {
      const std::uint8_t* src = rgba + static_cast<std::size_t>(Hs - 1 - (j * S + q)) * stride;
      for (int i = 0; i < W; ++i) {
        std::uint32_t* a = &acc[static_cast<std::size_t>(i) * 3];
        for (int p = 0; p < S; ++p, src += 4) a[0] += src[0], a[1] += src[1], a[2] += src[2];
      }
    }
    std::uint8_t* dst = rgb + static_cast<std::size_t>(j) * static_cast<std::size_t>(W) * 3;
    for (std::size_t i = 0; i < acc.size(); ++i) dst[i] = static_cast<std::uint8_t>((acc[i] + S * S / 2) / (S * S));
  }
}

// A line of text to put on the CPU image once the geometry is read back.
struct Label {
  std::string text;
  int x, y_top, size;
  Rgb colour;
};

}  // namespace

struct FrameRenderer::Impl {
  int width, height, ss;
  OSMesaContext context = nullptr;
  bool bound = false;  // buffer made current with context (at the current size)
  std::vector<std::uint8_t> buffer;  // RGBA, (width*ss) x (height*ss), bottom row first (GL's order)
  TextRenderer text;
  Mesh scene, overlay;

  Impl(int w, int h, int s) : width(w), height(h), ss(s) {}
  ~Impl() {
    if (context) OSMesaDestroyContext(context);
  }
  int ws() const { return width * ss; }
  int hs() const { return height * ss; }
  bool make_current() {
    // Bound once, and again only if another context took this thread over in between: binding makes Mesa
    // allocate framebuffer bookkeeping that it never frees (see the LeakSanitizer note above).
    const std::size_t bytes = static_cast<std::size_t>(ws()) * static_cast<std::size_t>(hs()) * 4;
    if (bound && OSMesaGetCurrentContext() == context && buffer.size() == bytes) return true;
    bound = false;
    buffer.resize(bytes);
    if (!OSMesaMakeCurrent(context, buffer.data(), GL_UNSIGNED_BYTE, ws(), hs())) return false;
    OSMesaPixelStore(OSMESA_Y_UP, 1);  // row 0 of the buffer is the bottom, as glReadPixels would give
    bound = true;
    return true;
  }
};

FrameRenderer::FrameRenderer(int width, int height, int supersample) {
  if (width <= 0 || height <= 0) {
    throw std::invalid_argument("frame size " + std::to_string(width) + "x" + std::to_string(height));
  }
  impl_ = std::make_unique<Impl>(width, height, std::clamp(supersample, 1, 4));
  // RGBA, no depth, stencil or accumulation buffer: frames are 2D, painted in order.
  impl_->context = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, nullptr);
  if (!impl_->context) throw std::runtime_error("OSMesa: cannot create an off-screen OpenGL context");
  // Lower the supersampling until the enlarged buffer fits OSMesa's limits.
  while (true) {
    GLint dims[2] = {0, 0};
    if (impl_->make_current()) {
      glGetIntegerv(GL_MAX_VIEWPORT_DIMS, dims);
      if (impl_->ws() <= dims[0] && impl_->hs() <= dims[1]) break;
    }
    if (impl_->ss == 1) {
      throw std::runtime_error("OSMesa: cannot render a " + std::to_string(width) + "x" + std::to_string(height) +
                               " frame (limit " + std::to_string(dims[0]) + "x" + std::to_string(dims[1]) + ")");
    }
    --impl_->ss;
  }
}

FrameRenderer::~FrameRenderer() = default;

int FrameRenderer::width() const { return impl_->width; }
int FrameRenderer::height() const { return impl_->height; }
int FrameRenderer::supersample() const { return impl_->ss; }

std::vector<std::uint8_t> FrameRenderer::render(const FrameSnapshot& snap, const View& view,
                                                const RenderStyle& style) {
  Impl& m = *impl_;
  if (view.width_px != m.width || view.height_px != m.height) {
    throw std::invalid_argument("view of " + std::to_string(view.width_px) + "x" + std::to_string(view.height_px) +
                                " px given to a " + std::to_string(m.width) + "x" + std::to_string(m.height) +
                                " renderer");
  }
  if (!(view.width_m > 0)) throw std::invalid_argument("view width must be > 0 m");
  if (!m.make_current()) throw std::runtime_error("OSMesa: cannot make the context current");

  const int W = m.width, H = m.height, s = m.ss;
  const double Ws = m.ws(), Hs = m.hs();
  // Everything is built in supersampled GL pixels: (col, row from top) in final pixels -> GL (x, y up).
  auto gl = [&](double col, double row) { return std::pair<double, double>{col * s, (H - row) * s}; };
  auto world = [&](double x, double y) {
    const PixelPoint p = to_pixel(view, x, y);
    return gl(p.col, p.row);
  };
  const double k = pixels_per_metre(view) * s;  // GL pixels per metre

  glViewport(0, 0, m.ws(), m.hs());
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, Ws, 0, Hs, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);  // the scene is opaque (and llvmpipe is a little faster without blending)
  glClearColor(1, 1, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);

  // Sizes of marks in final pixels, growing a little with the frame so that big frames do not look faint.
  const double unit = std::max(1.0, H / 480.0);
  const int font = std::clamp(static_cast<int>(std::lround(H / 30.0)), 9, 36);
  const int pad = std::max(3, font / 2);

  // --- the scene ---
  Mesh& mesh = m.scene;
  mesh.clear();
  double top_speed = 0;
  for (const auto& d : snap.disks) top_speed = std::max(top_speed, std::hypot(d.vx, d.vy));
  double smin = style.speed_min, smax = style.speed_max;
  if (!(smax > smin)) smin = 0, smax = std::max(top_speed, 1e-9);

  auto visible = [&](double gx, double gy, double r) {
    return gx + r >= 0 && gx - r <= Ws && gy + r >= 0 && gy - r <= Hs;
  };
  for (const auto& d : snap.disks) {
    const auto [gx, gy] = world(d.x, d.y);
    const double r = d.r * k;
    if (!visible(gx, gy, r) || !(r > 0)) continue;
    const Rgb fill = style.colour == RenderStyle::Colour::speed
                         ? viridis((std::hypot(d.vx, d.vy) - smin) / (smax - smin))
                         : class_colour(d.radius_class);
    // Outline: 1 final pixel, thinner on disks too small to carry it.
    const double w = std::min(1.0 * s * unit, 0.2 * r);
    const int n = std::clamp(static_cast<int>(std::ceil(2 * kPi * r / 3.0)), 24, 256);
    mesh.outlined_disk(gx, gy, r, r - w, n, fill, outline_of(fill));
  }
  for (const auto& g : snap.segments) {
    const auto [ax, ay] = world(g.ax, g.ay);
    const auto [bx, by] = world(g.bx, g.by);
    mesh.line(ax, ay, bx, by, 3.0 * s * unit, kWallColour, true);
  }

  // Arrow scales: an explicit m per unit, or one making the frame's largest value 6 % of the view width
  // through a round reference value (so that the auto scale only changes in steps between frames).
  struct Scale {
    double metres_per_unit, reference;
  };
  auto choose_scale = [&](double fixed, double largest) {
    if (fixed > 0) return Scale{fixed, round_down_nice(0.08 * view.width_m / fixed)};
    const double ref = round_down_nice(largest > 0 ? largest : 1.0);
    return Scale{0.06 * view.width_m / ref, ref};
  };
  const double head = 7.0 * s * unit, shaft = 1.3 * s * unit;
  Scale vscale{0, 0}, fscale{0, 0};
  if (style.velocity_vectors) {
    vscale = choose_scale(style.vector_scale, top_speed);
    for (const auto& d : snap.disks) {
      const auto [ax, ay] = world(d.x, d.y);
      const auto [bx, by] = world(d.x + d.vx * vscale.metres_per_unit, d.y + d.vy * vscale.metres_per_unit);
      if (std::hypot(bx - ax, by - ay) < 1.5 * s || !visible(ax, ay, std::hypot(bx - ax, by - ay))) continue;
      mesh.arrow(ax, ay, bx, by, shaft, head, kVelocityColour);
    }
  }
  if (style.force_vectors) {
    double top_force = 0;
    for (const auto& g : snap.segments) top_force = std::max(top_force, std::hypot(g.fx, g.fy));
    fscale = choose_scale(style.force_scale, top_force);
    for (const auto& g : snap.segments) {
      const double mx = 0.5 * (g.ax + g.bx), my = 0.5 * (g.ay + g.by);
      const auto [ax, ay] = world(mx, my);
      const auto [bx, by] = world(mx + g.fx * fscale.metres_per_unit, my + g.fy * fscale.metres_per_unit);
      if (std::hypot(bx - ax, by - ay) < 1.5 * s) continue;
      mesh.arrow(ax, ay, bx, by, 1.5 * s * unit, head, kForceColour);
    }
  }
  mesh.draw();

  // --- overlays (final-pixel layout; text is only measured here, drawn after the readback) ---
  Mesh& ov = m.overlay;
  ov.clear();
  std::vector<Label> labels;
  TextRenderer& text = m.text;
  auto rect_px = [&](double c0, double r0, double c1, double r1, Rgb c, std::uint8_t a = 255) {
    const auto [x0, y0] = gl(c0, r0);
    const auto [x1, y1] = gl(c1, r1);
    ov.rect(x0, y0, x1, y1, c, a);
  };
  auto box_px = [&](double c0, double r0, double c1, double r1) {  // legend background and border
    rect_px(c0, r0, c1, r1, kBackground, 225);
    const Rgb edge{150, 150, 150};
    rect_px(c0, r0, c1, r0 + 1, edge), rect_px(c0, r1 - 1, c1, r1, edge);
    rect_px(c0, r0, c0 + 1, r1, edge), rect_px(c1 - 1, r0, c1, r1, edge);
  };

  // A translucent white backing keeps the labels readable where they cross the disks (close-ups).
  auto backing = [&](double c0, double r0, double c1, double r1) {
    const double m = 0.25 * pad;
    rect_px(c0 - m, r0 - m, c1 + m, r1 + m, kBackground, 170);
  };
  auto text_label = [&](const std::string& t, int x, int y_top, int size) {
    const auto e = text.measure(t, size);
    backing(x, y_top, x + e.width, y_top + e.ascent + e.descent);
    labels.push_back({t, x, y_top, size, kInkColour});
  };
  if (style.show_time) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "TIME = %.*f (s)", std::clamp(style.time_decimals, 0, 6), snap.time);
    text_label(buf, pad, pad, font);
  }
  if (!style.title.empty()) text_label(style.title, (W - text.measure(style.title, font).width) / 2, pad, font);

  if (style.legend) {
    const int small = std::max(8, font * 4 / 5);
    const int row_h = static_cast<int>(std::lround(small * 1.4));
    if (style.colour == RenderStyle::Colour::radius_class && !style.class_labels.empty()) {
      const double swatch = 0.4 * small;
      int label_w = 0;
      for (const auto& l : style.class_labels) label_w = std::max(label_w, text.measure(l, small).width);
      const int rows = static_cast<int>(style.class_labels.size());
      const int bw = static_cast<int>(pad + 2 * swatch + pad * 0.7 + label_w + pad);
      const int bx1 = W - pad, bx0 = bx1 - bw, by0 = pad, by1 = by0 + pad / 2 * 2 + rows * row_h;
      box_px(bx0, by0, bx1, by1);
      for (int i = 0; i < rows; ++i) {
        const double row = by0 + pad / 2 + (i + 0.5) * row_h;
        const auto [sx, sy] = gl(bx0 + pad + swatch, row);
        const Rgb fill = class_colour(i);
        const double r = swatch * s;
        ov.outlined_disk(sx, sy, r, r - s * unit, 32, fill, outline_of(fill));
        const auto e = text.measure(style.class_labels[static_cast<std::size_t>(i)], small);
        labels.push_back({style.class_labels[static_cast<std::size_t>(i)],
                          static_cast<int>(bx0 + pad + 2 * swatch + pad * 0.7),
                          static_cast<int>(std::lround(row - 0.5 * (e.ascent + e.descent))), small, kInkColour});
      }
    } else if (style.colour == RenderStyle::Colour::speed) {
      const std::string caption = "speed (m/s)", lo = number(smin), hi = number(smax);
      const auto ce = text.measure(caption, small);
      const int bar_w = std::max(ce.width, small * 8), bar_h = std::max(6, small * 2 / 3);
      const int text_h = ce.ascent + ce.descent;
      const int bw = pad + bar_w + pad;
      const int bx1 = W - pad, bx0 = bx1 - bw, by0 = pad;
      const int bar_top = by0 + pad / 2 + text_h + 2;
      const int by1 = bar_top + bar_h + 2 + text_h + pad / 2;
      box_px(bx0, by0, bx1, by1);
      labels.push_back({caption, bx0 + pad + (bar_w - ce.width) / 2, by0 + pad / 2, small, kInkColour});
      constexpr int kSteps = 64;
      for (int i = 0; i < kSteps; ++i) {
        rect_px(bx0 + pad + bar_w * i / static_cast<double>(kSteps), bar_top,
                bx0 + pad + bar_w * (i + 1) / static_cast<double>(kSteps), bar_top + bar_h,
                viridis((i + 0.5) / kSteps));
      }
      labels.push_back({lo, bx0 + pad, bar_top + bar_h + 2, small, kInkColour});
      labels.push_back({hi, bx0 + pad + bar_w - text.measure(hi, small).width, bar_top + bar_h + 2, small,
                        kInkColour});
    }
  }

  if (style.scale_bar) {
    const double ppm = pixels_per_metre(view);
    const double len_m = round_down_nice(0.2 * view.width_m);
    const double len = len_m * ppm;
    const double thick = std::max(2.0, font / 8.0), tick = 0.45 * font;
    const double x0 = pad, x1 = pad + len, yb = H - pad - 0.2 * font;
    const std::string l = number(len_m) + " m";
    const auto e = text.measure(l, font);
    const int lx = std::max(pad, static_cast<int>(std::lround(x0 + 0.5 * len - 0.5 * e.width)));
    const int ly = static_cast<int>(std::lround(yb - tick - 2 - (e.ascent + e.descent)));
    backing(x0, ly, std::max(x1, static_cast<double>(lx + e.width)), yb);
    rect_px(x0, yb - thick, x1, yb, kInkColour);
    rect_px(x0, yb - tick, x0 + thick, yb, kInkColour);
    rect_px(x1 - thick, yb - tick, x1, yb, kInkColour);
    labels.push_back({l, lx, ly, font, kInkColour});
  }

  // Scale arrows, bottom right: the reference value's arrow with its value to the left.
  double arrow_row = H - pad - 0.6 * font;
  auto scale_arrow = [&](const Scale& sc, const std::string& label, Rgb colour, double width) {
    const double len = sc.reference * sc.metres_per_unit * pixels_per_metre(view);
    const double x1 = W - pad, x0 = x1 - len;
    const auto e = text.measure(label, font);
    const int lx = static_cast<int>(std::lround(x0 - 0.4 * font - e.width));
    const int ly = static_cast<int>(std::lround(arrow_row - 0.5 * (e.ascent + e.descent)));
    backing(lx, ly, x1, ly + e.ascent + e.descent);
    const auto [ax, ay] = gl(x0, arrow_row);
    const auto [bx, by] = gl(x1, arrow_row);
    ov.arrow(ax, ay, bx, by, width, head, colour);
    labels.push_back({label, lx, ly, font, kInkColour});
    arrow_row -= 1.5 * font;
  };
  if (style.velocity_vectors) scale_arrow(vscale, number(vscale.reference) + " m/s", kVelocityColour, shaft);
  if (style.force_vectors) scale_arrow(fscale, force_label(fscale.reference), kForceColour, 1.5 * s * unit);
  glEnable(GL_BLEND);  // the legend's and labels' translucent backings
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  ov.draw();
  glFinish();

  // --- read back: box-filter s x s blocks, flipping GL's bottom-up rows to top-down ---
  std::vector<std::uint8_t> out(static_cast<std::size_t>(W) * static_cast<std::size_t>(H) * 3);
  switch (s) {
    case 1: box_filter<1>(m.buffer.data(), W, H, out.data()); break;
    case 2: box_filter<2>(m.buffer.data(), W, H, out.data()); break;
    case 3: box_filter<3>(m.buffer.data(), W, H, out.data()); break;
    default: box_filter<4>(m.buffer.data(), W, H, out.data()); break;
  }

  for (const auto& l : labels) text.draw(out.data(), W, H, l.text, l.x, l.y_top, l.size, l.colour);
  return out;
}

}  // namespace debrisbox
