# Writes scenes/demos/{when_it_goes_wrong,dry_or_wet,hitting_a_wall,segregation}.json (run from the source tree:
# python3 scenes/tools/make_flow_demos.py). The segregation layer is listed disk by disk, mixed by a seeded shuffle.
import json
contact = {"particle_particle": {"kn": 9e6, "ks": 3e6, "mu": 0.1, "eta_n": 2000.0, "eta_s": 1000.0},
           "particle_wall": {"kn": 9e6, "ks": 3e6, "mu": 0.1, "restitution": 0.05}}
water = {"density": 1500, "drag_coefficients": [{"below_radius": 0.5, "cd": 0.7}, {"below_radius": 0.75, "cd": 0.66}, {"cd": 0.8}]}
g30 = [4.905, -8.495709]

def bumpy_bed(length, every, height, width, start):
    pts = [[0.0, 20.0], [0.0, 0.0]]
    x = start
    while x + width <= length:
        pts += [[x, 0.0], [x + width / 2, height], [x + width, 0.0]]
        x += every
    pts.append([length, 0.0])
    return pts

def dump(name, d):
    with open(f"scenes/demos/{name}.json", "w") as f:
        json.dump(d, f, indent=2)
        f.write("\n")

# 8: when it goes wrong
dump("when_it_goes_wrong", {
  "name": "when_it_goes_wrong",
  "description": "Teaching demo: 120 log-normal disks (median radius 0.3 m) dropped into a 10 m box from up to 11 m with the paper's contact law, but with a time step of 0.015 s, about twice the critical step (time.allow_unstable_dt). The contacts blow up within a second and the watchdog stops the run (exit 3). --set /time/dt=0.00025 is the safe run.",
  "gravity": [0, -9.81],
  "material": {"density": 2500},
  "particles": {"generator": {"region": {"min": [0.0, 0.0], "max": [10.0, 11.0]}, "count": 120, "median_radius": 0.3,
                               "sigma": 0.25, "min_radius": 0.15, "max_radius": 0.6, "seed": 1}},
  "geometry": {"walls": [{"name": "box", "points": [[0, 16], [0, 0], [10, 0], [10, 16]], "solid_side": "right"}]},
  "contact": contact,
  "time": {"dt": 0.015, "end": 3.0, "output_interval": 0.015, "allow_unstable_dt": True},
  "output": {"frames": {"fps": 30, "width": 640, "height": 480, "view": "window",
                        "window": {"min": [-1, -1], "max": [11, 12]}}},
  "lesson": {
    "page": "docs/demos/when_it_goes_wrong.md",
    "question": "What happens when the time step is larger than the critical step?",
    "expected": "dt / dt_c above 1: the contacts' oscillations grow every step, the overlaps pass the watchdog's limit and the run is stopped (exit 3) within a few contact periods, naming the particle; at dt = 0.00025 s (dt / dt_c about 0.03) the same box settles (exit 0)",
    "source": "the stability limit of the central-difference integration of a spring, dt_c = 2 sqrt(m/k) (sqrt(1 + zeta^2) - zeta) (README, time step; docs/demos/when_it_goes_wrong.md)",
    "measure": "step_stability",
    "parameters": {}
  }
})

# 6: dry or wet
dump("dry_or_wet", {
  "name": "dry_or_wet",
  "description": "Teaching demo: 300 log-normal disks (median radius 0.3 m) released from a loose 15 m by 14 m heap onto the rough 30-degree slope (slope frame, a 1 m bump every 20 m) with the paper's contact law and water drag (eqs. 3-4, Table 1). --set /water=null is the dry avalanche.",
  "gravity": g30,
  "material": {"density": 2500},
  "particles": {"generator": {"region": {"min": [0.5, 0.5], "max": [15.0, 14.5]}, "count": 300, "median_radius": 0.3,
                               "sigma": 0.25, "min_radius": 0.15, "max_radius": 0.6, "seed": 1}},
  "geometry": {"walls": [{"name": "slope", "points": bumpy_bed(400.0, 20.0, 1.0, 8.0, 30.0), "solid_side": "right"}]},
  "contact": contact,
  "water": water,
  "time": {"dt": 0.00025, "end": 10.0, "output_interval": 0.05},
  "domain": {"min": [-20, -50], "max": [420, 100]},
  "output": {"frames": {"fps": 15, "width": 854, "height": 480, "view": "front", "front_width": 60.0, "rotation": -30.0}},
  "lesson": {
    "page": "docs/demos/dry_or_wet.md",
    "question": "Is a debris flow (with the water between its grains) slower than the same mass of dry rock?",
    "expected": "the wet flow is slower: its mean velocity at 8 s is well below the dry one's (the paper's Fig. 12 and conclusion 3; the full paper scenes here give wet / dry = 0.72 at 6 s and 0.61 at 10 s)",
    "source": "Uchida & Hakuno, conclusion (3) and Fig. 12 (../shared/paper); this repository's paper scenes (README, Table of results)",
    "measure": "flow_speed",
    "parameters": {"time": 8.0}
  }
})

# 7: hitting a wall: dry_or_wet's heap on a plain 30-degree slope against a world-vertical 30 m wall 50 m down
# it (slope frame: the world's up is (-sin 30, cos 30)); the design estimate's section is 15 m upstream of the
# wall's base, 10 m each way (observers/wall_load_estimate.h), i.e. 25-45 m: downstream of the heap's start.
W, HW = 50.0, 30.0
dump("hitting_a_wall", {
  "name": "hitting_a_wall",
  "description": "Teaching demo: 300 log-normal disks (median radius 0.3 m) released from a loose 15 m by 14 m heap onto a 30-degree slope (slope frame) with the paper's contact law and water drag, against a world-vertical 30 m wall 50 m down the slope whose element forces are recorded (a small Figs 14-18). The lesson compares the wall's peak and mean normal force with the design estimate rho v^2 h of the flow arriving 15 m upstream.",
  "gravity": g30,
  "material": {"density": 2500},
  "particles": {"generator": {"region": {"min": [0.5, 0.5], "max": [15.0, 14.5]}, "count": 300, "median_radius": 0.3,
                               "sigma": 0.25, "min_radius": 0.15, "max_radius": 0.6, "seed": 1}},
  "geometry": {"walls": [{"name": "slope", "points": [[0.0, 20.0], [0.0, 0.0], [W + 20.0, 0.0]], "solid_side": "right"},
                         {"name": "wall", "points": [[W, 0.0], [round(W - 0.5 * HW, 6), round(0.8660254 * HW, 6)]],
                          "record_forces": True, "element_length": 1.0, "solid_side": "right"}]},
  "contact": contact,
  "water": water,
  "time": {"dt": 0.00025, "end": 8.0, "output_interval": 0.05},
  "domain": {"min": [-20, -50], "max": [W + 40, 60]},
  "output": {"frames": {"fps": 15, "width": 854, "height": 480, "view": "window", "rotation": -30.0,
                        "window": {"min": [5, -5], "max": [60, 30]}, "force_vectors": True}},
  "analysis": {"bed": "slope", "flow_direction": [1, 0]},
  # as the paper's wall_impact scene: the stiffness is the paper's, and a dry front's blows on the wall push
  # single contacts past the default 0.8 of a radius without the run going unstable
  "watchdog": {"max_overlap_ratio": 1.8},
  "lesson": {
    "page": "docs/demos/hitting_a_wall.md",
    "question": "How hard does a debris flow hit a rigid wall, against the design load rho v^2 h?",
    "expected": "the time-averaged load after the impact is of the order of the estimate (mean / F between 0.3 and 3) and the peak is above it (peak / F > 1): the estimate is a steady momentum flux, while the grains arrive in blows; the paper's full-size scenes here give peak / F of about 13-17",
    "source": "Uchida & Hakuno, Figs 14-18 (../shared/paper); the momentum flux of a flow stopped by a wall, F = rho v^2 h per unit width (alpha of order 1 to a few in design practice, e.g. the review of Hübl et al. 2009); this repository's wall_impact scene (README, table of results)",
    "measure": "wall_load",
    "parameters": {"wall": "wall"}
  }
})

# 9: segregation: a steadily sheared dense bidisperse layer. Disks of radius 0.15 m and 0.3 m (size ratio 2),
# a quarter of the cells large (a quarter of the area, so of the mass); 8 rows of 0.62 m cells, ~5 m = 16
# small diameters deep, 48 m long, over a rough bed of fixed 0.15 m disks on a long chute, slope frame.
# Angle: ANGLE degrees, near the mix's angle of friction so that the layer flows without accelerating much.
import math, os, random
ANGLE = float(os.environ.get("SEG_ANGLE", "23"))
rnd = random.Random(3)
L, LAYER, ROWS = 300.0, 48.0, 8
parts = []
x = 0.15
while x < L + 5:
    parts.append({"position": [round(x, 4), 0.15], "radius": 0.15, "fixed": True})
    x += 0.3
# in every row, one cell of each run of four along it is large, chosen at random: mixed at every height and
# along the layer, so that any window of it starts with a difference of ~0
cells = []
for j in range(ROWS):
    n = int(LAYER / 0.62)
    for i0 in range(0, n - n % 4, 4):
        pick = rnd.randrange(4)
        cells += [((0.5 + 0.62 * i, 0.31 + 0.32 + 0.62 * j), i - i0 == pick) for i in range(i0, i0 + 4)]
    cells += [((0.5 + 0.62 * i, 0.31 + 0.32 + 0.62 * j), False) for i in range(n - n % 4, n)]
for (cx, cy), large in cells:
    if large:
        parts.append({"position": [round(cx, 4), round(cy, 4)], "radius": 0.3})
    else:
        for dx in (-0.155, 0.155):
            for dy in (-0.155, 0.155):
                parts.append({"position": [round(cx + dx, 4), round(cy + dy, 4)], "radius": 0.15})
gseg = [round(9.81 * math.sin(math.radians(ANGLE)), 4), round(-9.81 * math.cos(math.radians(ANGLE)), 4)]
dump("segregation", {
  "name": "segregation",
  "description": f"Teaching demo: a dense bidisperse layer (disks of radius 0.15 m and 0.3 m, a quarter of the cells large, mixed at random; 48 m long, about 16 small diameters deep) sheared down a {ANGLE:g}-degree slope, near the mix's angle of friction, over a bed of fixed 0.15 m disks, with the paper's contact law (mu 0.5), dry. The lesson is measured in the middle half of the layer, away from its spreading front and tail: the large disks rise (kinetic sieving).",
  "gravity": gseg,
  "material": {"density": 2500},
  "particles": {"list": parts},
  "geometry": {"walls": [{"name": "back", "points": [[0.0, 8.0], [0.0, 0.0]], "solid_side": "right"},
                         {"name": "bed", "points": [[0.0, 0.0], [L + 10, 0.0]], "solid_side": "right"}]},
  "contact": {"particle_particle": {"kn": 9e6, "ks": 3e6, "mu": 0.5, "eta_n": 2000.0, "eta_s": 1000.0},
              "particle_wall": {"kn": 9e6, "ks": 3e6, "mu": 0.5, "restitution": 0.05}},
  "time": {"dt": 0.00025, "end": 12.0, "output_interval": 0.05},
  "domain": {"min": [-5, -5], "max": [L + 20, 40]},
  # Small disks light blue, large ones orange (the paper's classes would draw both alike), in a fixed window over
  # the first 60 m of the chute: the layer crosses it in the first half of the run (a front close-up follows the
  # grains thrown ahead and loses the layer).
  "output": {"frames": {"fps": 15, "width": 1280, "height": 360, "view": "window", "rotation": -ANGLE,
                        "window": {"min": [0.0, -1.0], "max": [60.0, 16.0]}, "radius_classes": [0.2, 0.25]}},
  "lesson": {
    "page": "docs/demos/segregation.md",
    "question": "In a flow of large and small grains, where do the large ones go?",
    "expected": "up: the large disks' mean height above the bed minus the small ones', in small diameters, starts near 0 (mixed) and grows positive as the flow shears (kinetic sieving)",
    "source": "Savage & Lun, J. Fluid Mech. 189, 311-335 (1988); the paper's head concentration of boulders (its Figs 27-31) is the along-flow face of the same sorting",
    "measure": "size_segregation",
    "parameters": {"bed": "bed", "split_radius": 0.2, "average_from": 9.0, "middle_fraction": 0.5}
  }
})
