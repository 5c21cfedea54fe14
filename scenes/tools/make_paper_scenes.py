#!/usr/bin/env python3
"""Writes the paper's scenes (scenes/*.json) from one description of the geometry, and their
calibrated variants (scenes/calibrated/*.json) or any other setting of what the paper leaves unstated.

The scene files are the source of truth and are committed; this script only keeps their shared
numbers (the rough slope, the frame, the Table 1 law) in one place. Run it from the repository top:
    python3 scenes/tools/make_paper_scenes.py                # scenes/ (Table 1 alone) and scenes/calibrated/
    python3 scenes/tools/make_paper_scenes.py --out DIR --rolling-resistance 0.1 --damping 300,30 \
        --bump-height 3 --bump-spacing 60                   # the four flow scenes of one variant into DIR
A variant's flow scenes start from the Table 1 compaction (scenes/compaction.json, by a path relative to
DIR), so every variant releases the same assembly and shares its cache.

Frame: the flow scenes use the slope's own frame. x runs down the mean 30-degree slope, y is normal
to it, and gravity is tilted: g = 9.81 (sin 30, -cos 30). The compaction box stands upright in the
same coordinates (gravity straight down its walls), so the compacted assembly lies on the slope's
upstream end exactly where the flow scenes release it.
"""
import argparse
import json
import math
import os

G = 9.81
THETA = math.radians(30.0)
GRAVITY_SLOPE = [round(G * math.sin(THETA), 6), round(-G * math.cos(THETA), 6)]
UP = (-math.sin(THETA), math.cos(THETA))        # world vertical, in the slope frame
HORIZONTAL = (math.cos(THETA), math.sin(THETA))  # world horizontal (downstream), in the slope frame

BOX_WIDTH = 30.0
SLOPE_LENGTH = 1500.0

# The bed and the box are ground: their right side (walking along the points) is solid, so that a disk
# driven behind the face is pushed back out as by a thick wall (docs/scene-format.md, solid_side). The dam
# is a thin wall: crossing it stops the run.
TABLE1_PP = {"kn": 9.0e6, "ks": 3.0e6, "mu": 0.1, "eta_n": 2.0e3, "eta_s": 1.0e3}
TABLE1_PW = {"kn": 9.0e6, "ks": 3.0e6, "mu": 0.1, "restitution": 0.05}
# Table 1's Kn is soft for the speeds these flows reach: a 0.15 m disk meeting another at 40 m/s overlaps
# by v sqrt(m/Kn) ~ 1.2 of its radius before it rebounds. The law is still well defined there (the
# normal stays defined until the centres meet), so the paper scenes raise the watchdog's overlap limit to 1.9,
# the largest at which the centres stay a tenth of the smaller radius apart (the scene loader's own bound for
# accepted overlaps). It was 1.8 until 0.6.0; the Table 1 dry avalanche, whose grains thrown back against the flow
# meet others head-on at up to 80 m/s (v sqrt(m_eff/Kn) ~ 2.1 r), stopped there in 11 of 57 compaction seeds under
# the lagged velocity scheme and 19 of 57 under the semi-implicit one (the shipped seed among them); at 1.9, 8 of
# 57 under the semi-implicit one; see
# docs/verification.md, "The limit 1.9".
WATCHDOG = {"max_overlap_ratio": 1.9}

# Frames: a close-up that follows the front (Figs 4, 14, 19), drawn with world-vertical up (the slope frame
# turned back by 30 degrees), coloured by radius class so that the boulders stand out. 960x540 at 10 frames
# per simulated second; the debris flow's 20 frames per second are 854x480, which keeps their cost within
# 15 % of the run on two cores (README, "Rendering cost": 17 % at 960x540).
def frames(fps, view="front", width=150.0, size=(960, 540), **extra):
    f = {"fps": fps, "width": size[0], "height": size[1], "view": view, "front_width": width, "rotation": -30.0}
    f.update(extra)
    return f


WATER = {"density": 1500, "drag_coefficients": [
    {"below_radius": 0.5, "cd": 0.70}, {"below_radius": 0.75, "cd": 0.66}, {"cd": 0.80}]}


# What the paper leaves unstated (issue 11's calibration study, README "Calibration"): the bed's bumps
# (Fig. 3 is a sketch), rolling resistance (not in the paper's law; off) and global damping (eq. 1's Ci, Di,
# no values given; off). TABLE1 is the reproduction with the paper's statements alone.
# `wall_mu`: Table 1 gives one friction coefficient, 0.1; that the rough bed has the grains' own is this
# reproduction's reading, not the paper's statement.
# `grain_mu` is Table 1's own mu: varied only to show what the deposit needs (the study's evidence), never in
# a calibrated set.
TABLE1 = {"bump_height": 3.0, "bump_spacing": 60.0, "rolling_resistance": 0.0, "damping": None, "wall_mu": 0.1,
          "grain_mu": 0.1}
# The calibrated set: see README "Calibration" for the study that chose it (scenes/tools/calibration_study.py):
# a rough rock bed's friction and the rolling resistance of grains that are not round; no global damping (any
# Ci that shortens the deposit delays the first impact on the dam by 2 s or more).
CALIBRATED = dict(TABLE1, rolling_resistance=0.1, wall_mu=0.5)


def rough_slope(stop_at=SLOPE_LENGTH, height=3.0, spacing=60.0):
    """The bed, in the slope frame: an upstream back wall, a flat release zone under the compacted
    assembly, then a bump every `spacing` m (rising `height` m over 8/60 of the spacing, falling back over
    12/60 of it), and flat again after 600 m. With the defaults (3 m every 60 m: rising over 8 m, falling
    over 12 m) these are the 'rough up-and-down' of Fig. 3: on them the local world slope goes from 9 to
    44 degrees. A height of 0 is a flat bed."""
    pts = [(0.0, 40.0), (0.0, 0.0), (60.0, 0.0)]
    x = 60.0
    if height > 0.0:
        while x + spacing <= 600.0 and x + spacing <= stop_at:
            pts += [(x + spacing * 40.0 / 60.0, 0.0), (x + spacing * 48.0 / 60.0, height), (x + spacing, 0.0)]
            x += spacing
    if stop_at > x:
        pts.append((stop_at, 0.0))
    return pts


def bed_height(x, height=3.0, spacing=60.0):
    pts = rough_slope(height=height, spacing=spacing)
    for (x0, y0), (x1, y1) in zip(pts[1:], pts[2:]):
        if x0 <= x <= x1 and x1 > x0:
            return y0 + (y1 - y0) * (x - x0) / (x1 - x0)
    raise ValueError(x)


def points(pts):
    return [[round(a, 6), round(b, 6)] for a, b in pts]


def write(path, scene):
    with open(path, "w") as f:
        json.dump(scene, f, indent=2)
        f.write("\n")


compaction = {
    "name": "compaction",
    "description": "Fig. 2: 1000 disks with log-normal radii (median 0.3 m, sigma 0.3, 0.15 to 0.75 m) plus 5 "
                   "boulders of radius 1 m, generated loose in a 30 m wide box and compacted under gravity "
                   "(Table 1 law, with global damping to speed the compaction) until the mean kinetic energy "
                   "falls below 1 J/m per particle. The box stands on the upstream end of the slope of the flow "
                   "scenes (slope frame, x down the slope).",
    "gravity": [0, -G],
    "particles": {"generator": {
        "region": {"min": [0, 0], "max": [BOX_WIDTH, 28]}, "count": 1000,
        "median_radius": 0.3, "sigma": 0.3, "min_radius": 0.15, "max_radius": 0.75, "seed": 1984,
        "boulders": {"count": 5, "radius": 1.0}}},
    "geometry": {"walls": [{"name": "box", "points": [[0, 40], [0, 0], [BOX_WIDTH, 0], [BOX_WIDTH, 40]], "solid_side": "right"}]},
    "contact": {"particle_particle": TABLE1_PP, "particle_wall": TABLE1_PW},
    "damping": {"translational": 5000, "rotational": 500},
    "stop": {"kinetic_energy_per_particle": 1.0, "after": 2.0},
    "time": {"dt": 2.5e-4, "end": 30.0, "output_interval": 0.05},
}

ANALYSIS_SLOPE = {
    "bed": "slope",
    "flow_direction": [1, 0],
    "profiles": {"times": [4.5, 6.0, 7.0, 8.0, 10.5], "half_width": 5.0, "layers": 8},
    "fields": {"times": [7.5, 13.0, 16.0, 19.5]},
}

WALL_X = 210.0
KINK_X = 200.0


def with_rolling(law, mu_r):
    law = dict(law)
    if mu_r > 0.0:
        law["rolling_resistance"] = mu_r
    return law


def variant_note(v):
    """What a variant sets beyond Table 1, for its scenes' descriptions ('' for Table 1 alone)."""
    parts = []
    if (v["bump_height"], v["bump_spacing"]) != (TABLE1["bump_height"], TABLE1["bump_spacing"]):
        parts.append(f"bed bumps {v['bump_height']:g} m every {v['bump_spacing']:g} m")
    if v.get("grain_mu", TABLE1["grain_mu"]) != TABLE1["grain_mu"]:
        parts.append(f"grain friction mu = {v['grain_mu']:g} (not Table 1's 0.1)")
    if v["wall_mu"] != TABLE1["wall_mu"]:
        parts.append(f"bed and wall friction mu = {v['wall_mu']:g}")
    if v["rolling_resistance"] > 0.0:
        parts.append(f"rolling resistance mu_r = {v['rolling_resistance']:g} (particle-particle and particle-wall)")
    if v["damping"]:
        parts.append(f"global damping Ci = {v['damping'][0]:g} N s/m, Di = {v['damping'][1]:g} N m s per particle")
    return (" Calibrated variant (README, 'Calibration'): " + "; ".join(parts) + ".") if parts else ""


def flow_scenes(v, compaction_ref, prefix=""):
    """The four flow scenes of variant `v` (TABLE1, CALIBRATED or one of the study's), file name -> scene.
    `prefix` goes before each scene's name (so its default output folder, out/<name>), not its file's."""
    slope = lambda stop_at=SLOPE_LENGTH: rough_slope(stop_at, v["bump_height"], v["bump_spacing"])
    law = {"particle_particle": with_rolling(dict(TABLE1_PP, mu=v.get("grain_mu", TABLE1["grain_mu"])),
                                             v["rolling_resistance"]),
           "particle_wall": with_rolling(dict(TABLE1_PW, mu=v["wall_mu"]), v["rolling_resistance"])}
    note = variant_note(v)
    bumps = (f"then has a {v['bump_height']:g} m bump every {v['bump_spacing']:g} m up to 600 m"
             if v["bump_height"] > 0.0 else "then is flat")

    def common(s):
        if v["damping"]:
            s["damping"] = {"translational": v["damping"][0], "rotational": v["damping"][1]}
        return s

    def flow_scene(name, wet):
        s = {
            "name": prefix + name,
            "description": ("Fig. 4(a): debris flow, the compacted assembly released on the rough 30-degree slope "
                            "with the water drag of eqs. 3-4 (Table 1, CD by radius class)." if wet else
                            "Fig. 4(b): dry rock avalanche, the compacted assembly released on the rough 30-degree "
                            "slope, no water.") +
                           " Slope frame: x down the mean slope, gravity tilted by 30 degrees; the bed is flat for "
                           f"60 m, {bumps} (see scenes/tools/make_paper_scenes.py)." + note,
            "start": {"from": compaction_ref, "at": "end", "clock": 0.0},
            "gravity": GRAVITY_SLOPE,
            "geometry": {"walls": [{"name": "slope", "points": points(slope()), "solid_side": "right"}]},
            "contact": law,
            "time": {"dt": 2.5e-4, "end": 20.0, "output_interval": 0.05},
            "domain": {"min": [-50, -200], "max": [SLOPE_LENGTH + 50, 400]},
            "analysis": ANALYSIS_SLOPE,
            "watchdog": WATCHDOG,
            "output": {"checkpoints": [6.5, 13.0], "frames": frames(20, size=(854, 480)) if wet else frames(10)},
        }
        if wet:
            s["water"] = WATER
        return common(s)

    def continued(name, description, walls, end, domain, analysis, frames_settings):
        """A scene that continues the debris flow's state at 6.5 s (the wall impact, the deposition)."""
        return common({
            "name": prefix + name,
            "description": description + note,
            "start": {"from": "debris_flow.json", "at": 6.5},
            "gravity": GRAVITY_SLOPE,
            "geometry": {"walls": walls},
            "contact": law,
            "water": WATER,
            "time": {"dt": 2.5e-4, "end": end, "output_interval": 0.05},
            "domain": domain,
            "output": {"frames": frames_settings},
            "analysis": analysis,
            "watchdog": WATCHDOG,
        })

    height = lambda x: bed_height(x, v["bump_height"], v["bump_spacing"])
    wall_base = (WALL_X, height(WALL_X))
    wall_top = (wall_base[0] + 60.0 * UP[0], wall_base[1] + 60.0 * UP[1])
    # The dam is a concrete check dam metres thick, not a sheet: its downstream side (the right walking from its
    # base up) is solid, so that a disk the flow presses into its face is pushed back out, as by the bed, rather
    # than passing through between two steps (a thin wall stopped 14 of 32 seed and perturbation runs with exit 3).
    wall_impact = continued(
        "wall_impact",
        "Figs 14-18: the debris flow's state at 6.5 s continued on the same slope with a 60 m vertical "
        "(world-vertical) check-dam wall at x = 210 m, made of 1 m wall elements whose forces are recorded, to 15 s.",
        [{"name": "slope", "points": points(slope()), "solid_side": "right"},
         {"name": "dam", "points": points([wall_base, wall_top]), "record_forces": True, "element_length": 1.0,
          "solid_side": "right"}],
        15.0, {"min": [-50, -200], "max": [SLOPE_LENGTH + 50, 400]},
        {"bed": "slope", "flow_direction": [1, 0], "fields": {"times": [7.0, 9.0, 11.0, 12.0, 15.0]}},
        frames(10, "window", window={"min": [150, -10], "max": [230, 60]}, force_vectors=True))

    kink = (KINK_X, height(KINK_X))
    plain_end = (kink[0] + 400.0 * HORIZONTAL[0], kink[1] + 400.0 * HORIZONTAL[1])
    s_plain = kink[0] * HORIZONTAL[0] + kink[1] * HORIZONTAL[1]
    deposition = continued(
        "deposition",
        "Figs 19-25: the debris flow's state at 6.5 s continued on a horizontal plane that begins at x = 200 m of "
        "the slope, to 18 s. The head sample is the front two-thirds of the particles that have entered the plane "
        "(paper section 5).",
        [{"name": "bed", "points": points(slope(KINK_X) + [plain_end]), "solid_side": "right"}],
        18.0, {"min": [-50, -200], "max": [plain_end[0] + 50, plain_end[1] + 200]},
        {"bed": "bed", "flow_direction": [round(HORIZONTAL[0], 9), round(HORIZONTAL[1], 9)],
         "plain_start": round(s_plain, 6),
         "profiles": {"times": [8.5, 10.0, 11.5, 12.5, 13.5, 15.0, 17.0]},
         "fields": {"times": [8.5, 11.5, 18.0]},
         "deposit_velocity": 0.5},
        frames(10, "front", 200.0))
    return {"dry_avalanche.json": flow_scene("dry_avalanche", False), "debris_flow.json": flow_scene("debris_flow", True),
            "wall_impact.json": wall_impact, "deposition.json": deposition}


def write_variant(v, out, prefix=""):
    os.makedirs(out, exist_ok=True)
    compaction_ref = os.path.relpath(os.path.join(SCENES, "compaction.json"), out)
    for name, scene in flow_scenes(v, compaction_ref, prefix).items():
        write(os.path.join(out, name), scene)


SCENES = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))

if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", help="write one variant's four flow scenes into this folder")
    ap.add_argument("--rolling-resistance", type=float, default=TABLE1["rolling_resistance"])
    ap.add_argument("--damping", help="Ci,Di: global damping per particle (N s/m, N m s)")
    ap.add_argument("--wall-friction", type=float, default=TABLE1["wall_mu"], help="mu of particle-wall contacts")
    ap.add_argument("--bump-height", type=float, default=TABLE1["bump_height"])
    ap.add_argument("--bump-spacing", type=float, default=TABLE1["bump_spacing"])
    a = ap.parse_args()
    if a.out:
        v = {"bump_height": a.bump_height, "bump_spacing": a.bump_spacing, "rolling_resistance": a.rolling_resistance,
             "wall_mu": a.wall_friction,
             "damping": [float(x) for x in a.damping.split(",")] if a.damping else None}
        write_variant(v, a.out)
    else:
        write(os.path.join(SCENES, "compaction.json"), compaction)
        for name, scene in flow_scenes(TABLE1, "compaction.json").items():
            write(os.path.join(SCENES, name), scene)
        # Named calibrated_*, so that their runs go to out/calibrated_<scene> beside the Table 1 runs' out/<scene>.
        write_variant(CALIBRATED, os.path.join(SCENES, "calibrated"), "calibrated_")
