#include "model/particle_generator.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <optional>
#include <random>

#include "common/format.h"
#include "common/scene_error.h"

namespace debrisbox {
namespace {

constexpr const char* kPath = "/particles/generator";
constexpr int kMaxPlacementAttempts = 2000;  // per disk, before the region counts as full
constexpr int kMaxRadiusRedraws = 10000;     // per disk, before the clip range counts as unusable
constexpr double kReportedPacking = 0.5;     // a fill that random addition reaches comfortably
constexpr double kPi = 3.14159265358979323846;

// mt19937_64 is fully specified by the standard; std::*_distribution are not, so the transforms
// are written out here to give the same disks from the same seed with every standard library.
class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}

  // Uniform in [0, 1) from the top 53 bits: every value is an exact multiple of 2^-53.
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

  // Standard normal by the Marsaglia polar method (needs only log and sqrt, no trigonometry).
  double normal() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    double u, v, s;
    do {
      u = 2.0 * uniform() - 1.0;
      v = 2.0 * uniform() - 1.0;
      s = u * u + v * v;
    } while (s >= 1.0 || s == 0.0);
    const double scale = std::sqrt(-2.0 * std::log(s) / s);
    spare_ = v * scale;
    has_spare_ = true;
    return u * scale;
  }

 private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

struct Disk {
  Vec2d centre;
  double radius = 0.0;
};

struct Segment {
  Vec2d a, b;
};

double distance_squared(Vec2d p, Vec2d q) {
  const double dx = p.x - q.x, dy = p.y - q.y;
  return dx * dx + dy * dy;
}

double distance_squared_to_segment(Vec2d p, const Segment& s) {
  const double ex = s.b.x - s.a.x, ey = s.b.y - s.a.y;
  const double length_squared = ex * ex + ey * ey;
  double t = 0.0;
  if (length_squared > 0.0) {
    t = std::clamp(((p.x - s.a.x) * ex + (p.y - s.a.y) * ey) / length_squared, 0.0, 1.0);
  }
  return distance_squared(p, Vec2d{s.a.x + t * ex, s.a.y + t * ey});
}

std::vector<Segment> wall_segments(const std::vector<Wall>& walls) {
  std::vector<Segment> segments;
  for (const Wall& wall : walls) {
    const auto& p = wall.points;
    for (std::size_t i = 0; i + 1 < p.size(); ++i) segments.push_back({p[i], p[i + 1]});
    if (wall.closed && p.size() >= 3) segments.push_back({p.back(), p.front()});
  }
  return segments;
}

// Uniform grid over the generation region. A disk is listed in every cell its bounding box
// touches and a segment in every cell it passes through, so a query only has to look at the
// cells under its own bounding box, whatever the sizes involved (boulders, large existing disks).
// Only the region matters: every candidate disk lies inside it, so anything outside cannot touch
// one, and indices are clamped to the border cells.
class OccupancyGrid {
 public:
  OccupancyGrid(Vec2d min, Vec2d max, double cell_size)
      : min_(min),
        max_(max),
        cell_(cell_size),
        nx_(cell_count(max.x - min.x, cell_size)),
        ny_(cell_count(max.y - min.y, cell_size)),
        disk_cells_(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_)),
        segment_cells_(disk_cells_.size()) {}

  void add_disk(const Disk& d) {
    if (!touches_region(d)) return;
    const auto id = static_cast<std::int32_t>(disks_.size());
    disks_.push_back(d);
    const Range r = cells_under(d);
    for (int iy = r.y0; iy <= r.y1; ++iy)
      for (int ix = r.x0; ix <= r.x1; ++ix) disk_cells_[index(ix, iy)].push_back(id);
  }

  void add_segment(const Segment& s) {
    const auto id = static_cast<std::int32_t>(segments_.size());
    segments_.push_back(s);
    const Range r = cells_under(std::min(s.a.x, s.b.x), std::min(s.a.y, s.b.y),
                                std::max(s.a.x, s.b.x), std::max(s.a.y, s.b.y));
    // A segment through a cell passes within half a diagonal of its centre (slack for rounding).
    const double reach = 0.5 * std::sqrt(2.0) * cell_ * (1.0 + 1e-9);
    for (int iy = r.y0; iy <= r.y1; ++iy)
      for (int ix = r.x0; ix <= r.x1; ++ix)
        if (distance_squared_to_segment(cell_centre(ix, iy), s) <= reach * reach)
          segment_cells_[index(ix, iy)].push_back(id);
  }

  // Touching is allowed; any overlap, with a disk or a wall segment, is not.
  bool is_free(const Disk& d) const {
    const Range r = cells_under(d);
    for (int iy = r.y0; iy <= r.y1; ++iy) {
      for (int ix = r.x0; ix <= r.x1; ++ix) {
        const std::size_t cell = index(ix, iy);
        for (std::int32_t id : disk_cells_[cell]) {
          const Disk& other = disks_[static_cast<std::size_t>(id)];
          const double reach = d.radius + other.radius;
          if (distance_squared(d.centre, other.centre) < reach * reach) return false;
        }
        for (std::int32_t id : segment_cells_[cell]) {
          const Segment& s = segments_[static_cast<std::size_t>(id)];
          if (distance_squared_to_segment(d.centre, s) < d.radius * d.radius) return false;
        }
      }
    }
    return true;
  }

 private:
  struct Range {
    int x0, x1, y0, y1;
  };

  static int cell_count(double extent, double cell_size) {
    return std::max(1, static_cast<int>(std::ceil(extent / cell_size)));
  }

  // Clamped in double before the cast, so far-away coordinates cannot overflow int.
  static int clamped_cell(double offset, double cell_size, int count) {
    const double i = std::floor(offset / cell_size);
    return static_cast<int>(std::clamp(i, 0.0, static_cast<double>(count - 1)));
  }

  bool touches_region(const Disk& d) const {
    return d.centre.x + d.radius > min_.x && d.centre.x - d.radius < max_.x &&
           d.centre.y + d.radius > min_.y && d.centre.y - d.radius < max_.y;
  }

  Range cells_under(double xlo, double ylo, double xhi, double yhi) const {
    return {clamped_cell(xlo - min_.x, cell_, nx_), clamped_cell(xhi - min_.x, cell_, nx_),
            clamped_cell(ylo - min_.y, cell_, ny_), clamped_cell(yhi - min_.y, cell_, ny_)};
  }

  Range cells_under(const Disk& d) const {
    return cells_under(d.centre.x - d.radius, d.centre.y - d.radius, d.centre.x + d.radius,
                       d.centre.y + d.radius);
  }

  Vec2d cell_centre(int ix, int iy) const {
    return {min_.x + (ix + 0.5) * cell_, min_.y + (iy + 0.5) * cell_};
  }

  std::size_t index(int ix, int iy) const {
    return static_cast<std::size_t>(iy) * static_cast<std::size_t>(nx_) +
           static_cast<std::size_t>(ix);
  }

  Vec2d min_, max_;
  double cell_;
  int nx_, ny_;
  std::vector<Disk> disks_;
  std::vector<Segment> segments_;
  std::vector<std::vector<std::int32_t>> disk_cells_, segment_cells_;
};

double draw_radius(const LogNormalGenerator& g, Random& random, const std::string& file) {
  for (int draw = 0; draw < kMaxRadiusRedraws; ++draw) {
    const double r = g.median_radius * std::exp(g.sigma * random.normal());
    if (r >= g.min_radius && r <= g.max_radius) return r;
  }
  throw SceneError(file, kPath,
                   "min_radius..max_radius to keep a usable share of the log-normal radii",
                   std::to_string(kMaxRadiusRedraws) + " successive draws outside [" +
                       format_double(g.min_radius, "%.4g") + ", " + format_double(g.max_radius, "%.4g") + "] m (median " +
                       format_double(g.median_radius, "%.4g") + " m, sigma " + format_double(g.sigma, "%.4g") + ")");
}

// Boulders first, then the log-normal disks largest first: random sequential addition fills
// much better when the big disks are placed while there is still room for them.
std::vector<double> radii_in_placement_order(const LogNormalGenerator& g, Random& random,
                                             const std::string& file) {
  std::vector<double> disks;
  disks.reserve(static_cast<std::size_t>(std::max(0, g.count)));
  for (int i = 0; i < g.count; ++i) disks.push_back(draw_radius(g, random, file));
  std::sort(disks.begin(), disks.end(), std::greater<>());

  std::vector<double> radii(static_cast<std::size_t>(std::max(0, g.boulder_count)),
                            g.boulder_radius);
  radii.insert(radii.end(), disks.begin(), disks.end());
  return radii;
}

void require_region(const LogNormalGenerator& g, const std::string& file) {
  const double w = g.region_max.x - g.region_min.x, h = g.region_max.y - g.region_min.y;
  if (!(w > 0.0 && h > 0.0)) {
    throw SceneError(file, std::string(kPath) + "/region", "a region with max > min on both axes",
                     format_double(w, "%.4g") + " x " + format_double(h, "%.4g") + " m");
  }
}

void require_fits(const LogNormalGenerator& g, double radius, const std::string& field,
                  const std::string& what, const std::string& file) {
  const double w = g.region_max.x - g.region_min.x, h = g.region_max.y - g.region_min.y;
  if (2.0 * radius <= std::min(w, h)) return;
  throw SceneError(file, std::string(kPath) + "/" + field,
                   "disks no wider than the region (" + format_double(w, "%.4g") + " x " + format_double(h, "%.4g") + " m)",
                   what + " of radius " + format_double(radius, "%.4g") +
                       " m; enlarge /particles/generator/region or lower " + field);
}

[[noreturn]] void throw_region_full(const LogNormalGenerator& g, const std::vector<double>& radii,
                                    std::size_t placed, const std::string& file) {
  double solid = 0.0;
  for (double r : radii) solid += kPi * r * r;
  const double w = g.region_max.x - g.region_min.x, h = g.region_max.y - g.region_min.y;
  throw SceneError(
      file, kPath,
      "a region large enough for " + std::to_string(radii.size()) + " disks (needs about " +
          format_double(solid / kReportedPacking, "%.4g") + " m^2 at packing " + format_double(kReportedPacking, "%.4g") +
          " for their " + format_double(solid, "%.4g") + " m^2 of solid)",
      "only " + std::to_string(placed) + " of " + std::to_string(radii.size()) + " placed in " +
          format_double(w, "%.4g") + " x " + format_double(h, "%.4g") + " m; enlarge /particles/generator/region or lower count");
}

// Cells about one typical diameter wide keep a few disks per cell; the cap on the cell count
// keeps memory bounded when a few small disks are scattered over a huge region.
double grid_cell_size(const LogNormalGenerator& g, const std::vector<double>& radii,
                      std::size_t item_count) {
  const double typical = radii[radii.size() / 2];  // sorted, apart from the boulders in front
  const double area = (g.region_max.x - g.region_min.x) * (g.region_max.y - g.region_min.y);
  const double max_cells = 4.0 * static_cast<double>(item_count) + 64.0;
  return std::max(2.0 * typical, std::sqrt(area / max_cells));
}

std::optional<Vec2d> try_place(const OccupancyGrid& grid, const LogNormalGenerator& g,
                               double radius, Random& random) {
  for (int attempt = 0; attempt < kMaxPlacementAttempts; ++attempt) {
    const Vec2d centre{random.uniform(g.region_min.x + radius, g.region_max.x - radius),
                       random.uniform(g.region_min.y + radius, g.region_max.y - radius)};
    if (grid.is_free(Disk{centre, radius})) return centre;
  }
  return std::nullopt;
}

ParticleSpec make_spec(const LogNormalGenerator& g, const Disk& d, bool boulder) {
  ParticleSpec spec;
  spec.material = boulder ? g.boulder_material : g.material;
  spec.position = d.centre;
  spec.radius = d.radius;
  spec.velocity = g.velocity;
  spec.angular_velocity = 0.0;
  spec.fixed = false;
  return spec;
}

// Bottom-up, so ids follow height; placement order (by size) says nothing physical.
void sort_bottom_up(std::vector<ParticleSpec>& specs) {
  std::sort(specs.begin(), specs.end(), [](const ParticleSpec& a, const ParticleSpec& b) {
    if (a.position.y != b.position.y) return a.position.y < b.position.y;
    if (a.position.x != b.position.x) return a.position.x < b.position.x;
    return a.radius < b.radius;
  });
}

}  // namespace

std::vector<ParticleSpec> generate_particles(const LogNormalGenerator& g,
                                             const std::vector<ParticleSpec>& existing,
                                             const std::vector<Wall>& walls,
                                             const std::string& scene_file) {
  Random random(g.seed);
  const std::vector<double> radii = radii_in_placement_order(g, random, scene_file);
  if (radii.empty()) return {};

  require_region(g, scene_file);
  if (g.boulder_count > 0) {
    require_fits(g, g.boulder_radius, "boulder_radius", "a boulder", scene_file);
  }
  if (g.count > 0) {
    const double largest = radii[static_cast<std::size_t>(std::max(0, g.boulder_count))];
    require_fits(g, largest, "max_radius", "the largest drawn disk", scene_file);
  }

  const std::vector<Segment> segments = wall_segments(walls);
  OccupancyGrid grid(g.region_min, g.region_max,
                     grid_cell_size(g, radii, radii.size() + existing.size() + segments.size()));
  for (const ParticleSpec& p : existing) grid.add_disk(Disk{p.position, p.radius});
  for (const Segment& s : segments) grid.add_segment(s);

  std::vector<ParticleSpec> specs;
  specs.reserve(radii.size());
  const auto boulders = static_cast<std::size_t>(std::max(0, g.boulder_count));  // first in placement order
  for (double radius : radii) {
    const std::optional<Vec2d> centre = try_place(grid, g, radius, random);
    if (!centre) throw_region_full(g, radii, specs.size(), scene_file);
    grid.add_disk(Disk{*centre, radius});
    specs.push_back(make_spec(g, Disk{*centre, radius}, specs.size() < boulders));
  }
  sort_bottom_up(specs);
  return specs;
}

}  // namespace debrisbox
