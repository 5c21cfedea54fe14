// The limits of physical sense shared by every reader of disks (scene `particles.list`, the generator,
// `particles.from_file`): a value beyond one of them is a typo or a unit mistake, never a scene, and is refused
// at load (exit 2). docs/scene-format.md, "Input limits".
#pragma once

namespace debrisbox {

// m: every point of a scene (listed disk centres, wall points, the generator region, the domain, the frame
// window) lies within this distance of the origin. 10^4 km is more than the Earth's radius and a thousand times
// the longest run-out of any debris flow or rock avalanche; it keeps coordinates, their differences and the
// lengths built from them (wall edges, domain sides) far from overflow. The broad phase stays correct that far
// out (its boxes are rounded outwards to float, where the float spacing is 1 m), only coarser.
inline constexpr double kMaxCoordinate = 1e7;
// m/s: every initial speed (listed disks, the generator's velocity). 10 km/s is about the Earth's escape
// velocity and a hundred times the fastest rock avalanche; more is a unit mistake (mm/s for m/s).
inline constexpr double kMaxSpeed = 1e4;
// m: every radius (listed disks, the generator's clip range and median, boulders). 1 micrometre is clay, the
// finest solid of a debris flow; 1 km is a hundred times the largest boulders. Outside [1e-6, 1e3] m a radius
// is in the wrong unit (1000 for a millimetre-sized grain written in mm, 1e-9 for a grain in km); the range
// also bounds the size ratio of any two disks by 10^9, which the overlap check's grid levels rely on.
inline constexpr double kMinRadius = 1e-6;
inline constexpr double kMaxRadius = 1e3;
}  // namespace debrisbox
