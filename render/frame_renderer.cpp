#include "frame_renderer.h"

#define GL_GLEXT_PROTOTYPES 1  // OSMesa exports the whole GL API: no loader needed
#include <GL/osmesa.h>
#include <GL/glext.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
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

void draw_on_calling_thread() { ::setenv("LP_NUM_THREADS", "0", 0); }

double round_down_nice(double x) {
  if (!(x > 0) || !std::isfinite(x)) return 1.0;
  const double p = std::pow(10.0, std::floor(std::log10(x)));
  // Guard against log10 rounding (e.g. x = 1000 giving p = 100 and a ratio of 10).
  const double m = x / p * (1 + 1e-12);
  return (m >= 10 ? 10 : m >= 5 ? 5 : m >= 2 ? 2 : 1) * p;
}

namespace {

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

// Everything drawn is indexed triangles in supersampled GL pixels (origin bottom left, y up), sent with one
// glDrawElements. Edges are anti-aliased analytically, so that a frame needs no supersampling (llvmpipe's cost
// grows with pixels and triangles: 3x3 supersampling of 60-triangle disks took 40 ms a frame):
// - a disk, with its outline, is one quad; the fragment shader (kFragmentShader) computes each pixel's
//   distance from the centre and covers it by how far inside the rim it is (a one-pixel ramp), and picks the
//   outline or fill colour the same way; a capsule (an arrow's shaft) is the same with the distance to a
//   segment, a disk being a capsule of length zero;
// - a straight-edged shape is its polygon inset by half a pixel at full alpha, in a band a pixel wide along
//   its outline whose alpha falls to zero ("feathering"); the shader leaves it alone (an infinite radius).
class Mesh {
 public:
  struct Vertex {
    float x, y;
    float dx, dy, r_out, r_in;  // offset from the disk's centre and its radii, GL pixels (texture coordinate 0)
    float length;               // of a capsule's segment, along dx from its start (texture coordinate 1)
    std::uint8_t r, g, b, a;    // fill colour and coverage
    std::uint8_t er, eg, eb, pad;  // outline colour (the secondary colour)
  };
  struct Point {
    double x, y;
  };

  // `feather`: half the width of the soft band along straight edges, in GL pixels (half a final pixel).
  void clear(double feather) { v_.clear(), i_.clear(), feather_ = feather; }

  // A disk of colour `fill` inside an outline band of colour `edge` between r_in and r_out.
  void outlined_disk(double cx, double cy, double r_out, double r_in, Rgb fill, Rgb edge, std::uint8_t a = 255) {
    const double h = r_out + 2 * feather_;  // the quad reaches past the soft rim
    const auto k = static_cast<std::uint32_t>(v_.size());
    for (const auto& [sx, sy] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
      v_.push_back({static_cast<float>(cx + sx * h), static_cast<float>(cy + sy * h), static_cast<float>(sx * h),
                    static_cast<float>(sy * h), static_cast<float>(r_out), static_cast<float>(r_in), 0, fill.r,
                    fill.g, fill.b, a, edge.r, edge.g, edge.b, 0});
    }
    tri(k, k + 1, k + 2), tri(k, k + 2, k + 3);
  }
  // The points within r of the segment from a to b (a line of width 2r with round ends): one quad.
  void capsule(double ax, double ay, double bx, double by, double r, Rgb c) {
    const double len = std::hypot(bx - ax, by - ay);
    const double ux = len > 0 ? (bx - ax) / len : 1.0, uy = len > 0 ? (by - ay) / len : 0.0;
    const double h = r + 2 * feather_;
    const auto k = static_cast<std::uint32_t>(v_.size());
    // Corners in the segment's frame (along from a, across), then in GL pixels.
    for (const auto& [along, across] : {std::pair{-h, -h}, {len + h, -h}, {len + h, h}, {-h, h}}) {
      v_.push_back({static_cast<float>(ax + along * ux - across * uy), static_cast<float>(ay + along * uy + across * ux),
                    static_cast<float>(along), static_cast<float>(across), static_cast<float>(r),
                    static_cast<float>(r), static_cast<float>(len), c.r, c.g, c.b, 255, c.r, c.g, c.b, 0});
    }
    tri(k, k + 1, k + 2), tri(k, k + 2, k + 3);
  }

  // A convex polygon (either orientation) with feathered edges.
  void polygon(const Point* p, int n, Rgb c) {
    if (n < 3) return;
    double area2 = 0;
    for (int i = 0; i < n; ++i) area2 += p[i].x * p[(i + 1) % n].y - p[(i + 1) % n].x * p[i].y;
    const double out = area2 > 0 ? 1.0 : -1.0;
    const auto base = static_cast<std::uint32_t>(v_.size());
    for (int i = 0; i < n; ++i) {
      const Point m = miter(outward(p[(i + n - 1) % n], p[i], out), outward(p[i], p[(i + 1) % n], out));
      add(p[i].x - feather_ * m.x, p[i].y - feather_ * m.y, c, 255);  // base + 2i: inner
      add(p[i].x + feather_ * m.x, p[i].y + feather_ * m.y, c, 0);  // base + 2i + 1: outer
    }
    const auto un = static_cast<std::uint32_t>(n);
    for (std::uint32_t i = 1; i + 1 < un; ++i) tri(base, base + 2 * i, base + 2 * (i + 1));
    for (std::uint32_t i = 0; i < un; ++i) {
      const std::uint32_t j = (i + 1) % un;
      tri(base + 2 * i, base + 2 * i + 1, base + 2 * j + 1);
      tri(base + 2 * i, base + 2 * j + 1, base + 2 * j);
    }
  }
  // An axis-aligned rectangle with hard edges (overlay boxes on whole pixels).
  void rect(double x0, double y0, double x1, double y1, Rgb c, std::uint8_t a = 255) {
    const auto k = add(x0, y0, c, a);
    add(x1, y0, c, a);
    add(x1, y1, c, a);
    add(x0, y1, c, a);
    tri(k, k + 1, k + 2), tri(k, k + 2, k + 3);
  }
  // A polyline of width w (walls: chains of elements) with mitred joins, so that consecutive pieces share
  // their edges instead of overlapping (overlapping soft edges would darken every joint). Open ends are cut
  // square; `closed` joins the last point to the first. A line thinner than the soft band is drawn as wide
  // as the band, fainter in proportion.
  void polyline(const std::vector<Point>& p, double w, Rgb c, bool closed) {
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
      // Along the line, outward at an open end (its feather): the tangent of the normal (nx, ny) is (-ny, nx).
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
  // An arrow from a to b: a shaft of width w and a triangular head of the given length.
  void arrow(double ax, double ay, double bx, double by, double w, double head, Rgb c) {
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

  void draw() const {
    if (i_.empty()) return;
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glEnableClientState(GL_SECONDARY_COLOR_ARRAY);
    glVertexPointer(2, GL_FLOAT, sizeof(Vertex), &v_[0].x);
    glTexCoordPointer(4, GL_FLOAT, sizeof(Vertex), &v_[0].dx);
    glClientActiveTexture(GL_TEXTURE1);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glTexCoordPointer(1, GL_FLOAT, sizeof(Vertex), &v_[0].length);
    glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(Vertex), &v_[0].r);
    glSecondaryColorPointer(3, GL_UNSIGNED_BYTE, sizeof(Vertex), &v_[0].er);
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(i_.size()), GL_UNSIGNED_INT, i_.data());
    glDisableClientState(GL_SECONDARY_COLOR_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    glClientActiveTexture(GL_TEXTURE0);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
  }

 private:
  static constexpr float kNoDisk = 1e30f;  // the radius given to straight-edged shapes

  static Point outward(const Point& a, const Point& b, double sign) {
    const double dx = b.x - a.x, dy = b.y - a.y, l = std::hypot(dx, dy);
    if (!(l > 0)) return {0, 0};
    return {sign * dy / l, -sign * dx / l};
  }
  // The offset of a corner that moves both of its edges (outward unit normals n1, n2) out by one unit,
  // limited to 4 units at sharp corners.
  static Point miter(Point n1, Point n2) {
    double mx = n1.x + n2.x, my = n1.y + n2.y;
    const double d = 1 + n1.x * n2.x + n1.y * n2.y;
    if (d > 1e-9) mx /= d, my /= d;
    const double len = std::hypot(mx, my);
    if (len > 4) mx *= 4 / len, my *= 4 / len;
    return {mx, my};
  }
  // Lines thinner than the soft band are drawn as wide as it (see polyline), with this alpha.
  std::uint8_t thin_alpha(double& w) const {
    if (w >= 2 * feather_) return 255;
    const auto a = static_cast<std::uint8_t>(std::lround(255 * std::max(w, 0.0) / (2 * feather_)));
    w = 2 * feather_;
    return a;
  }
  std::uint32_t add(double x, double y, Rgb c, std::uint8_t a) {
    v_.push_back({static_cast<float>(x), static_cast<float>(y), 0, 0, kNoDisk, kNoDisk, 0, c.r, c.g, c.b, a, c.r,
                  c.g, c.b, 0});
    return static_cast<std::uint32_t>(v_.size() - 1);
  }
  void tri(std::uint32_t a, std::uint32_t b, std::uint32_t c) { i_.insert(i_.end(), {a, b, c}); }

  std::vector<Vertex> v_;
  std::vector<std::uint32_t> i_;
  double feather_ = 0.5;
};

// GLSL 1.20 (any OSMesa context has it): the fixed-function vertex path, and the disk coverage of Mesh.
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
  std::vector<std::uint8_t> frame;   // the RGB image, top row first
  // (OSMesa's OSMESA_RGB format would save the conversion, but Mesa 22's llvmpipe garbles frames in it.)
  TextRenderer text;
  GLuint program = 0;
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
  if (view.width_px != m.width || view.height_px != m.height) {
    throw std::invalid_argument("view of " + std::to_string(view.width_px) + "x" + std::to_string(view.height_px) +
                                " px given to a " + std::to_string(m.width) + "x" + std::to_string(m.height) +
                                " renderer");
  }
  if (!(view.width_m > 0)) throw std::invalid_argument("view width must be > 0 m");
  if (!m.make_current()) throw std::runtime_error("OSMesa: cannot make the context current");
  glUseProgram(m.program);
  glUniform1f(glGetUniformLocation(m.program, "ramp"), static_cast<float>(m.ss));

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
  glEnable(GL_BLEND);  // soft edges
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glClearColor(1, 1, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);

  // Sizes of marks in final pixels, growing a little with the frame so that big frames do not look faint.
  const double unit = std::max(1.0, H / 480.0);
  const int font = std::clamp(static_cast<int>(std::lround(H / 30.0)), 9, 36);
  const int pad = std::max(3, font / 2);

  // --- the scene ---
  Mesh& mesh = m.scene;
  mesh.clear(0.5 * s);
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
    mesh.outlined_disk(gx, gy, r, r - w, fill, outline_of(fill));
  }
  // Walls as chains: consecutive elements that share an end point are one polyline. Elements wholly
  // outside the frame end a chain and are left out (a front close-up shows a tenth of a long bed).
  {
    std::vector<Mesh::Point> chain;
    const double wall_w = 3.0 * s * unit;
    const double margin = wall_w + 2 * s;
    auto flush = [&] {
      const bool closed = chain.size() > 3 && std::hypot(chain.front().x - chain.back().x,
                                                         chain.front().y - chain.back().y) < 1e-3;
      if (closed) chain.pop_back();
      mesh.polyline(chain, wall_w, kWallColour, closed);
      chain.clear();
    };
    for (const auto& g : snap.segments) {
      const auto [ax, ay] = world(g.ax, g.ay);
      const auto [bx, by] = world(g.bx, g.by);
      if (std::max(ax, bx) < -margin || std::min(ax, bx) > Ws + margin || std::max(ay, by) < -margin ||
          std::min(ay, by) > Hs + margin) {
        flush();
        continue;
      }
      if (!chain.empty() && std::hypot(chain.back().x - ax, chain.back().y - ay) > 1e-3) flush();
      if (chain.empty()) chain.push_back({ax, ay});
      chain.push_back({bx, by});
    }
    flush();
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
  ov.clear(0.5 * s);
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
        ov.outlined_disk(sx, sy, r, r - s * unit, fill, outline_of(fill));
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
  ov.draw();
  glFinish();

  // --- read back: box-filter s x s blocks, flipping GL's bottom-up rows to top-down ---
  std::vector<std::uint8_t>& out = m.frame;
  out.resize(static_cast<std::size_t>(W) * static_cast<std::size_t>(H) * 3);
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
