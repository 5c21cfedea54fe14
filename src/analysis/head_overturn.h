// How the head of a flow overturns: the paper's conclusion (5), "an entraining phenomenon similar to a
// caterpillar was recognized at the head portion of the flow" (§5, Fig. 19: the head "as a mass"). A
// caterpillar track moves its top forward, lays it down at the front and leaves it on the ground for
// the rest to pass over. Seen from the head, its material circulates forward: the top moves ahead of
// the head, the base falls behind it. Two measures of that, each from the state alone:
//
//  - rotation (the sense of the circulation): the head's angular momentum about its centroid, relative
//    to its mean velocity, normalised by what it would be if every particle's relative velocity were
//    perpendicular to its lever arm,
//        L = sum m (r - r_c) x (v - v_c) / sum m |r - r_c| |v - v_c|,
//    signed so that +1 is forward: the top moving along the flow direction d, the bed below. A block
//    rolling forward rigidly gives exactly +1, rolling backward -1, translating 0; a simply sheared head
//    (u growing with height, nothing else) gives between 0 and 1. Relative motion that is not a rotation
//    (a head stretching along the flow, its front outrunning its rear) adds to the denominator and, for
//    a head not symmetric about its centroid, either sign to the numerator: the measure is the share of
//    the head's relative motion that turns it. Beside it, the vertical velocity gradient du/dz of the
//    head (least-squares slope of u = v.d against the height above the bed).
//  - turnover (the track laying its top down): each particle in the head remembers the last of two
//    zones it was seen in, the top (centre above the head's median centre height) or the bed layer
//    (its lowest point within `bed_gap` of the bed); a particle that goes from the top to the bed layer
//    while it stays in the head was laid down, one that goes from the bed layer to the top was lifted.
//    A particle that leaves the head forgets its zone. Within one stay in the head a particle's
//    events alternate, so laid - lifted over a stay is +1 when it came in at the top and is (or left)
//    in the bed layer, -1 the other way round, 0 otherwise: a head that only mixes its grains (however
//    vigorously) lays down as many as it lifts on average, a caterpillar lays its top down and lifts nothing, a
//    head rolling backward lifts more than it lays down. Hence the caterpillar index
//        C = (laid - lifted) / (laid + lifted),   1 for a caterpillar, 0 for mixing, -1 backward.
//    A head that only changes shape counts too: one that flattens holds grains that came in at the top
//    and now lie on the bed, without any circulation. A caterpillar also leaves what it laid down
//    behind, so the stays that have ended are counted apart: entered at the top and left from the bed
//    layer ("through down"), or the other way round ("through up"), and
//        C_through = (down - up) / (down + up)
//    is the circulation through the head, free of its change of shape (what C adds to it is the
//    stays still going on).
//
// The head "as a mass" is the front-most n mobile particles that are not isolated (scattering.h):
// grains thrown ahead of the flow are not its head, and one landing back on the bed is not laid down by
// the flow (it leaves the head when it is thrown, and so comes back with no zone). A grain thrown up
// off the bed layer rises through the top while still within reach of the others, so it is lifted
// before it leaves: bouncing off the bed is the reverse of a track's motion, and counts so.
#pragma once

#include <cstdint>
#include <vector>

#include "model/bed_geometry.h"
#include "model/particle_state.h"
#include "scene/scene.h"

namespace debrisbox {

// The front-most n mobile particles with isolated[i] == 0 (isolated: state.size() entries, as
// scattering.h's isolated_mask), front first (s = x.d descending, ties to the lower id); fewer when
// fewer qualify. n >= 1 (std::invalid_argument otherwise).
std::vector<int> head_of_mass(const ParticleState& state, Vec2d d, int n, const std::vector<std::uint8_t>& isolated);

struct HeadRotation {
  double forward_rotation = 0.0;  // L above, in [-1, 1]; 0 with fewer than two particles or no relative motion
  double shear_rate = 0.0;        // 1/s, du/dz; 0 when every head particle is at the same height
  double mean_velocity = 0.0;     // m/s, mass-weighted mean of v.d over the head
  int count = 0;                  // head particles measured
};

// The rotation of the particles `head` (ids into state, all mobile) flowing along the unit vector d over
// `bed`. "Up" is from the bed's nearest point to the head's centroid, so the sign needs no convention
// about which side of d the bed lies.
HeadRotation head_rotation(const ParticleState& state, const Bed& bed, Vec2d d, const std::vector<int>& head);

// A particle's zone (turnover above).
enum class HeadZone : std::uint8_t { none = 0, top = 1, bed = 2 };

// What the turnover remembers of every particle (state.size() entries of HeadZone each): the first
// zone of its present stay in the head, and the last; none for a particle outside the head.
struct HeadZones {
  std::vector<std::uint8_t> entered, last;
};

struct HeadTurnover {
  std::int64_t laid_down = 0;     // top -> bed layer while in the head
  std::int64_t lifted = 0;        // bed layer -> top while in the head
  std::int64_t through_down = 0;  // stays ended: entered at the top, left from the bed layer
  std::int64_t through_up = 0;    // stays ended: entered in the bed layer, left from the top
};

// One output time of the turnover: updates `zones` for the particles in `head`, ends the stay of every
// other particle that had one, and returns the events of this time. bed_gap (m) is the height of the bed
// layer (a particle is in it when its lowest point is below bed_gap); a particle both above the median
// and in the bed layer (a one-layer head) is in the bed layer. std::invalid_argument when either vector
// of zones is not of state.size().
HeadTurnover update_head_zones(const ParticleState& state, const Bed& bed, const std::vector<int>& head,
                               double bed_gap, HeadZones& zones);

// (laid - lifted) / (laid + lifted); 0 without any event.
double caterpillar_index(const HeadTurnover& t);
// (through_down - through_up) / (through_down + through_up); 0 without any ended stay.
double through_index(const HeadTurnover& t);

}  // namespace debrisbox
