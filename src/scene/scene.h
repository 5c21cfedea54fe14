// A validated scene: plain data, SI units, no Box2D and no JSON types.
// load_scene() (load_scene.h) builds it from a file; every field here has been range-checked.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/vec2.h"

namespace debrisbox {

// A material as particles, walls and contact pairs name it: 1 + its index in Scene::materials (the scene's
// contact.materials), 0 for none (the contact's default class, contact.particle_particle or particle_wall).
using MaterialRow = std::uint8_t;

// One disk given explicitly (scene `particles.list[k]`).
struct ParticleSpec {
  Vec2d position;          // m
  double radius = 0.0;     // m
  Vec2d velocity;          // m/s
  double angular_velocity = 0.0;  // rad/s, counter-clockwise positive
  bool fixed = false;      // immobile disk (e.g. a rough bed built of disks)
  MaterialRow material = 0;
};

// Seeded log-normal radii, ln r ~ N(ln median, sigma^2), redrawn outside [min_radius, max_radius],
// plus `boulder_count` disks of `boulder_radius`, placed without overlap inside the region.
struct LogNormalGenerator {
  Vec2d region_min;        // m
  Vec2d region_max;        // m
  int count = 0;           // log-normal disks (boulders not included)
  double median_radius = 0.0;  // m
  double sigma = 0.0;      // standard deviation of ln r (dimensionless)
  double min_radius = 0.0;     // m
  double max_radius = 0.0;     // m
  std::uint64_t seed = 1;
  int boulder_count = 0;
  double boulder_radius = 0.0;  // m
  Vec2d velocity;          // m/s, given to every generated disk
  MaterialRow material = 0;          // of the log-normal disks
  MaterialRow boulder_material = 0;  // of the boulders
};

// What the loader does with listed disks that overlap (scene `particles.overlaps`): refuse them (the default),
// or accept overlaps up to what the law means (a heap settled by another code; docs/scene-format.md).
enum class OverlapPolicy { refuse, accept };

// Every mobile disk of the start state moved by `displacement` in a direction of its own, drawn from a generator
// seeded with `seed` (scene `particles.perturbation`): the same assembly but for a nudge far below any grain's
// size, so that two runs differ by chaos alone (`debrisbox verify`; model/perturbation.h).
struct Perturbation {
  double displacement = 0.0;  // m
  std::uint64_t seed = 1;
};

// The disks read from a state file (scene `particles.from_file`, scene/read_particle_file.h): entries
// first .. first + lines.size() - 1 of ParticleSource::list, in the order of the file's ids.
struct ParticleFile {
  std::string from;          // path as written in the scene
  std::string path;          // resolved against the directory of the scene file
  std::string format;        // "csv" or "lammps_dump"
  std::size_t first = 0;     // index in ParticleSource::list of its first disk
  std::vector<std::size_t> lines;  // the line of the file each of its disks was read from
  std::string content_hash;  // hex16 of fnv1a64 of the file's bytes: part of the scene's identity
};

struct ParticleSource {
  std::vector<ParticleSpec> list;             // ids 0 .. list.size()-1: particles.list, then the file's disks
  std::optional<ParticleFile> file;           // particles.from_file
  std::optional<LogNormalGenerator> generator;  // ids after the list
  OverlapPolicy overlaps = OverlapPolicy::refuse;
  // Applied to the listed and generated disks, or (in a scene with `start`) to the state taken over.
  std::optional<Perturbation> perturbation;

  // How messages name list entry `k`: "/particles/list/K", or for a disk of the file "heap.csv line N".
  std::string listed_disk(std::size_t k) const {
    if (file && k >= file->first) return file->from + " line " + std::to_string(file->lines.at(k - file->first));
    return "/particles/list/" + std::to_string(k);
  }
};

// A named polyline of wall elements. Each polyline edge is split into equal elements no longer
// than `element_length`; every element is one wall segment of the simulation.
struct Wall {
  std::string name;
  std::vector<Vec2d> points;   // at least 2
  bool closed = false;         // join the last point back to the first
  bool record_forces = false;  // keep the force on every element (wall probe)
  double element_length = 1.0; // m
  // Which side of the polyline (walking from its first point to its last) is solid ground: none for a thin
  // wall (a dam), which a disk must never cross; right or left for a bed or a box, whose solid side pushes
  // back a disk whose centre got behind its face, as a thick wall would, instead of letting it through.
  enum class Solid { none, left, right };
  Solid solid_side = Solid::none;
  MaterialRow material = 0;
};

// Elements an edge of `length` m splits into: max(1, ceil(length / element_length - 1e-9)), in double so that
// no count overflows. The one formula for the loader's limit and for build_wall_segments.
inline double edge_elements(double length, double element_length) {
  return std::max(1.0, std::ceil(length / element_length - 1e-9));
}

// One interaction class (particle-particle or particle-wall).
// Damping is given either as dashpot coefficients or as a restitution coefficient; never both.
struct InteractionClass {
  enum class Damping { coefficients, restitution };
  double kn = 0.0;    // N/m (per metre of depth)
  double ks = 0.0;    // N/m
  double mu = 0.0;    // Coulomb friction coefficient
  double rolling_resistance = 0.0;  // mu_r, rolling-resistance coefficient; 0 (absent): the paper's law
  Damping damping = Damping::coefficients;
  double eta_n = 0.0;  // N·s/m, when damping == coefficients
  double eta_s = 0.0;  // N·s/m, when damping == coefficients
  double restitution = 0.0;  // (0, 1], when damping == restitution
};

// The law between two materials (scene `contact.pairs[k]`), in place of the default class for the contacts
// they join: particles of materials a and b, and a particle of one against a wall of the other. Order does not
// matter; a == b is the law among particles of one material.
struct MaterialPair {
  MaterialRow a = 0, b = 0;  // both > 0
  InteractionClass law;
};

// Drag coefficient for radii below `below_radius` (the last class has below_radius = +inf).
struct DragClass {
  double below_radius = 0.0;  // m
  double cd = 0.0;
};

// Water between the grains (paper eqs. 3-4). Absent block = no drag computed at all.
struct Water {
  double density = 0.0;           // kg/m^3 (rho_w)
  std::vector<DragClass> drag;    // sorted by below_radius, last one unbounded
  double gap = 0.0;               // m, film thickness across which drag still acts (0 = contact only)
};

// Global damping (paper eqs. 1-2): F = -translational * v, M = -rotational * omega ("flat": the same C_i, D_i for
// every disk), or in Cundall's mass-proportional form F = -translational * m v, M = -rotational * I omega (every disk
// slowed at the same rate, whatever its size).
struct GlobalDamping {
  double translational = 0.0;  // N·s/m (flat) or 1/s (mass_proportional)
  double rotational = 0.0;     // N·m·s (flat) or 1/s (mass_proportional)
  bool mass_proportional = false;
};

struct TimeSettings {
  double dt = 0.0;               // s
  double end = 0.0;              // s, simulated time at which the run stops
  double output_interval = 0.0;  // s, one series row (and watchdog snapshot) per interval
  bool allow_unstable_dt = false;  // skip the critical-step refusal (for testing the watchdog only)
};

// Where the velocity-dependent terms (the dashpots, the Coulomb slip's trial force, the water drag) take the
// velocity at the step time t, which the leapfrog does not hold: it holds v(t - dt/2), the velocity the disks
// moved with (sim/simulation.h, "The velocity at the step"; docs/model.md, "The velocity at the step").
//   semi_implicit  each contact's own spring-dashpot at the mean of the velocities before and after the step,
//                  the other forces on its disks as at the last step: second order (the default)
//   lagged         v(t - dt/2): first order, as the paper's code of 1990 and LAMMPS's granular styles have it
enum class VelocityScheme { semi_implicit, lagged };
struct IntegrationSettings {
  VelocityScheme scheme = VelocityScheme::semi_implicit;
};

// Continue another scene's state at time `at` (or at its end), with this scene's own geometry and model.
struct StartFrom {
  std::string from;   // path as written in the scene
  std::string path;   // resolved against the directory of this scene file
  double at = 0.0;    // s; unused when at_end
  bool at_end = false;  // "at": "end": the prerequisite's final state (its /time/end or its /stop)
  std::optional<double> clock;  // s, simulated time given to the start state (default: the prerequisite's time)
};

// Stop before /time/end once the mean kinetic energy per mobile particle has fallen below a threshold
// (checked at output times from `after` on), e.g. the end of a compaction.
struct StopCondition {
  double kinetic_energy_per_particle = 0.0;  // J per metre of depth
  double after = 0.0;                        // s
};

// What the paper's analyses need to know about a scene (analysis block). Absent block = none computed.
struct AnalysisSettings {
  std::string bed;                     // wall whose polyline is the bed (heights above it); required
  Vec2d flow_direction{1.0, 0.0};      // unit vector along the flow (default /output/front_direction)
  std::vector<double> profile_times;   // s, velocity profiles in a cross section (Figs 5, 6, 22)
  double profile_half_width = 5.0;     // m, half width of the cross section along the flow
  int profile_layers = 8;              // layers from the bed to the surface
  int profile_min_layer_count = 5;     // particles a layer needs to take part in the Takahashi fit
  std::optional<double> profile_section;  // s of the section along the flow; absent: the flow's centroid
  std::vector<double> field_times;     // s, per-particle velocity fields (Figs 7-11, 20, 21, 25)
  std::optional<double> plain_start;   // along-flow s where the plain begins: head sample of §5
  double deposit_velocity = 0.1;       // m/s, the deposit is measured when the mean velocity falls below
  int head_count = 100;                // particles nearest the head for the radius-by-rank line (Figs 27-31)
  double radius_class_width = 0.05;    // m, radius classes of the passes analysis (Fig. 26)
  double wall_alpha = 1.0;             // alpha of the design estimate F = alpha rho v^2 h per unit width
  // Solid fraction above which a slice of the section upstream of a wall belongs to the flow's dense core,
  // whose depth, velocity and density the design estimate uses (analysis/dense_core.h says why 0.25).
  double wall_dense_fraction = 0.25;
};

// A teaching demo's lesson (docs/demos/): what the demo asks and expects, in words for its page and report, and
// the measure that computes the number it is about (src/observers/lessons/). Absent: not a demo. It changes no result, so
// it is not part of the scene's hash.
struct LessonSettings {
  std::string page;         // the lesson page, relative to the source tree (docs/demos/<name>.md)
  std::string question;
  std::string expected;     // the expected result in words, with its number
  std::string source;       // where that number comes from: a closed form or a published scaling
  std::string measure;      // a measure of src/observers/lesson_measures.h (checked when the run is planned)
  nlohmann::json parameters = nlohmann::json::object();  // the measure's own settings, read by the measure
};

struct Domain {
  Vec2d min;  // m; particles whose centre leaves [min, max] are removed and counted
  Vec2d max;
};

struct WatchdogSettings {
  double max_overlap_ratio = 0.8;  // overlap / smaller radius that stops the run (see watchdog.h)
  double energy_tolerance = 0.05;  // allowed rise of total mechanical energy, fraction of its scale
  int check_every = 50;            // steps between checks
};

// Frames and video (output.frames). Absent: the renderer is not even initialised.
struct FrameSettings {
  enum class View { domain, front, window };
  double fps = 20.0;            // frames per simulated second
  int width = 854, height = 480;   // pixels (even, for the video's yuv420p); cost: docs/performance.md
  bool colour_by_speed = false; // else by radius class (boulders stand out)
  bool velocity_vectors = false;
  bool force_vectors = false;   // wall-element forces of recording walls
  View view = View::domain;
  double front_width = 150.0;   // m shown across a front-following close-up
  Vec2d window_min, window_max; // m, View::window
  double rotation = 0.0;        // degrees: turns the scene's frame before drawing (slope frame -> world)
  // m, ascending upper bounds of the radius colour classes but the last (render/radius_classes.h): the paper's
  // drag classes by default; a demo of small disks names its own
  std::vector<double> radius_classes{0.5, 0.75};
  bool video = true;            // <scene>.mp4 next to the frames
};

// `output.vtk`: VTK XML PolyData files of the run for ParaView (app/run/vtk_output.h).
struct VtkSettings {
  double interval = 0.0;   // s of simulated time between files (the loader puts time.output_interval when absent)
  bool contacts = false;   // also the contact network (touching pairs as lines with their normal force)
};

struct OutputSettings {
  std::optional<FrameSettings> frames;
  std::optional<VtkSettings> vtk;      // absent: no vtk/ folder, nothing computed
  bool series = true;                  // series.csv
  std::vector<double> checkpoints;     // s, simulated times at which a checkpoint is written
  double checkpoint_every = 60.0;      // s of wall time between rolling checkpoints (0: none), for the scene's
                                       // prerequisites too; not part of the scene's identity (its hash), so a
                                       // resume may change it
  Vec2d front_direction{1.0, 0.0};     // unit vector; front = max over particles of x·d
};

struct Scene {
  std::string file;         // path of the scene file as given
  std::string name;         // default: file stem
  std::string description;
  Vec2d gravity{0.0, -9.81};  // m/s^2
  double density = 2500.0;    // kg/m^3 (rho_s), disks of unit thickness
  ParticleSource particles;
  std::vector<Wall> walls;
  InteractionClass particle_particle;
  InteractionClass particle_wall;
  std::vector<std::string> materials;  // contact.materials: the names MaterialRow 1, 2, ... stand for
  std::vector<MaterialPair> pairs;     // contact.pairs, in file order, no two joining the same materials
  std::optional<Water> water;
  std::optional<GlobalDamping> damping;
  TimeSettings time;
  IntegrationSettings integration;
  std::optional<StartFrom> start;
  std::optional<StopCondition> stop;
  std::optional<AnalysisSettings> analysis;
  std::optional<LessonSettings> lesson;
  std::optional<Domain> domain;   // absent: bounding box of walls and particles, widened (docs/model.md, "The domain")
  WatchdogSettings watchdog;
  OutputSettings output;
  // The effective scene (file + overrides + defaults) as canonical JSON text: what summary.json embeds.
  std::string canonical_json;
  // The same without the settings that do not change the results (output.checkpoint_every): what the
  // scene hash is computed from.
  std::string identity_json;
};

}  // namespace debrisbox
