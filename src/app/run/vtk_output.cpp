#include "app/run/vtk_output.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "io/atomic_file.h"

namespace debrisbox {

namespace fs = std::filesystem;

namespace {

constexpr const char* kCollection = "run.pvd";
enum Part { kDisks = 0, kWalls = 1, kContacts = 2 };

VtkArray scalar(const char* name, bool integer, std::size_t n) {
  VtkArray a{name, 1, integer, {}};
  a.values.reserve(n);
  return a;
}

VtkArray vector3(const char* name, std::size_t n) {
  VtkArray a{name, 3, false, {}};
  a.values.reserve(3 * n);
  return a;
}

}  // namespace

VtkPolyData vtk_disks(const Simulation& sim, const RadiusClasses& classes, const std::vector<std::int32_t>& touching) {
  const ParticleState& s = sim.state();
  const std::size_t n = static_cast<std::size_t>(std::count(s.alive.begin(), s.alive.end(), std::uint8_t{1}));
  VtkPolyData d;
  d.time = sim.time();
  VtkArray radius = scalar("radius", false, n), velocity = vector3("velocity", n);
  VtkArray omega = scalar("angular_velocity", false, n), id = scalar("id", true, n);
  VtkArray cls = scalar("radius_class", true, n), fixed = scalar("fixed", true, n);
  VtkArray contacts = scalar("contacts", true, n);
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!s.alive[i]) continue;
    d.x.push_back(s.x[i]);
    d.y.push_back(s.y[i]);
    radius.values.push_back(s.radius[i]);
    velocity.values.insert(velocity.values.end(), {s.vx[i], s.vy[i], 0.0});
    omega.values.push_back(s.omega[i]);
    id.values.push_back(static_cast<double>(i));
    cls.values.push_back(classes.classify(s.radius[i]));
    fixed.values.push_back(s.fixed[i]);
    contacts.values.push_back(touching[i]);
  }
  d.point_data = {std::move(radius), std::move(velocity), std::move(omega), std::move(id),
                  std::move(cls),    std::move(fixed),    std::move(contacts)};
  return d;
}

// One line per wall element. Its load, on recording walls (0 elsewhere): the force the disks put on it in the
// last step (N/m), and that force along the element's open-side normal (pushing positive: -F . n, n pointing to
// where the disks belong, to the left of a thin wall) and along its direction.
VtkPolyData vtk_walls(const Simulation& sim) {
  const std::vector<WallSegment>& segs = sim.segments();
  const std::size_t n = segs.size();
  VtkPolyData d;
  d.time = sim.time();
  VtkArray wall = scalar("wall", true, n), records = scalar("records_forces", true, n), force = vector3("force", n);
  VtkArray normal = scalar("normal_force", false, n), tangential = scalar("tangential_force", false, n);
  for (std::size_t k = 0; k < n; ++k) {
    const WallSegment& s = segs[k];
    const auto first = static_cast<std::int64_t>(d.x.size());
    d.x.insert(d.x.end(), {s.ax, s.bx()});
    d.y.insert(d.y.end(), {s.ay, s.by()});
    d.lines.push_back({first, first + 1});
    const double fx = sim.segment_force_x()[k], fy = sim.segment_force_y()[k];
    const double side = s.open < 0 ? -1.0 : 1.0;
    wall.values.push_back(s.wall);
    records.values.push_back(s.records ? 1 : 0);
    force.values.insert(force.values.end(), {fx, fy, 0.0});
    normal.values.push_back(0.0 - side * (-fx * s.uy + fy * s.ux));  // 0.0 - : no -0 on unloaded elements
    tangential.values.push_back(fx * s.ux + fy * s.uy);
  }
  d.cell_data = {std::move(wall), std::move(records), std::move(force), std::move(normal), std::move(tangential)};
  return d;
}

// The touching pairs as lines between their centres; the points are the disks that have a contact.
VtkPolyData vtk_contacts(const Simulation& sim, const ContactNetwork& network) {
  const ParticleState& s = sim.state();
  VtkPolyData d;
  d.time = sim.time();
  std::vector<std::int64_t> point(s.size(), -1);
  const auto point_of = [&](std::int32_t i) {
    const auto k = static_cast<std::size_t>(i);
    if (point[k] < 0) {
      point[k] = static_cast<std::int64_t>(d.x.size());
      d.x.push_back(s.x[k]);
      d.y.push_back(s.y[k]);
    }
    return point[k];
  };
  VtkArray force = scalar("normal_force", false, network.links.size());
  VtkArray first = scalar("i", true, network.links.size()), second = scalar("j", true, network.links.size());
  for (const ContactLink& c : network.links) {
    d.lines.push_back({point_of(c.i), point_of(c.j)});
    force.values.push_back(c.normal_force);
    first.values.push_back(c.i);
    second.values.push_back(c.j);
  }
  d.cell_data = {std::move(force), std::move(first), std::move(second)};
  return d;
}

VtkOutput::VtkOutput(const Scene& scene, fs::path out_dir, RadiusClasses classes, std::string provenance,
                     fs::path resumed_from)
    : dir_(out_dir / "vtk"),
      resumed_from_(std::move(resumed_from)),
      provenance_(std::move(provenance)),
      classes_(std::move(classes)),
      every_(std::max<std::int64_t>(1, std::llround(scene.output.vtk->interval / scene.time.dt))),
      contacts_(scene.output.vtk->contacts),
      walls_(!scene.walls.empty()) {
  walls_comment_ = provenance_ + "; wall index:";
  for (std::size_t w = 0; w < scene.walls.size(); ++w) {
    walls_comment_ += " " + std::to_string(w) + " = " + scene.walls[w].name;
    wall_forces_ = wall_forces_ || scene.walls[w].record_forces;
  }
}

std::string VtkOutput::file_name(const char* part, std::size_t index) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%s_%05zu.vtp", part, index);
  return buf;
}

std::string VtkOutput::walls_file(std::size_t index) const {
  return wall_forces_ ? file_name("walls", index) : std::string("walls.vtp");
}

void VtkOutput::write_vtp(const std::string& file, const VtkPolyData& data) const {
  AtomicFileWriter out(dir_ / file);
  out.write(vtk_polydata_xml(data, file.rfind("walls", 0) == 0 ? walls_comment_ : provenance_));
  out.commit(false);  // made durable together at the next checkpoint (write_files)
}

void VtkOutput::write_time(const Simulation& sim) {
  const std::size_t index = times_.size();
  const ContactNetwork network = measure_contact_network(sim, contacts_);
  write_vtp(file_name("disks", index), vtk_disks(sim, classes_, network.touching));
  if (walls_ && (wall_forces_ || index == 0)) write_vtp(walls_file(index), vtk_walls(sim));
  if (contacts_) write_vtp(file_name("contacts", index), vtk_contacts(sim, network));
  times_.push_back(sim.time());
  write_collection();
}

std::vector<PvdEntry> VtkOutput::collection() const {
  std::vector<PvdEntry> entries;
  for (std::size_t k = 0; k < times_.size(); ++k) {
    entries.push_back({times_[k], kDisks, file_name("disks", k)});
    if (walls_) entries.push_back({times_[k], kWalls, walls_file(k)});
    if (contacts_) entries.push_back({times_[k], kContacts, file_name("contacts", k)});
  }
  return entries;
}

void VtkOutput::write_collection() const {
  AtomicFileWriter out(dir_ / kCollection);
  out.write(pvd_collection_xml(collection(), provenance_));
  out.commit(false);
}

void VtkOutput::write_files(const Simulation&, Stage stage) {
  if (stage == Stage::end) {
    write_collection();  // a run resumed from its final checkpoint writes it again too
    remove_stale_files();
  }
  if (!times_.empty()) flush_file_system(dir_);
}

// What an earlier run into the same folder left and this one does not list: files numbered past its last
// time, and parts it does not write.
void VtkOutput::remove_stale_files() const {
  std::error_code ec;
  const std::size_t n = times_.size();
  const std::pair<const char*, std::size_t> parts[] = {
      {"disks", n}, {"walls", walls_ && wall_forces_ ? n : 0}, {"contacts", contacts_ ? n : 0}};
  for (const auto& [part, first] : parts) {
    for (std::size_t k = first; fs::remove(dir_ / file_name(part, k), ec); ++k) {
    }
  }
  if (wall_forces_ || !walls_) fs::remove(dir_ / "walls.vtp", ec);
}

void VtkOutput::summarise(const Simulation&, nlohmann::json& summary, nlohmann::json&) const {
  summary["vtk"] = {{"collection", "vtk/" + std::string(kCollection)}, {"times", times_.size()}, {"contacts", contacts_}};
}

void VtkOutput::save(BinaryWriter& out) const {
  out.u64(times_.size());
  for (double t : times_) out.f64(t);
}

void VtkOutput::restore(BinaryReader& in) {
  const std::uint64_t n = in.u64();
  if (n > in.remaining() / 8) throw std::runtime_error("vtk: corrupt time count");
  times_.resize(static_cast<std::size_t>(n));
  for (double& t : times_) t = in.f64();
  copy_earlier_files();
}

// A run resumed from another folder's checkpoint receives that run's files up to the checkpoint.
void VtkOutput::copy_earlier_files() const {
  if (resumed_from_.empty()) return;
  const fs::path from = resumed_from_ / "vtk";
  std::error_code ec;
  if (fs::equivalent(from, dir_, ec)) return;
  for (const PvdEntry& e : collection()) {
    AtomicFileWriter out(dir_ / e.file);
    out.write(read_file(from / e.file));
    out.commit(false);
  }
}

}  // namespace debrisbox
