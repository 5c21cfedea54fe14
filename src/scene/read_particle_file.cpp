#include "scene/read_particle_file.h"

#include <filesystem>
#include <set>
#include <stdexcept>

#include "common/format.h"
#include "common/scene_error.h"
#include "io/atomic_file.h"
#include "io/content_hash.h"
#include "io/states/lammps_dump.h"
#include "io/states/state_csv.h"
#include "scene/input_limits.h"

namespace debrisbox {

namespace {

namespace fs = std::filesystem;

// The names of a format's columns, for the messages about the scene's limits.
struct Columns {
  const char* x;
  const char* y;
  const char* radius;
  const char* velocity;
};

constexpr Columns kCsvColumns = {"x", "y", "r", "vx\", \"vy"};
constexpr Columns kLammpsColumns = {"x", "y", "radius", "vx\", \"vy"};

// The disk within the scene's limits of points, radii and speeds; SceneError at its line and column.
ParticleSpec checked_spec(const StateDisk& d, Vec2d offset, const Columns& cols, const std::string& file) {
  ParticleSpec p;
  p.position = Vec2d{d.x + offset.x, d.y + offset.y};
  p.radius = d.radius;
  p.velocity = Vec2d{d.vx, d.vy};
  p.angular_velocity = d.omega;
  p.fixed = d.fixed;
  const VectorRule points = VectorRule::point_within(kMaxCoordinate);
  if (!points.accepts(p.position)) {
    const std::string where = "line " + std::to_string(d.line) + ", columns \"" + cols.x + "\", \"" + cols.y + "\"";
    throw SceneError(file, where, points.describe() + " (after the offset)",
                     "[" + format_number(p.position.x) + ", " + format_number(p.position.y) + "] (" +
                         points.describe_found(p.position) + ")");
  }
  const NumberRule radii = NumberRule::interval(kMinRadius, false, kMaxRadius, false);
  if (!radii.accepts(p.radius)) {
    throw SceneError(file, cell_where(d.line, cols.radius), radii.describe("m"), format_number(p.radius));
  }
  const VectorRule speeds = VectorRule::speed_at_most(kMaxSpeed);
  if (!speeds.accepts(p.velocity)) {
    throw SceneError(file, "line " + std::to_string(d.line) + ", columns \"" + cols.velocity + "\"", speeds.describe(),
                     "[" + format_number(d.vx) + ", " + format_number(d.vy) + "] (" + speeds.describe_found(p.velocity) + ")");
  }
  return p;
}

std::set<std::int64_t> read_fixed_types(const JsonReader& f, const std::string& format) {
  std::set<std::int64_t> types;
  if (!f.has("fixed_types")) return types;
  if (format != "lammps_dump") {
    f.child("fixed_types").fail("no \"fixed_types\" with \"format\": \"csv\" (its \"fixed\" column says which disks are fixed)");
  }
  for (const JsonReader& t : f.array("fixed_types", 0, "an array of LAMMPS atom types (integers >= 1)")) {
    types.insert(t.as_integer(IntRule::int_at_least(1)));
  }
  return types;
}

std::string read_bytes(const JsonReader& f, const ParticleFile& pf) {
  std::error_code ec;
  if (!fs::is_regular_file(pf.path, ec)) {
    f.child("file").fail("an existing state file (resolved against the directory of this scene file)",
                         json_quote(pf.from) + " -> " + json_quote(pf.path) + " does not exist");
  }
  try {
    return read_file(pf.path);
  } catch (const std::runtime_error& e) {
    f.child("file").fail("a readable state file", e.what());
  }
}

}  // namespace

ParticleFile read_particle_file(const JsonReader& f, std::vector<ParticleSpec>& list) {
  ParticleFile pf;
  pf.from = f.string("file", true);
  pf.path = (fs::path(f.file()).parent_path() / fs::path(pf.from)).lexically_normal().string();
  pf.format = f.string("format");
  if (pf.format != "csv" && pf.format != "lammps_dump") {
    f.child("format").fail("\"csv\" (debrisbox export csv) or \"lammps_dump\" (LAMMPS dump custom)");
  }
  const std::set<std::int64_t> fixed_types = read_fixed_types(f, pf.format);
  const Vec2d offset = f.vec2_or("offset", {0.0, 0.0}, VectorRule::point_within(kMaxCoordinate), "m");
  const std::string bytes = read_bytes(f, pf);
  pf.content_hash = hex16(fnv1a64(bytes));
  const bool csv = pf.format == "csv";
  const std::vector<StateDisk> disks =
      csv ? parse_state_csv(bytes, pf.path) : parse_lammps_dump(bytes, pf.path, fixed_types);
  pf.first = list.size();
  for (const StateDisk& d : disks) {
    list.push_back(checked_spec(d, offset, csv ? kCsvColumns : kLammpsColumns, pf.path));
    pf.lines.push_back(d.line);
  }
  return pf;
}

}  // namespace debrisbox
