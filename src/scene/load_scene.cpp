// JSON scene file -> validated Scene. The format is documented in docs/scene-format.md.
#include "scene/load_scene.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <unordered_map>

#include <nlohmann/json.hpp>

#include "common/scene_error.h"
#include "scene/input_limits.h"
#include "scene/json_reader.h"
#include "scene/list_overlap.h"
#include "scene/read_contact.h"
#include "scene/read_lesson.h"
#include "scene/read_particle_file.h"
#include "scene/scene_json.h"

namespace debrisbox {

namespace {

using nlohmann::json;
namespace fs = std::filesystem;

// /time/output_interval when not given (TimeSettings has no meaningful default of its own).
constexpr double kDefaultOutputInterval = 0.05;  // s

// ---- the limits of physical sense ----
// A value beyond one of these is a typo or a unit mistake, never a scene: refused at load (exit 2), because
// what follows it would not be a result but minutes of work and gigabytes (a wall split into 10^8 elements, a
// generator asked for 2^31 disks) or an overflow.

// Wall elements in the whole scene, counted in double from the points before any wall is split. The paper's
// scenes have at most 1618; a million elements (56 bytes each, plus a broad-phase proxy, plus a force record
// per step on a probe) is a 1000 km bed at the default 1 m, or a 10 km one at 1 cm. More is a point typed wrong
// (x = 1.08e8 for 1.08e3) or an element length in the wrong unit, which `check` and the run would spend
// minutes and gigabytes splitting (or an int overflow: 1e300 m in elements of 1e-300 m).
constexpr double kMaxWallElements = 1e6;
// Disks in the whole scene: list entries + generator count + boulders. The paper's scenes have 1005; 10^7
// disks take gigabytes of state, contacts and broad phase, and days of simulated seconds on the development
// machine (docs/performance.md). More (count 2147483647) would run `check` out of memory placing them.
constexpr std::int64_t kMaxParticles = 10'000'000;
// The largest overlap / smaller radius `particles.overlaps: "accept"` ever lets in, whatever
// /watchdog/max_overlap_ratio (<= 2) says: the centres of two disks overlapping by r (2 - 0.1) stay at least a
// tenth of the smaller radius apart, so that the line of centres, which gives the contact normal, is defined.
constexpr double kMaxAcceptedOverlapRatio = 1.9;
// m: the largest particles.perturbation. A perturbation is a nudge that leaves the assembly as it was but for
// chaos (`debrisbox verify` uses 1e-9 m); 1 mm is already a 150th of the paper's smallest radius and 10^6 times
// that. Anything larger makes another assembly, not a perturbed one: move the disks or change the seed.
constexpr double kMaxPerturbation = 1e-3;

constexpr const char* kNs = "N\u00b7s/m";    // N·s/m
constexpr const char* kNms = "N\u00b7m\u00b7s";  // N·m·s

std::string show_vec(Vec2d v) { return "[" + format_number(v.x) + ", " + format_number(v.y) + "]"; }

const VectorRule& point_rule() {
  static const VectorRule rule = VectorRule::point_within(kMaxCoordinate);
  return rule;
}

const VectorRule& speed_rule() {
  static const VectorRule rule = VectorRule::speed_at_most(kMaxSpeed);
  return rule;
}

// A radius in [kMinRadius, kMaxRadius] m, or at least a sibling field `lo_name` = lo when given.
NumberRule radius_rule(double lo = kMinRadius, std::string lo_name = {}) {
  return NumberRule::interval(lo, false, kMaxRadius, false, std::move(lo_name));
}

// ---- small readers shared by several blocks --------------------------------------------------------

// A non-zero [x, y], stored normalised.
Vec2d unit_vector(const JsonReader& o, std::string_view key, Vec2d fallback) {
  const Vec2d d = o.vec2_or(key, fallback);
  if (d.x == 0.0 && d.y == 0.0) o.child(key).fail("a non-zero vector [x, y]");
  const double scale = std::max(std::abs(d.x), std::abs(d.y));  // avoids overflow in the norm
  const double nx = d.x / scale, ny = d.y / scale;
  const double len = std::sqrt(nx * nx + ny * ny);
  return Vec2d{nx / len, ny / len};
}

// An array of strictly increasing times >= 0 (s).
std::vector<double> increasing_times(const JsonReader& o, std::string_view key) {
  std::vector<double> out;
  for (const JsonReader& c : o.array_or_empty(key)) {
    const double t = c.as_number(out.empty() ? NumberRule::non_negative()
                                             : NumberRule::greater_than(out.back(), "the previous time"),
                                 "s");
    out.push_back(t);
  }
  return out;
}

// ---- blocks ------------------------------------------------------------------------------------

ParticleSpec read_particle(JsonReader& e, const std::vector<std::string>& materials) {
  e.expect_object({"position", "radius", "velocity", "angular_velocity", "fixed", "material"},
                  "a particle {\"position\": [x, y], \"radius\": r, ...}");
  ParticleSpec p;
  p.position = e.vec2("position", point_rule(), "m");
  p.radius = e.number("radius", radius_rule(), "m");
  p.velocity = e.vec2_or("velocity", {0.0, 0.0}, speed_rule(), "m/s");
  p.angular_velocity = e.number_or("angular_velocity", 0.0, NumberRule::any(), "rad/s");
  p.fixed = e.boolean_or("fixed", false);
  p.material = read_material(e, materials);
  return p;
}

LogNormalGenerator read_generator(const JsonReader& g, const std::vector<std::string>& materials) {
  LogNormalGenerator gen;
  const JsonReader region = g.object("region", {"min", "max"}, "a region {\"min\": [x, y], \"max\": [x, y]}");
  gen.region_min = region.vec2("min", point_rule(), "m");
  gen.region_max = region.vec2("max", point_rule(), "m");
  if (!(gen.region_max.x > gen.region_min.x && gen.region_max.y > gen.region_min.y)) {
    region.child("max").fail("a point [x, y] greater than region.min = " + show_vec(gen.region_min) +
                             " in both components, so that the region is not empty (m)");
  }
  gen.count = static_cast<int>(g.integer("count", IntRule::int_at_least(0)));
  gen.min_radius = g.number("min_radius", radius_rule(), "m");
  gen.max_radius = g.number("max_radius", radius_rule(gen.min_radius, "min_radius"), "m");
  gen.median_radius = g.number(
      "median_radius", NumberRule::interval(gen.min_radius, false, gen.max_radius, false, "min_radius", "max_radius"),
      "m");
  gen.sigma = g.number("sigma", NumberRule::non_negative(), "standard deviation of ln r");
  gen.seed = g.uint64_or("seed", LogNormalGenerator{}.seed);
  gen.velocity = g.vec2_or("velocity", {0.0, 0.0}, speed_rule(), "m/s");
  if (g.has("boulders")) {
    const JsonReader b = g.object("boulders", {"count", "radius", "material"}, "boulders {\"count\": n, \"radius\": r}");
    gen.boulder_count = static_cast<int>(b.integer("count", IntRule::int_at_least(0)));
    gen.boulder_radius = b.number("radius", radius_rule(), "m");
    gen.boulder_material = read_material(b, materials);
  }
  gen.material = read_material(g, materials);
  return gen;
}

// solid_side: absent = a thin wall. Not written to the effective JSON when absent, so that the scenes
// written before the field existed keep their hash.
Wall::Solid read_solid_side(const JsonReader& w) {
  const JsonReader c = w.child("solid_side");
  if (c.is_missing()) return Wall::Solid::none;
  const std::string side = c.as_string();
  if (side == "left") return Wall::Solid::left;
  if (side == "right") return Wall::Solid::right;
  c.fail("\"left\" or \"right\": the side of the polyline, walking from its first point to its last, that is solid "
         "(leave it out for a thin wall)");
}

Wall read_wall(JsonReader& w, const std::vector<std::string>& materials) {
  w.expect_object({"name", "points", "closed", "record_forces", "element_length", "solid_side", "material"},
                  "a wall {\"name\": ..., \"points\": [[x, y], ...], ...}");
  Wall wall;
  wall.name = w.string("name", true);
  wall.closed = w.boolean_or("closed", false);
  const auto points = wall.closed ? w.array("points", 3, "an array of at least 3 points [x, y] (closed wall)")
                                  : w.array("points", 2, "an array of at least 2 points [x, y]");
  for (const JsonReader& p : points) wall.points.push_back(p.as_vec2(point_rule(), "m"));
  for (std::size_t i = 1; i < wall.points.size(); ++i) {
    const Vec2d a = wall.points[i - 1], b = wall.points[i];
    if (a.x == b.x && a.y == b.y) {
      points[i].fail("a point different from the previous one (a wall edge must have non-zero length)",
                     JsonReader::show(points[i].value()) + " (same as point " + std::to_string(i - 1) + ")");
    }
  }
  if (wall.closed) {
    const Vec2d a = wall.points.front(), b = wall.points.back();
    if (a.x == b.x && a.y == b.y) {
      points.back().fail(
          "a last point different from the first one (a closed wall joins them itself; the closing edge must "
          "have non-zero length)",
          JsonReader::show(points.back().value()) + " (same as point 0)");
    }
  }
  wall.record_forces = w.boolean_or("record_forces", false);
  wall.element_length = w.number_or("element_length", Wall{}.element_length, NumberRule::positive(), "m");
  wall.solid_side = read_solid_side(w);
  wall.material = read_material(w, materials);
  return wall;
}

Water read_water(const JsonReader& w) {
  Water water;
  water.density = w.number("density", NumberRule::positive(), "kg/m^3");
  auto classes = w.array("drag_coefficients", 1,
                         "a non-empty array of drag classes {\"below_radius\": r, \"cd\": c}, the last one "
                         "without \"below_radius\"");
  double prev = 0.0;
  for (std::size_t i = 0; i < classes.size(); ++i) {
    JsonReader& e = classes[i];
    e.expect_object({"below_radius", "cd"}, "a drag class {\"below_radius\": r, \"cd\": c}");
    DragClass dc;
    const bool last = i + 1 == classes.size();
    if (last) {
      if (e.has("below_radius")) {
        e.child("below_radius")
            .fail("no \"below_radius\" in the last drag class (it is the unbounded class for all larger radii)");
      }
      dc.below_radius = std::numeric_limits<double>::infinity();
    } else {
      const NumberRule rule = i == 0 ? NumberRule::positive() : NumberRule::greater_than(prev, "the previous below_radius");
      if (!e.has("below_radius")) {
        e.fail_missing("below_radius", rule.describe("m") +
                                           "; every drag class except the last needs \"below_radius\"");
      }
      dc.below_radius = e.number("below_radius", rule, "m");
      prev = dc.below_radius;
    }
    dc.cd = e.number("cd", NumberRule::non_negative());
    water.drag.push_back(dc);
  }
  water.gap = w.number_or("gap", 0.0, NumberRule::non_negative(), "m");
  return water;
}

// The keys of `output`.
const JsonReader::Keys kOutputKeys = {"series", "checkpoints", "checkpoint_every", "front_direction", "frames", "vtk"};

// `output.vtk` of an `output` object (which must have it); the interval defaults to the scene's output interval.
VtkSettings read_vtk_settings(const JsonReader& o, double output_interval) {
  const JsonReader v = o.object("vtk", {"interval", "contacts"}, "an object {\"interval\": s, \"contacts\": false}");
  VtkSettings vtk;
  vtk.interval = v.number_or("interval", output_interval, NumberRule::positive(), "s");
  vtk.contacts = v.boolean_or("contacts", false);
  return vtk;
}

// `output.frames` of an `output` object (which must have it).
FrameSettings read_frame_settings(const JsonReader& o) {
  const JsonReader f = o.object("frames", {"fps", "width", "height", "colour", "velocity_vectors", "force_vectors",
                                           "view", "front_width", "window", "rotation", "video", "radius_classes"});
  FrameSettings fr;
  fr.fps = f.number_or("fps", fr.fps, NumberRule::positive(), "frames per simulated second");
  fr.width = static_cast<int>(f.integer_or("width", fr.width, IntRule::int_at_least(16)));
  fr.height = static_cast<int>(f.integer_or("height", fr.height, IntRule::int_at_least(16)));
  if (fr.width % 2 || fr.height % 2) f.child(fr.width % 2 ? "width" : "height").fail("an even number of pixels (the video is yuv420p)");
  const std::string colour = f.string_or("colour", "radius");
  if (colour != "radius" && colour != "speed") f.child("colour").fail("\"radius\" or \"speed\"");
  fr.colour_by_speed = colour == "speed";
  fr.velocity_vectors = f.boolean_or("velocity_vectors", false);
  fr.force_vectors = f.boolean_or("force_vectors", false);
  const std::string view = f.string_or("view", "domain");
  if (view == "domain") fr.view = FrameSettings::View::domain;
  else if (view == "front") fr.view = FrameSettings::View::front;
  else if (view == "window") fr.view = FrameSettings::View::window;
  else f.child("view").fail("\"domain\", \"front\" or \"window\"");
  fr.front_width = f.number_or("front_width", fr.front_width, NumberRule::positive(), "m");
  if (fr.view == FrameSettings::View::window) {
    const JsonReader w = f.object("window", {"min", "max"}, "an object {\"min\": [x, y], \"max\": [x, y]}");
    fr.window_min = w.vec2("min", point_rule(), "m");
    fr.window_max = w.vec2("max", point_rule(), "m");
    if (!(fr.window_max.x > fr.window_min.x && fr.window_max.y > fr.window_min.y)) {
      w.child("max").fail("a point greater than window.min in both components (m)");
    }
  }
  fr.rotation = f.number_or("rotation", 0.0, NumberRule::any(), "degrees");
  fr.video = f.boolean_or("video", true);
  // Written to the effective scene only when given, so that the scenes before it keep their hash.
  if (f.has("radius_classes")) {
    fr.radius_classes.clear();
    const std::vector<JsonReader> bounds = f.child("radius_classes").as_array(1, "radius bounds");
    if (bounds.size() > 2) f.child("radius_classes").fail("one or two radius bounds (m): the frames have three colours for disks");
    for (const JsonReader& c : bounds) {
      fr.radius_classes.push_back(c.as_number(fr.radius_classes.empty()
                                                  ? NumberRule::positive()
                                                  : NumberRule::greater_than(fr.radius_classes.back(), "the previous bound"),
                                              "m"));
    }
  }
  return fr;
}

// ---- the blocks of a scene, each read into the Scene in the order build_scene lists them (which is also
// the order in which their errors are found) ----

// name, description, gravity, material. Defaults come from the plain structs of scene.h, so that the two
// can never disagree.
void read_identity(const JsonReader& r, const std::string& file, Scene& s) {
  const Scene defaults;
  s.name = r.string_or("name", fs::path(file).stem().string(), true);
  s.description = r.string_or("description", "");
  s.gravity = r.vec2_or("gravity", defaults.gravity, "m/s^2");
  const JsonReader m = r.object_or_empty("material", {"density"});
  s.density = m.number_or("density", defaults.density, NumberRule::positive(), "kg/m^3");
}

// particles.overlaps: absent = "refuse". Not written to the effective JSON when absent (record_effective_json
// drops "refuse" too), so that the scenes written before the field existed keep their hash.
OverlapPolicy read_overlap_policy(const JsonReader& p) {
  const JsonReader o = p.child("overlaps");
  if (o.is_missing()) return OverlapPolicy::refuse;
  const std::string policy = o.as_string();
  if (policy == "refuse") return OverlapPolicy::refuse;
  if (policy == "accept") return OverlapPolicy::accept;
  o.fail("\"refuse\" (listed disks must not overlap) or \"accept\" (overlaps up to /watchdog/max_overlap_ratio)");
}

// At least one particle, at most kMaxParticles; a count beyond is reported at the generator field that brings
// the total over the limit.
void check_particle_count(const JsonReader& p, const ParticleSource& ps) {
  const LogNormalGenerator* gen = ps.generator ? &*ps.generator : nullptr;
  const auto in_file = static_cast<std::int64_t>(ps.file ? ps.file->lines.size() : 0);
  const auto listed = static_cast<std::int64_t>(ps.list.size()) - in_file;
  const std::int64_t count = gen ? gen->count : 0, boulders = gen ? gen->boulder_count : 0;
  const std::int64_t total = listed + in_file + count + boulders;
  if (total < 1) p.fail("at least 1 particle in total (list entries + generator count + boulder count)", "0 particles");
  if (total <= kMaxParticles) return;
  const std::string expected = "at most " + std::to_string(kMaxParticles) +
                               " particles in the scene (list entries + generator count + boulder count; the paper's "
                               "scenes have about 1000)";
  const std::string from_file = ps.file ? " + " + std::to_string(in_file) + " from " + ps.file->from : std::string();
  const std::string sum = std::to_string(total) + " particles in total: " + std::to_string(listed) + " listed" +
                          from_file + " + " + std::to_string(count) + " generated + " + std::to_string(boulders) +
                          " boulders";
  if (!gen && ps.file && in_file > 0) p.child("from_file").fail(expected, std::to_string(in_file) + " disks (" + sum + ")");
  if (!gen) p.child("list").fail(expected, std::to_string(listed) + " entries (" + sum + ")");
  const bool in_count = listed + in_file + count > kMaxParticles;
  throw SceneError(p.file(), p.key_path("generator") + (in_count ? "/count" : "/boulders/count"), expected,
                   std::to_string(in_count ? count : boulders) + " (" + sum + ")");
}

// particles.perturbation (optional): {"displacement": m, "seed": integer}. Absent: nothing is written to the
// effective JSON, so that every scene without it keeps its hash.
std::optional<Perturbation> read_perturbation(const JsonReader& p) {
  if (!p.has("perturbation")) return std::nullopt;
  const JsonReader o = p.object("perturbation", {"displacement", "seed"},
                                "a perturbation {\"displacement\": m, \"seed\": integer}");
  Perturbation q;
  q.displacement = o.number("displacement", NumberRule::interval(0.0, true, kMaxPerturbation, false), "m");
  q.seed = o.uint64_or("seed", q.seed);
  return q;
}

// A scene that continues another one (`start`) takes its disks from that scene's state: its particles block
// may only perturb them; disks of its own would be ignored, so they are refused (at /particles, naming the key).
void read_continued_particles(const JsonReader& r, Scene& s) {
  const JsonReader p = r.object("particles", {"list", "generator", "from_file", "overlaps", "perturbation"},
                                "an object {\"perturbation\": {...}} (in a scene with /start)");
  const std::string expected = "a particles block holding only \"perturbation\" in a scene with /start (its disks "
                               "come from the scene it starts from), or none";
  for (const char* key : {"list", "generator", "from_file", "overlaps"}) {
    if (p.has(key)) p.fail(expected, std::string("a particles block with \"") + key + "\"");
  }
  if (!p.has("perturbation")) p.fail(expected);
  s.particles.perturbation = read_perturbation(p);
}

// particles: required, except in a scene that continues another one (`start`; read_continued_particles).
void read_particles(const JsonReader& r, Scene& s) {
  if (r.has("start")) {
    if (r.has("particles")) read_continued_particles(r, s);
    return;
  }
  const JsonReader p = r.object("particles", {"list", "generator", "from_file", "overlaps", "perturbation"},
                                "an object with \"list\", \"from_file\" and/or \"generator\"");
  if (!p.has("list") && !p.has("generator") && !p.has("from_file")) {
    p.fail("at least one of \"list\" (explicit disks), \"from_file\" (a state file) or \"generator\" (log-normal "
           "radii)");
  }
  for (JsonReader& e : p.array_or_empty("list")) s.particles.list.push_back(read_particle(e, s.materials));
  if (p.has("from_file")) {
    const JsonReader f = p.object("from_file", kParticleFileKeys,
                                  "a state file {\"file\": \"heap.csv\", \"format\": \"csv\" or \"lammps_dump\", ...}");
    s.particles.file = read_particle_file(f, s.particles.list);
  }
  if (p.has("generator")) {
    const JsonReader g = p.object("generator",
                                  {"region", "count", "median_radius", "sigma", "min_radius", "max_radius", "seed",
                                   "velocity", "boulders", "material"},
                                  "a generator {\"region\", \"count\", \"median_radius\", \"sigma\", ...}");
    s.particles.generator = read_generator(g, s.materials);
  }
  s.particles.overlaps = read_overlap_policy(p);
  s.particles.perturbation = read_perturbation(p);
  check_particle_count(p, s.particles);
}

// A wall's edges and the elements they split into, as build_wall_segments (src/model/wall_segments.cpp) will
// split them: each edge into max(1, ceil(length / element_length - 1e-9)) elements. In double, before
// anything is split, so that no count can overflow or take time.
struct WallSplit {
  double length = 0.0;    // m, all edges
  double elements = 0.0;
};

WallSplit wall_split(const Wall& w) {
  WallSplit split;
  const std::size_t n = w.points.size();
  const std::size_t edges = w.closed ? n : n - 1;
  for (std::size_t e = 0; e < edges; ++e) {
    const Vec2d a = w.points[e], b = w.points[(e + 1) % n];
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    split.length += len;
    split.elements += edge_elements(len, w.element_length);
  }
  return split;
}

// The scene's walls split into at most kMaxWallElements elements; `total` counts them up to this wall.
void check_wall_elements(const JsonReader& w, const Wall& wall, double& total) {
  const WallSplit split = wall_split(wall);
  total += split.elements;
  if (total <= kMaxWallElements) return;
  const JsonReader el = w.child("element_length");
  const std::string what = el.is_missing() ? "nothing (the default " + format_number(wall.element_length) + " m"
                                           : JsonReader::show(el.value()) + " (m";
  el.fail("an element length that splits the scene's walls into at most " + format_number(kMaxWallElements) +
              " elements (each edge into ceil(length / element_length)): raise element_length or check the points",
          what + ": this wall's " + format_number(split.length) + " m of edges make " + format_number(split.elements) +
              " elements, " + format_number(total) + " in the scene up to it)");
}

std::vector<Wall> read_geometry(const JsonReader& r, const std::vector<std::string>& materials) {
  const JsonReader g = r.object_or_empty("geometry", {"walls"});
  std::vector<Wall> out;
  std::map<std::string, std::size_t> names;
  auto walls = g.array_or_empty("walls");
  double elements = 0.0;
  for (std::size_t i = 0; i < walls.size(); ++i) {
    Wall wall = read_wall(walls[i], materials);
    check_wall_elements(walls[i], wall, elements);
    const auto [it, inserted] = names.emplace(wall.name, i);
    if (!inserted) {
      walls[i].child("name").fail("a wall name not used by another wall",
                                  json_quote(wall.name) + " (already the name of /geometry/walls/" +
                                      std::to_string(it->second) + ")");
    }
    out.push_back(std::move(wall));
  }
  return out;
}

GlobalDamping read_damping(const JsonReader& d) {
  GlobalDamping gd;
  const std::string form = d.string_or("form", "flat");
  if (form != "flat" && form != "mass_proportional") {
    throw SceneError(d.file(), d.key_path("form"), "\"flat\" or \"mass_proportional\"", json_quote(form));
  }
  gd.mass_proportional = form == "mass_proportional";
  gd.translational = d.number_or("translational", 0.0, NumberRule::non_negative(), gd.mass_proportional ? "1/s" : kNs);
  gd.rotational = d.number_or("rotational", 0.0, NumberRule::non_negative(), gd.mass_proportional ? "1/s" : kNms);
  return gd;
}

TimeSettings read_time(const JsonReader& r) {
  const JsonReader t = r.object("time", {"dt", "end", "output_interval", "allow_unstable_dt"},
                                "an object {\"dt\", \"end\", \"output_interval\", \"allow_unstable_dt\"}");
  TimeSettings time;
  time.dt = t.number("dt", NumberRule::positive(), "s");
  time.end = t.number("end", NumberRule::positive(), "s");
  time.output_interval = t.number_or("output_interval", kDefaultOutputInterval, NumberRule::positive(), "s");
  time.allow_unstable_dt = t.boolean_or("allow_unstable_dt", false);
  return time;
}

// integration.scheme: absent = "semi_implicit" (written into the effective JSON, so that the scheme is part of every
// scene's hash: the two give different results).
IntegrationSettings read_integration(const JsonReader& r) {
  const JsonReader block = r.object_or_empty("integration", {"scheme"}, "an object {\"scheme\"}");
  IntegrationSettings out;
  const std::string scheme = block.string_or("scheme", "semi_implicit");
  if (scheme == "lagged") {
    out.scheme = VelocityScheme::lagged;
  } else if (scheme != "semi_implicit") {
    block.child("scheme").fail("\"semi_implicit\" (the velocity at the step, second order) or \"lagged\" (half a "
                               "step behind, first order)");
  }
  return out;
}

StartFrom read_start(const JsonReader& st, const std::string& file) {
  StartFrom sf;
  sf.from = st.string("from", true);
  const JsonReader at = st.child("at");
  if (!at.is_missing() && at.value().is_string()) {
    if (at.as_string() != "end") at.fail("a time >= 0 (s) or \"end\"");
    sf.at_end = true;
  } else {
    sf.at = st.number("at", NumberRule::non_negative(), "s");
  }
  if (st.has("clock")) sf.clock = st.number("clock", NumberRule::non_negative(), "s");
  sf.path = (fs::path(file).parent_path() / fs::path(sf.from)).lexically_normal().string();
  std::error_code ec;
  if (!fs::is_regular_file(sf.path, ec)) {
    st.child("from").fail("an existing scene file (resolved against the directory of this scene file)",
                          json_quote(sf.from) + " -> " + json_quote(sf.path) + " does not exist");
  }
  return sf;
}

StopCondition read_stop(const JsonReader& st) {
  StopCondition sc;
  sc.kinetic_energy_per_particle = st.number("kinetic_energy_per_particle", NumberRule::positive(), "J/m");
  sc.after = st.number_or("after", 0.0, NumberRule::non_negative(), "s");
  return sc;
}

AnalysisSettings read_analysis(const JsonReader& a) {
  AnalysisSettings an;
  an.bed = a.string("bed", true);
  an.flow_direction = unit_vector(a, "flow_direction", an.flow_direction);
  if (a.has("profiles")) {
    const JsonReader p = a.object("profiles", {"times", "half_width", "layers", "min_layer_count", "section"});
    an.profile_times = increasing_times(p, "times");
    an.profile_half_width = p.number_or("half_width", an.profile_half_width, NumberRule::positive(), "m");
    an.profile_layers = static_cast<int>(p.integer_or("layers", an.profile_layers, IntRule::int_at_least(1)));
    an.profile_min_layer_count =
        static_cast<int>(p.integer_or("min_layer_count", an.profile_min_layer_count, IntRule::int_at_least(1)));
    if (p.has("section")) an.profile_section = p.number("section", NumberRule::any(), "m");
  }
  if (a.has("fields")) {
    const JsonReader f = a.object("fields", {"times"});
    an.field_times = increasing_times(f, "times");
  }
  if (a.has("plain_start")) an.plain_start = a.number("plain_start", NumberRule::any(), "m");
  an.deposit_velocity = a.number_or("deposit_velocity", an.deposit_velocity, NumberRule::positive(), "m/s");
  an.head_count = static_cast<int>(a.integer_or("head_count", an.head_count, IntRule::int_at_least(2)));
  an.radius_class_width = a.number_or("radius_class_width", an.radius_class_width, NumberRule::positive(), "m");
  an.wall_alpha = a.number_or("wall_alpha", an.wall_alpha, NumberRule::positive());
  an.wall_dense_fraction = a.number_or("wall_dense_fraction", an.wall_dense_fraction, NumberRule::interval(0.0, true, 1.0, true));
  return an;
}

Domain read_domain(const JsonReader& d) {
  Domain dom;
  dom.min = d.vec2("min", point_rule(), "m");
  dom.max = d.vec2("max", point_rule(), "m");
  if (!(dom.max.x > dom.min.x && dom.max.y > dom.min.y)) {
    d.child("max").fail("a point [x, y] greater than domain.min = " + show_vec(dom.min) + " in both components (m)");
  }
  return dom;
}

WatchdogSettings read_watchdog(const JsonReader& r) {
  const JsonReader w = r.object_or_empty("watchdog", {"max_overlap_ratio", "energy_tolerance", "check_every"});
  const WatchdogSettings d;
  WatchdogSettings out;
  out.max_overlap_ratio = w.number_or("max_overlap_ratio", d.max_overlap_ratio,
                                      NumberRule::interval(0.0, true, 2.0, false), "overlap / smaller radius");
  out.energy_tolerance = w.number_or("energy_tolerance", d.energy_tolerance, NumberRule::positive());
  out.check_every = static_cast<int>(w.integer_or("check_every", d.check_every, IntRule::int_at_least(1)));
  return out;
}

// `checkpoint_paths` receives the JSON path of each checkpoint time, for the cross-field check.
OutputSettings read_output(const JsonReader& r, double output_interval, std::vector<std::string>& checkpoint_paths) {
  const OutputSettings defaults;
  OutputSettings out;
  const JsonReader o = r.object_or_empty("output", kOutputKeys);
  if (o.has("frames")) out.frames = read_frame_settings(o);
  if (o.has("vtk")) out.vtk = read_vtk_settings(o, output_interval);
  out.series = o.boolean_or("series", defaults.series);
  double prev = 0.0;
  bool first = true;
  for (const JsonReader& c : o.array_or_empty("checkpoints")) {
    const double t =
        c.as_number(first ? NumberRule::positive() : NumberRule::greater_than(prev, "the previous checkpoint"), "s");
    out.checkpoints.push_back(t);
    checkpoint_paths.push_back(c.path());
    prev = t;
    first = false;
  }
  out.checkpoint_every = o.number_or("checkpoint_every", defaults.checkpoint_every, NumberRule::non_negative(),
                                     "s of wall time (0: no rolling checkpoint)");
  out.front_direction = unit_vector(o, "front_direction", defaults.front_direction);
  return out;
}

// ---- rules between fields, checked once every field has been read ----

void check_output_interval(const json& root, const std::string& file, const Scene& s) {
  if (s.output.vtk && s.output.vtk->interval < s.time.dt && root.at("output").at("vtk").contains("interval")) {
    throw SceneError(file, "/output/vtk/interval", "a number >= time.dt = " + format_number(s.time.dt) + " (s)",
                     JsonReader::show(root.at("output").at("vtk").at("interval")));
  }
  if (s.time.output_interval >= s.time.dt) return;
  const std::string expected = "a number >= time.dt = " + format_number(s.time.dt) + " (s)";
  const bool given = root.at("time").contains("output_interval");
  throw SceneError(file, "/time/output_interval", expected,
                   given ? JsonReader::show(root.at("time").at("output_interval"))
                         : "nothing (the default " + format_number(kDefaultOutputInterval) + " is less than time.dt)");
}

void check_bed(const std::string& file, const Scene& s) {
  if (!s.analysis) return;
  for (const Wall& w : s.walls) {
    if (w.name == s.analysis->bed) return;
  }
  std::string names;
  for (const Wall& w : s.walls) names += (names.empty() ? "" : ", ") + json_quote(w.name);
  throw SceneError(file, "/analysis/bed", "the name of a wall of /geometry/walls (" + names + ")",
                   json_quote(s.analysis->bed));
}

void check_times(const json& root, const std::string& file, const Scene& s,
                 const std::vector<std::string>& checkpoint_paths) {
  const std::string before_end = "a number >= 0 and < time.end = " + format_number(s.time.end) + " (s)";
  if (s.start && s.start->clock && !(*s.start->clock < s.time.end)) {
    throw SceneError(file, "/start/clock", before_end, JsonReader::show(root.at("start").at("clock")));
  }
  if (s.start && !s.start->at_end && !s.start->clock && !(s.start->at < s.time.end)) {
    throw SceneError(file, "/start/at", before_end, JsonReader::show(root.at("start").at("at")));
  }
  for (std::size_t i = 0; i < s.output.checkpoints.size(); ++i) {
    if (s.output.checkpoints[i] > s.time.end) {
      throw SceneError(file, checkpoint_paths[i], "a number > 0 and <= time.end = " + format_number(s.time.end) + " (s)",
                       JsonReader::show(root.at("output").at("checkpoints").at(i)));
    }
  }
}

// "overlap with /particles/list/J by D m (centre distance C m, radii A + B m)", with `ratio` after D when given
// (a disk of particles.from_file is named "heap.csv line N" instead).
std::string show_overlap(const Scene& s, const ListOverlap& hit, std::optional<double> ratio = std::nullopt) {
  const ParticleSpec& a = s.particles.list[hit.k];
  const ParticleSpec& b = s.particles.list[hit.j];
  return "overlap with " + s.particles.listed_disk(hit.j) + " by " + format_number(hit.overlap) + " m" +
         (ratio ? " = " + format_number(*ratio) + " of the smaller radius" : std::string()) + " (centre distance " +
         format_number(hit.distance) + " m, radii " + format_number(a.radius) + " + " + format_number(b.radius) + " m)";
}

// The JSON path an overlap of list entry `k` is reported at: its own, or /particles/from_file for a file's disk.
std::string overlap_path(const Scene& s, std::size_t k) {
  const bool in_file = s.particles.file && k >= s.particles.file->first;
  return in_file ? "/particles/from_file" : "/particles/list/" + std::to_string(k);
}

// "refuse" with a disk of particles.from_file among the overlaps: a heap settled by another code overlaps a
// little everywhere, so the error counts the overlapping pairs and points to "accept".
[[noreturn]] void refuse_file_overlaps(const std::string& file, const Scene& s, const ListOverlap& hit) {
  const ListOverlaps all = list_overlaps(s.particles.list, kMaxAcceptedOverlapRatio);
  const std::string pairs = (all.beyond_limit ? "at least " : "") + std::to_string(std::max<std::size_t>(all.pairs, 1));
  throw SceneError(file, overlap_path(s, hit.k),
                   "disks that do not overlap (particles.overlaps \"refuse\", the default); a heap settled by another "
                   "code overlaps a little everywhere: set \"particles.overlaps\": \"accept\" to load its overlaps",
                   pairs + " overlapping pairs, the first " + s.particles.listed_disk(hit.k) + ": " + show_overlap(s, hit));
}

// particles.overlaps "refuse": no overlap at all; "accept": none beyond the watchdog's limit, which would stop
// the run at its first look, nor beyond kMaxAcceptedOverlapRatio.
void check_list_overlaps(const std::string& file, const Scene& s) {
  if (s.particles.overlaps == OverlapPolicy::refuse) {
    const auto hit = first_overlap(s.particles.list);
    if (!hit) return;
    if (s.particles.file && hit->k >= s.particles.file->first) refuse_file_overlaps(file, s, *hit);
    throw SceneError(file, overlap_path(s, hit->k), "a disk that does not overlap any other listed disk",
                     show_overlap(s, *hit));
  }
  const double limit = std::min(s.watchdog.max_overlap_ratio, kMaxAcceptedOverlapRatio);
  const ListOverlaps o = list_overlaps(s.particles.list, limit);
  if (!o.beyond_limit) return;
  const std::string why = s.watchdog.max_overlap_ratio <= kMaxAcceptedOverlapRatio
                              ? " (/watchdog/max_overlap_ratio: the watchdog would stop the run at its first check)"
                              : " (closer centres leave the contact normal undefined)";
  const bool in_file = s.particles.file && o.largest->k >= s.particles.file->first;
  throw SceneError(file, overlap_path(s, o.largest->k),
                   (in_file ? "for " + s.particles.listed_disk(o.largest->k) + ", " : std::string()) +
                       "an overlap with any other listed disk of at most " + format_number(limit) +
                       " of the smaller radius" + why,
                   show_overlap(s, *o.largest, o.largest_ratio));
}

// The effective scene as canonical JSON, and the same without what does not change the results (its
// identity, which the scene hash is computed from).
// particles.overlaps "refuse" (the default) is left out, given or not, so that it never changes the hash of a scene.
void record_effective_json(json effective, Scene& s) {
  const auto particles = effective.find("particles");
  if (particles != effective.end() && particles->is_object() && particles->value("overlaps", "") == "refuse") {
    particles->erase("overlaps");
  }
  // The file's content, so that a changed file makes another scene (another hash, another cache key).
  if (s.particles.file) effective["particles"]["from_file"]["content_fnv1a64"] = s.particles.file->content_hash;
  s.canonical_json = effective.dump(-1, ' ', false, json::error_handler_t::replace);
  json identity = effective;
  if (identity.contains("output") && identity["output"].is_object()) identity["output"].erase("checkpoint_every");
  identity.erase("lesson");  // words and a measure: no result depends on them
  s.identity_json = identity.dump(-1, ' ', false, json::error_handler_t::replace);
}

Scene build_scene(const json& root, const std::string& file) {
  Scene s;
  s.file = file;
  json effective = json::object();
  JsonReader r(root, file, "", &effective);
  r.expect_object({"name", "description", "gravity", "material", "particles", "geometry", "contact", "water",
                   "damping", "time", "integration", "start", "stop", "domain", "watchdog", "output", "analysis",
                   "lesson"},
                  "a JSON object at the top level");
  read_identity(r, file, s);
  // Ahead of the particles and walls that name them (read_contact reads them again, into the effective JSON).
  s.materials = read_material_names(root, file);
  read_particles(r, s);
  s.walls = read_geometry(r, s.materials);
  read_contact(r, s);
  if (r.has("water")) {
    s.water = read_water(r.object("water", {"density", "drag_coefficients", "gap"},
                                  "an object {\"density\", \"drag_coefficients\", \"gap\"}"));
  }
  if (r.has("damping")) s.damping = read_damping(r.object("damping", {"translational", "rotational", "form"}));
  s.time = read_time(r);
  s.integration = read_integration(r);
  if (r.has("start")) {
    s.start = read_start(r.object("start", {"from", "at", "clock"},
                                  "an object {\"from\": \"scene.json\", \"at\": t or \"end\", \"clock\": t}"),
                         file);
  }
  if (r.has("stop")) {
    s.stop = read_stop(r.object("stop", {"kinetic_energy_per_particle", "after"},
                                "an object {\"kinetic_energy_per_particle\": J/m, \"after\": t}"));
  }
  if (r.has("analysis")) {
    s.analysis = read_analysis(r.object("analysis",
                                        {"bed", "flow_direction", "profiles", "fields", "plain_start", "deposit_velocity",
                                         "head_count", "radius_class_width", "wall_alpha", "wall_dense_fraction"},
                                        "an object {\"bed\": wall name, ...}"));
  }
  if (r.has("lesson")) s.lesson = read_lesson(r);
  if (r.has("domain")) s.domain = read_domain(r.object("domain", {"min", "max"}, "an object {\"min\": [x, y], \"max\": [x, y]}"));
  s.watchdog = read_watchdog(r);
  std::vector<std::string> checkpoint_paths;
  s.output = read_output(r, s.time.output_interval, checkpoint_paths);

  check_output_interval(root, file, s);
  check_bed(file, s);
  check_times(root, file, s, checkpoint_paths);
  check_list_overlaps(file, s);
  record_effective_json(effective, s);
  return s;
}

}  // namespace

Scene load_scene_text(const std::string& json_text, const std::string& file, const std::vector<Override>& overrides) {
  json root = parse_scene_json(json_text, file);
  if (!root.is_object()) {
    throw SceneError(file, "", "a JSON object {...} at the top level", JsonReader::show(root));
  }
  for (const Override& o : overrides) apply_override(root, o, file);
  return build_scene(root, file);
}

Scene load_scene(const std::string& file, const std::vector<Override>& overrides) {
  std::error_code ec;
  const fs::file_status st = fs::status(file, ec);
  if (!fs::exists(st)) throw SceneError(file, "", "a readable JSON scene file", "no such file");
  if (fs::is_directory(st)) throw SceneError(file, "", "a readable JSON scene file", "a directory");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw SceneError(file, "", "a readable JSON scene file", "a file that cannot be opened");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw SceneError(file, "", "a readable JSON scene file", "a read error");
  return load_scene_text(text.str(), file, overrides);
}

FrameSettings frame_settings_from_json(const nlohmann::json& output, const std::string& file) {
  JsonReader o(output, file, "/output");
  o.expect_object(kOutputKeys);
  return read_frame_settings(o);
}

}  // namespace debrisbox
