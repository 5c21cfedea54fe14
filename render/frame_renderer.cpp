#include "render/frame_renderer.h"

#define GL_GLEXT_PROTOTYPES 1  // OSMesa exports the whole GL API: no loader needed
#include <GL/osmesa.h>
#include <GL/glext.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/format.h"
#include "render/mesh.h"
#include "render/palette.h"
#include "render/text.h"

#if defined(__SANITIZE_ADDRESS__)
// LeakSanitizer (the -DDEBRISBOX_SANITIZE=ON build): Mesa's OSMesa never frees a few hundred bytes of
// framebuffer bookkeeping per context (its own leak, nothing this code can release), which would otherwise
// fail every process that renders a frame. This hook is LSan's way for a program to ship its suppressions;
// it lives in the renderer so that every executable that draws frames gets it.
extern "C" const char* __lsan_default_suppressions() { return "leak:libOSMesa.so\n"; }
#endif

namespace debrisbox {

void draw_on_calling_thread() { ::setenv("LP_NUM_THREADS", "0", 0); }

double round_down_nice(double x) {
  if (!(x > 0) || !std::isfinite(x)) return 1.0;
  const double p = std::pow(10.0, std::floor(std::log10(x)));
  // Guard against log10 rounding (e.g. x = 1000 giving p = 100 and a ratio of 10).
  const double m = x / p * (1 + 1e-12);
  return (m >= 10 ? 10 : m >= 5 ? 5 : m >= 2 ? 2 : 1) * p;
}

namespace {

// --- labels ---

// The value of a scale bar, a scale arrow or the ends of the speed bar: "10", "0.5", "12.3". These are round
// values (round_down_nice) or the user's speed range, so about 3 significant digits with the trailing zeros
// dropped read as a person would write them; an exponent only outside 0.001 to 10^6.
std::string scale_label(double v) {
  const double a = std::fabs(v);
  if (a != 0 && (a < 1e-3 || a >= 1e6)) return format_double(v, "%.3g");
  const char* fixed = a >= 100 || a == std::floor(a) ? "%.0f" : a >= 10 ? "%.1f" : a >= 1 ? "%.2f" : "%.3f";
  std::string s = format_double(v, fixed);
  if (s.find('.') != std::string::npos) {  // "0.500" -> "0.5"
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  return s;
}

// The force scale arrow's value per metre of wall, with an SI prefix: "1 MN/m", "200 kN/m", "50 N/m".
std::string force_label(double f) {
  if (f >= 1e9) return scale_label(f / 1e9) + " GN/m";
  if (f >= 1e6) return scale_label(f / 1e6) + " MN/m";
  if (f >= 1e3) return scale_label(f / 1e3) + " kN/m";
  return scale_label(f) + " N/m";
}

// "TIME = 7.0 (s)", as the paper's figures label their snapshots.
std::string time_label(double t, int decimals) {
  const std::string format = "%." + std::to_string(std::clamp(decimals, 0, 6)) + "f";
  return "TIME = " + format_double(t, format.c_str()) + " (s)";
}

// --- OpenGL: the shaders that cover disks, drawing a Mesh, reading the image back ---

// GLSL 1.20 (any OSMesa context has it): the fixed-function vertex path, and the coverage of Mesh's disks and
// capsules (mesh.h).
constexpr const char* kVertexShader = R"(#version 120
void main() {
  gl_Position = ftransform();
  gl_FrontColor = gl_Color;
  gl_FrontSecondaryColor = gl_SecondaryColor;
  gl_TexCoord[0] = gl_MultiTexCoord0;
  gl_TexCoord[1] = gl_MultiTexCoord1;
}
)";
constexpr const char* kFragmentShader = R"(#version 120
uniform float ramp;  // GL pixels per final pixel: the width of the soft rim
void main() {
  vec4 t = gl_TexCoord[0];  // xy: offset from the disk centre; z, w: outer and inner radius
  float len = gl_TexCoord[1].x;  // a capsule's segment along x from the origin (0 for a disk)
  float d = length(vec2(t.x - clamp(t.x, 0.0, len), t.y));
  float cover = clamp((t.z - d) / ramp + 0.5, 0.0, 1.0);
  float fill = clamp((t.w - d) / ramp + 0.5, 0.0, 1.0);
  gl_FragColor = vec4(mix(gl_SecondaryColor.rgb, gl_Color.rgb, fill), gl_Color.a * cover);
}
)";

GLuint compile(GLenum type, const char* source) {
  const GLuint id = glCreateShader(type);
  glShaderSource(id, 1, &source, nullptr);
  glCompileShader(id);
  GLint ok = 0;
  glGetShaderiv(id, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[1024] = {};
    glGetShaderInfoLog(id, sizeof log, nullptr, log);
    glDeleteShader(id);
    throw std::runtime_error(std::string("OSMesa: the renderer's shader does not compile: ") + log);
  }
  return id;
}

// The program drawing every Mesh, made current.
GLuint make_program() {
  const GLuint vs = compile(GL_VERTEX_SHADER, kVertexShader), fs = compile(GL_FRAGMENT_SHADER, kFragmentShader);
  const GLuint program = glCreateProgram();
  glAttachShader(program, vs);
  glAttachShader(program, fs);
  glLinkProgram(program);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) throw std::runtime_error("OSMesa: the renderer's shaders do not link");
  return program;
}

// Sends the whole mesh with one glDrawElements: its vertex layout is the one the shaders read (mesh.h).
void draw_mesh(const Mesh& mesh) {
  const std::vector<Mesh::Vertex>& v = mesh.vertices();
  const std::vector<std::uint32_t>& i = mesh.indices();
  if (i.empty()) return;
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_TEXTURE_COORD_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glEnableClientState(GL_SECONDARY_COLOR_ARRAY);
  glVertexPointer(2, GL_FLOAT, sizeof(Mesh::Vertex), &v[0].x);
  glTexCoordPointer(4, GL_FLOAT, sizeof(Mesh::Vertex), &v[0].dx);
  glClientActiveTexture(GL_TEXTURE1);
  glEnableClientState(GL_TEXTURE_COORD_ARRAY);
  glTexCoordPointer(1, GL_FLOAT, sizeof(Mesh::Vertex), &v[0].length);
  glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(Mesh::Vertex), &v[0].r);
  glSecondaryColorPointer(3, GL_UNSIGNED_BYTE, sizeof(Mesh::Vertex), &v[0].er);
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(i.size()), GL_UNSIGNED_INT, i.data());
  glDisableClientState(GL_SECONDARY_COLOR_ARRAY);
  glDisableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_TEXTURE_COORD_ARRAY);
  glClientActiveTexture(GL_TEXTURE0);
  glDisableClientState(GL_TEXTURE_COORD_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
}

// Averages S x S blocks of the RGBA supersampled buffer (bottom row first) into top-down RGB rows of a
// W x H image. S is a template parameter so that the inner loops unroll (3x faster than a run-time S).
template <int S>
void box_filter(const std::uint8_t* rgba, int W, int H, std::uint8_t* rgb) {
  if constexpr (S == 1) {  // no averaging: a copy that drops alpha and flips the rows
    const std::size_t w = static_cast<std::size_t>(W);
    for (int j = 0; j < H; ++j) {
      const std::uint8_t* src = rgba + static_cast<std::size_t>(H - 1 - j) * w * 4;
      std::uint8_t* dst = rgb + static_cast<std::size_t>(j) * w * 3;
      for (std::size_t i = 0; i < w; ++i) {
        dst[3 * i] = src[4 * i], dst[3 * i + 1] = src[4 * i + 1], dst[3 * i + 2] = src[4 * i + 2];
      }
    }
    return;
  }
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

// --- the frame's geometry ---

using Point = Mesh::Point;

// Where things go in one frame. Meshes are built in supersampled GL pixels (origin bottom left, y up), from
// world metres (the scene) or from final pixels, column and row from the top left (the overlays, laid out
// on whole pixels). Marks are sized in final pixels, growing a little with the frame so that big frames do
// not look faint.
struct Canvas {
  Canvas(const View& v, int width, int height, int supersample)
      : view(v), W(width), H(height), s(supersample), Ws(width * supersample), Hs(height * supersample),
        k(pixels_per_metre(v) * supersample), unit(std::max(1.0, height / 480.0)),
        font(std::clamp(static_cast<int>(std::lround(height / 30.0)), 9, 36)), pad(std::max(3, font / 2)),
        head(7.0 * s * unit), shaft(1.3 * s * unit), force_shaft(1.5 * s * unit) {}

  Point gl(double col, double row) const { return {col * s, (H - row) * s}; }
  Point world(double x, double y) const {
    const PixelPoint p = to_pixel(view, x, y);
    return gl(p.col, p.row);
  }
  // Whether a circle of radius r around GL point (gx, gy) reaches into the frame.
  bool visible(double gx, double gy, double r) const {
    return gx + r >= 0 && gx - r <= Ws && gy + r >= 0 && gy - r <= Hs;
  }

  const View& view;
  int W, H, s;    // final size in pixels, supersampling
  double Ws, Hs;  // GL size
  double k;       // GL pixels per metre
  double unit;    // marks' scale: 1 up to 480 rows, then in proportion to the height
  int font, pad;  // text size and margins, final pixels
  double head, shaft, force_shaft;  // arrows' head length and shaft widths, GL pixels
};

// --- the scene: disks, walls, vectors ---

// The speed colouring's range, from the style or from the frame's top speed.
struct SpeedRange {
  double top, min, max;
};

SpeedRange speed_range(const FrameSnapshot& snap, const RenderStyle& style) {
  double top = 0;
  for (const auto& d : snap.disks) top = std::max(top, std::hypot(d.vx, d.vy));
  double smin = style.speed_min, smax = style.speed_max;
  if (!(smax > smin)) smin = 0, smax = std::max(top, 1e-9);
  return {top, smin, smax};
}

// An arrow scale: metres of arrow per unit (m/s or N/m), and the round value its scale arrow shows.
struct Scale {
  double metres_per_unit, reference;
};
struct ArrowScales {
  Scale velocity{0, 0}, force{0, 0};
};

// An explicit m per unit, or one making the frame's largest value 6 % of the view width through a round
// reference value, so that the auto scale only changes in steps between frames.
Scale choose_scale(double fixed, double largest, double view_width_m) {
  if (fixed > 0) return Scale{fixed, round_down_nice(0.08 * view_width_m / fixed)};
  const double ref = round_down_nice(largest > 0 ? largest : 1.0);
  return Scale{0.06 * view_width_m / ref, ref};
}

ArrowScales arrow_scales(const FrameSnapshot& snap, const RenderStyle& style, double top_speed, double width_m) {
  ArrowScales scales;
  if (style.velocity_vectors) scales.velocity = choose_scale(style.vector_scale, top_speed, width_m);
  if (style.force_vectors) {
    double top_force = 0;
    for (const auto& g : snap.segments) top_force = std::max(top_force, std::hypot(g.fx, g.fy));
    scales.force = choose_scale(style.force_scale, top_force, width_m);
  }
  return scales;
}

void add_disks(Mesh& mesh, const Canvas& c, const FrameSnapshot& snap, const RenderStyle& style,
               const SpeedRange& speeds) {
  for (const auto& d : snap.disks) {
    const auto [gx, gy] = c.world(d.x, d.y);
    const double r = d.r * c.k;
    if (!c.visible(gx, gy, r) || !(r > 0)) continue;
    const Rgb fill = style.colour == RenderStyle::Colour::speed
                         ? viridis((std::hypot(d.vx, d.vy) - speeds.min) / (speeds.max - speeds.min))
                         : class_colour(d.radius_class);
    // 1 final pixel, thinner on disks too small to carry it.
    const double outline = std::min(1.0 * c.s * c.unit, 0.2 * r);
    mesh.outlined_disk(gx, gy, r, r - outline, fill, outline_of(fill));
  }
}

// Consecutive elements that share an end point are one polyline, so that their joints are mitred. Elements
// wholly outside the frame end a chain and are left out (a front close-up shows a tenth of a long bed).
void add_walls(Mesh& mesh, const Canvas& c, const FrameSnapshot& snap) {
  std::vector<Point> chain;
  const double wall_w = 3.0 * c.s * c.unit;
  const double margin = wall_w + 2 * c.s;
  auto flush = [&] {
    const bool closed = chain.size() > 3 && std::hypot(chain.front().x - chain.back().x,
                                                       chain.front().y - chain.back().y) < 1e-3;
    if (closed) chain.pop_back();
    mesh.polyline(chain, wall_w, kWallColour, closed);
    chain.clear();
  };
  for (const auto& g : snap.segments) {
    const auto [ax, ay] = c.world(g.ax, g.ay);
    const auto [bx, by] = c.world(g.bx, g.by);
    if (std::max(ax, bx) < -margin || std::min(ax, bx) > c.Ws + margin || std::max(ay, by) < -margin ||
        std::min(ay, by) > c.Hs + margin) {
      flush();
      continue;
    }
    if (!chain.empty() && std::hypot(chain.back().x - ax, chain.back().y - ay) > 1e-3) flush();
    if (chain.empty()) chain.push_back({ax, ay});
    chain.push_back({bx, by});
  }
  flush();
}

// From each disk centre; arrows shorter than 1.5 final pixels would be a dot.
void add_velocity_arrows(Mesh& mesh, const Canvas& c, const FrameSnapshot& snap, const Scale& scale) {
  for (const auto& d : snap.disks) {
    const auto [ax, ay] = c.world(d.x, d.y);
    const auto [bx, by] = c.world(d.x + d.vx * scale.metres_per_unit, d.y + d.vy * scale.metres_per_unit);
    if (std::hypot(bx - ax, by - ay) < 1.5 * c.s || !c.visible(ax, ay, std::hypot(bx - ax, by - ay))) continue;
    mesh.arrow(ax, ay, bx, by, c.shaft, c.head, kVelocityColour);
  }
}

// From each wall element's midpoint.
void add_force_arrows(Mesh& mesh, const Canvas& c, const FrameSnapshot& snap, const Scale& scale) {
  for (const auto& g : snap.segments) {
    const double mx = 0.5 * (g.ax + g.bx), my = 0.5 * (g.ay + g.by);
    const auto [ax, ay] = c.world(mx, my);
    const auto [bx, by] = c.world(mx + g.fx * scale.metres_per_unit, my + g.fy * scale.metres_per_unit);
    if (std::hypot(bx - ax, by - ay) < 1.5 * c.s) continue;
    mesh.arrow(ax, ay, bx, by, c.force_shaft, c.head, kForceColour);
  }
}

void build_scene(Mesh& mesh, const Canvas& c, const FrameSnapshot& snap, const RenderStyle& style,
                 const SpeedRange& speeds, const ArrowScales& scales) {
  mesh.clear(0.5 * c.s);
  add_disks(mesh, c, snap, style, speeds);
  add_walls(mesh, c, snap);
  if (style.velocity_vectors) add_velocity_arrows(mesh, c, snap, scales.velocity);
  if (style.force_vectors) add_force_arrows(mesh, c, snap, scales.force);
}

// --- the overlays: time, title, legend, scale bar, scale arrows ---

// A line of text to put on the CPU image once the geometry is read back.
struct Label {
  std::string text;
  int x, y_top, size;
  Rgb colour;
};

// What is drawn over the scene, laid out in final pixels. Boxes and marks go into a Mesh; text is only
// measured here and drawn after the read-back, so that it stays crisp whatever the supersampling.
class Overlay {
 public:
  Overlay(Mesh& mesh, TextRenderer& text, const Canvas& canvas)
      : mesh_(mesh), text_(text), c_(canvas), arrow_row_(canvas.H - canvas.pad - 0.6 * canvas.font) {
    mesh_.clear(0.5 * c_.s);
  }

  void time(double t, int decimals) { text_label(time_label(t, decimals), c_.pad, c_.pad, c_.font); }
  void title(const std::string& t) { text_label(t, (c_.W - text_.measure(t, c_.font).width) / 2, c_.pad, c_.font); }
  void class_legend(const std::vector<std::string>& names);
  void speed_legend(const SpeedRange& speeds);
  void scale_bar();
  // Bottom right, stacked upwards: the reference value's arrow with its value to the left.
  void scale_arrow(const Scale& scale, const std::string& label, Rgb colour, double width);

  const std::vector<Label>& labels() const { return labels_; }

 private:
  int legend_font() const { return std::max(8, c_.font * 4 / 5); }
  void rect_px(double c0, double r0, double c1, double r1, Rgb c, std::uint8_t a = 255) {
    const auto [x0, y0] = c_.gl(c0, r0);
    const auto [x1, y1] = c_.gl(c1, r1);
    mesh_.rect(x0, y0, x1, y1, c, a);
  }
  void legend_box(double c0, double r0, double c1, double r1) {
    rect_px(c0, r0, c1, r1, kBackground, 225);
    const Rgb edge{150, 150, 150};
    rect_px(c0, r0, c1, r0 + 1, edge), rect_px(c0, r1 - 1, c1, r1, edge);
    rect_px(c0, r0, c0 + 1, r1, edge), rect_px(c1 - 1, r0, c1, r1, edge);
  }
  // A translucent white backing keeps the labels readable where they cross the disks (close-ups).
  void backing(double c0, double r0, double c1, double r1) {
    const double m = 0.25 * c_.pad;
    rect_px(c0 - m, r0 - m, c1 + m, r1 + m, kBackground, 170);
  }
  void text_label(const std::string& t, int x, int y_top, int size) {
    const auto e = text_.measure(t, size);
    backing(x, y_top, x + e.width, y_top + e.ascent + e.descent);
    labels_.push_back({t, x, y_top, size, kInkColour});
  }

  Mesh& mesh_;
  TextRenderer& text_;
  const Canvas& c_;
  std::vector<Label> labels_;
  double arrow_row_;  // the next scale arrow's row
};

// Top right: a swatch and a label per radius class.
void Overlay::class_legend(const std::vector<std::string>& names) {
  const int small = legend_font(), pad = c_.pad, s = c_.s;
  const int row_h = static_cast<int>(std::lround(small * 1.4));
  const double swatch = 0.4 * small;
  int label_w = 0;
  for (const auto& l : names) label_w = std::max(label_w, text_.measure(l, small).width);
  const int rows = static_cast<int>(names.size());
  const int bw = static_cast<int>(pad + 2 * swatch + pad * 0.7 + label_w + pad);
  const int bx1 = c_.W - pad, bx0 = bx1 - bw, by0 = pad, by1 = by0 + pad / 2 * 2 + rows * row_h;
  legend_box(bx0, by0, bx1, by1);
  for (int i = 0; i < rows; ++i) {
    const double row = by0 + pad / 2 + (i + 0.5) * row_h;
    const auto [sx, sy] = c_.gl(bx0 + pad + swatch, row);
    const Rgb fill = class_colour(i);
    const double r = swatch * s;
    mesh_.outlined_disk(sx, sy, r, r - s * c_.unit, fill, outline_of(fill));
    const std::string& name = names[static_cast<std::size_t>(i)];
    const auto e = text_.measure(name, small);
    labels_.push_back({name, static_cast<int>(bx0 + pad + 2 * swatch + pad * 0.7),
                       static_cast<int>(std::lround(row - 0.5 * (e.ascent + e.descent))), small, kInkColour});
  }
}

// Top right: the viridis bar under its caption, the range's ends below it.
void Overlay::speed_legend(const SpeedRange& speeds) {
  const int small = legend_font(), pad = c_.pad;
  const std::string caption = "speed (m/s)", lo = scale_label(speeds.min), hi = scale_label(speeds.max);
  const auto ce = text_.measure(caption, small);
  const int bar_w = std::max(ce.width, small * 8), bar_h = std::max(6, small * 2 / 3);
  const int text_h = ce.ascent + ce.descent;
  const int bw = pad + bar_w + pad;
  const int bx1 = c_.W - pad, bx0 = bx1 - bw, by0 = pad;
  const int bar_top = by0 + pad / 2 + text_h + 2;
  const int by1 = bar_top + bar_h + 2 + text_h + pad / 2;
  legend_box(bx0, by0, bx1, by1);
  labels_.push_back({caption, bx0 + pad + (bar_w - ce.width) / 2, by0 + pad / 2, small, kInkColour});
  constexpr int kSteps = 64;
  for (int i = 0; i < kSteps; ++i) {
    rect_px(bx0 + pad + bar_w * i / static_cast<double>(kSteps), bar_top,
            bx0 + pad + bar_w * (i + 1) / static_cast<double>(kSteps), bar_top + bar_h, viridis((i + 0.5) / kSteps));
  }
  labels_.push_back({lo, bx0 + pad, bar_top + bar_h + 2, small, kInkColour});
  labels_.push_back({hi, bx0 + pad + bar_w - text_.measure(hi, small).width, bar_top + bar_h + 2, small, kInkColour});
}

// Bottom left: a round length near a fifth of the view width, with end ticks and its value above.
void Overlay::scale_bar() {
  const int pad = c_.pad, font = c_.font;
  const double len_m = round_down_nice(0.2 * c_.view.width_m);
  const double len = len_m * pixels_per_metre(c_.view);
  const double thick = std::max(2.0, font / 8.0), tick = 0.45 * font;
  const double x0 = pad, x1 = pad + len, yb = c_.H - pad - 0.2 * font;
  const std::string l = scale_label(len_m) + " m";
  const auto e = text_.measure(l, font);
  const int lx = std::max(pad, static_cast<int>(std::lround(x0 + 0.5 * len - 0.5 * e.width)));
  const int ly = static_cast<int>(std::lround(yb - tick - 2 - (e.ascent + e.descent)));
  backing(x0, ly, std::max(x1, static_cast<double>(lx + e.width)), yb);
  rect_px(x0, yb - thick, x1, yb, kInkColour);
  rect_px(x0, yb - tick, x0 + thick, yb, kInkColour);
  rect_px(x1 - thick, yb - tick, x1, yb, kInkColour);
  labels_.push_back({l, lx, ly, font, kInkColour});
}

void Overlay::scale_arrow(const Scale& scale, const std::string& label, Rgb colour, double width) {
  const int font = c_.font;
  const double len = scale.reference * scale.metres_per_unit * pixels_per_metre(c_.view);
  const double x1 = c_.W - c_.pad, x0 = x1 - len;
  const auto e = text_.measure(label, font);
  const int lx = static_cast<int>(std::lround(x0 - 0.4 * font - e.width));
  const int ly = static_cast<int>(std::lround(arrow_row_ - 0.5 * (e.ascent + e.descent)));
  backing(lx, ly, x1, ly + e.ascent + e.descent);
  const auto [ax, ay] = c_.gl(x0, arrow_row_);
  const auto [bx, by] = c_.gl(x1, arrow_row_);
  mesh_.arrow(ax, ay, bx, by, width, c_.head, colour);
  labels_.push_back({label, lx, ly, font, kInkColour});
  arrow_row_ -= 1.5 * font;
}

// In this order: later boxes and labels are painted over earlier ones.
void add_overlays(Overlay& overlay, const Canvas& c, const FrameSnapshot& snap, const RenderStyle& style,
                  const SpeedRange& speeds, const ArrowScales& scales) {
  if (style.show_time) overlay.time(snap.time, style.time_decimals);
  if (!style.title.empty()) overlay.title(style.title);
  if (style.legend && style.colour == RenderStyle::Colour::radius_class && !style.class_labels.empty()) {
    overlay.class_legend(style.class_labels);
  } else if (style.legend && style.colour == RenderStyle::Colour::speed) {
    overlay.speed_legend(speeds);
  }
  if (style.scale_bar) overlay.scale_bar();
  if (style.velocity_vectors) {
    overlay.scale_arrow(scales.velocity, scale_label(scales.velocity.reference) + " m/s", kVelocityColour, c.shaft);
  }
  if (style.force_vectors) {
    overlay.scale_arrow(scales.force, force_label(scales.force.reference), kForceColour, c.force_shaft);
  }
}

}  // namespace

struct FrameRenderer::Impl {
  int width, height, ss;
  OSMesaContext context = nullptr;
  bool bound = false;  // buffer made current with context (at the current size)
  std::vector<std::uint8_t> buffer;  // RGBA, (width*ss) x (height*ss), bottom row first (GL's order)
  std::vector<std::uint8_t> frame;   // the RGB image, top row first
  // (OSMesa's OSMESA_RGB format would save the conversion, but Mesa 22's llvmpipe garbles frames in it.)
  TextRenderer text;
  GLuint program = 0;
  Mesh scene, overlay;  // kept from frame to frame for their capacity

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

  void check(const View& view) const {
    if (view.width_px != width || view.height_px != height) {
      throw std::invalid_argument("view of " + std::to_string(view.width_px) + "x" + std::to_string(view.height_px) +
                                  " px given to a " + std::to_string(width) + "x" + std::to_string(height) +
                                  " renderer");
    }
    if (!(view.width_m > 0)) throw std::invalid_argument("view width must be > 0 m");
  }

  // A white page: one GL unit per supersampled pixel, painted in order with alpha blending (the soft edges).
  void begin_frame() {
    if (!make_current()) throw std::runtime_error("OSMesa: cannot make the context current");
    glUseProgram(program);
    glUniform1f(glGetUniformLocation(program, "ramp"), static_cast<float>(ss));
    glViewport(0, 0, ws(), hs());
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, ws(), 0, hs(), -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glClearColor(1, 1, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
  }

  // Box-filters ss x ss blocks into `frame`, flipping GL's bottom-up rows to top-down.
  void read_back() {
    glFinish();
    frame.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3);
    switch (ss) {
      case 1: box_filter<1>(buffer.data(), width, height, frame.data()); break;
      case 2: box_filter<2>(buffer.data(), width, height, frame.data()); break;
      case 3: box_filter<3>(buffer.data(), width, height, frame.data()); break;
      default: box_filter<4>(buffer.data(), width, height, frame.data()); break;
    }
  }

  void draw_labels(const std::vector<Label>& labels) {
    for (const auto& l : labels) text.draw(frame.data(), width, height, l.text, l.x, l.y_top, l.size, l.colour);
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
  impl_->program = make_program();
}

FrameRenderer::~FrameRenderer() = default;

int FrameRenderer::width() const { return impl_->width; }
int FrameRenderer::height() const { return impl_->height; }
int FrameRenderer::supersample() const { return impl_->ss; }

std::vector<std::uint8_t> FrameRenderer::render(const FrameSnapshot& snap, const View& view,
                                                const RenderStyle& style) {
  return draw(snap, view, style);
}

const std::vector<std::uint8_t>& FrameRenderer::draw(const FrameSnapshot& snap, const View& view,
                                                     const RenderStyle& style) {
  Impl& m = *impl_;
  m.check(view);
  m.begin_frame();
  const Canvas canvas(view, m.width, m.height, m.ss);
  const SpeedRange speeds = speed_range(snap, style);
  const ArrowScales scales = arrow_scales(snap, style, speeds.top, view.width_m);
  build_scene(m.scene, canvas, snap, style, speeds, scales);
  draw_mesh(m.scene);
  Overlay overlay(m.overlay, m.text, canvas);
  add_overlays(overlay, canvas, snap, style, speeds, scales);
  draw_mesh(m.overlay);
  m.read_back();
  m.draw_labels(overlay.labels());
  return m.frame;
}

}  // namespace debrisbox
