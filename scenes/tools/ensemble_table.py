#!/usr/bin/env python3
"""The README's full-size table with seed spreads: every headline number of the paper's flow scenes as the
mean and sample standard deviation over N compacted assemblies (seeds), for the Table 1 scenes (scenes/) and
the calibrated ones (scenes/calibrated/), beside the paper's statements.

For each set and each of dry_avalanche, debris_flow, wall_impact and deposition it runs
`debrisbox sweep SCENE --seeds N` (skipped when its sweep.csv exists: delete the folder to run it again), then
reads every run's summary.json and CSVs and writes
    DIR/table.md    the markdown table of the README ("Full-size results beside the paper's")
    DIR/table.csv   the same numbers, one row per quantity: mean and standard deviation per set, runs used.
About 10 minutes on two cores for 8 seeds.

    python3 scenes/tools/ensemble_table.py [--program build/debrisbox] [--seeds 8] [--jobs 2] [-o out/ensembles]
"""
import csv
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from calibration_study import mean_sd, read_rows, run_sweep, sweep_arguments  # noqa: E402

SETS = [("Table 1 only", "scenes"), ("calibrated: μr 0.1, bed μ 0.5", "scenes/calibrated")]
SCENES = ["dry_avalanche", "debris_flow", "wall_impact", "deposition"]


def at_time(rows, t, column):
    best = min(rows, key=lambda r: abs(float(r["time_s"]) - t))
    return float(best[column]) if abs(float(best["time_s"]) - t) < 0.03 else None


def get(summary, path):
    node = summary
    for part in path.split("."):
        if not isinstance(node, dict) or part not in node:
            return None
        node = node[part]
    return float(node) if isinstance(node, (int, float)) else None


def mean_of(rows, t0, t1, column):
    xs = [float(r[column]) for r in rows if t0 - 1e-6 <= float(r["time_s"]) <= t1 + 1e-6 and r.get(column) not in (None, "", "nan")]
    return sum(xs) / len(xs) if xs else None


# (label, paper, scene, how to get one run's number from its folder, unit scale, format)
def quantities():
    mv = lambda t: lambda d, s: at_time(read_rows(os.path.join(d, "mean_velocity.csv")), t, "mean_flow_velocity_m_per_s")
    sm = lambda p, k=1.0: lambda d, s: (lambda v: None if v is None else v * k)(get(s, p))
    fits = lambda col, t0=4.5, t1=8.0: lambda d, s: mean_of(read_rows(os.path.join(d, "profile_fits.csv")), t0, t1, col)
    q = []
    for t in (2.0, 6.0, 10.0, 20.0):
        q.append((f"mean flow velocity at {t:g} s, dry (m/s)", "Fig. 12" if t > 2 else "dry and wet almost overlap 0-2 s",
                  "dry_avalanche", mv(t), "{:.1f}"))
        q.append((f"mean flow velocity at {t:g} s, wet (m/s)", "debris flow slower (Fig. 12)", "debris_flow", mv(t), "{:.1f}"))
    q += [
        ("front at 20 s, dry (m)", "-", "dry_avalanche", sm("final.front"), "{:.0f}"),
        ("front at 20 s, wet (m)", "-", "debris_flow", sm("final.front"), "{:.0f}"),
        ("most isolated grains, dry", "more scattering dry", "dry_avalanche", sm("analysis.scattering.max_isolated"), "{:.0f}"),
        ("most isolated grains, wet", "less scattering wet", "debris_flow", sm("analysis.scattering.max_isolated"), "{:.0f}"),
        ("highest grain above the bed, dry (m)", "-", "dry_avalanche", sm("analysis.scattering.max_height_above_bed_m"), "{:.0f}"),
        ("highest grain above the bed, wet (m)", "-", "debris_flow", sm("analysis.scattering.max_height_above_bed_m"), "{:.0f}"),
        ("velocity deviation from neighbours, dry (m/s)", "Fig. 7", "dry_avalanche", sm("analysis.velocity_deviation_rms_mean_m_per_s"), "{:.1f}"),
        ("velocity deviation from neighbours, wet (m/s)", "much less disturbance", "debris_flow", sm("analysis.velocity_deviation_rms_mean_m_per_s"), "{:.1f}"),
        ("Takahashi mean/surface velocity, wet on the slope, 4.5-8 s", "0.6 (theory)", "debris_flow", fits("mean_to_surface"), "{:.2f}"),
        ("Takahashi fit R², wet on the slope, 4.5-8 s", "close to the theory", "debris_flow", fits("r_squared"), "{:.1f}"),
        ("Takahashi mean/surface velocity, plain, 12.5-13.5 s", "0.6: 'similar to fluid theory' (Fig. 23)", "deposition",
         fits("mean_to_surface", 12.5, 13.5), "{:.2f}"),
        ("Takahashi fit R², plain, 12.5-13.5 s", "close to the theory", "deposition", fits("r_squared", 12.5, 13.5), "{:.1f}"),
        ("dam: first impact (s)", "about 7 s", "wall_impact", sm("walls.dam.impact_time"), "{:.2f}"),
        ("dam: peak normal force (MN/m)", "Fig. 17 (no value)", "wall_impact", sm("walls.dam.peak_normal_force_N_per_m", 1e-6), "{:.1f}"),
        ("dam: mean force after impact (MN/m)", "Fig. 17", "wall_impact", sm("walls.dam.mean_normal_force_after_impact_N_per_m", 1e-6), "{:.1f}"),
        ("dam: peak base moment (MN m/m)", "Fig. 18", "wall_impact", sm("walls.dam.peak_moment_Nm_per_m", 1e-6), "{:.0f}"),
        ("dam: run-up (m)", "grains pushed up the wall, falling back 9-11 s", "wall_impact", sm("walls.dam.max_runup_m"), "{:.0f}"),
        ("dam: design estimate F = α ρ v² h (MN/m)", "-", "wall_impact", sm("analysis.wall_design_estimates.dam.design_force_N_per_m", 1e-6), "{:.2f}"),
        ("dam: design v (m/s) of the dense core", "-", "wall_impact", sm("analysis.wall_design_estimates.dam.upstream_velocity_m_per_s"), "{:.1f}"),
        ("dam: design h (m), dense core's depth", "-", "wall_impact", sm("analysis.wall_design_estimates.dam.upstream_depth_m"), "{:.1f}"),
        ("dam: design c, dense core's solid fraction", "-", "wall_impact", sm("analysis.wall_design_estimates.dam.solid_fraction"), "{:.2f}"),
        ("dam: measured peak / F", "-", "wall_impact", sm("analysis.wall_design_estimates.dam.peak_to_design"), "{:.1f}"),
        ("dam: measured mean after impact / F", "-", "wall_impact", sm("analysis.wall_design_estimates.dam.mean_after_impact_to_design"), "{:.1f}"),
        ("deposit length at 18 s (m): the bulk on the plain", "86.8", "deposition", sm("analysis.deposit.length_m"), "{:.0f}"),
        ("deposit length, middle 95 % of its area (m)", "86.8", "deposition", sm("analysis.deposit.central_length_m"), "{:.0f}"),
        ("disks still behind the plain at 18 s (of 1005)", "-", "deposition", sm("analysis.deposit.behind_plain"), "{:.0f}"),
        ("deposit thickness (m)", "10.7", "deposition", sm("analysis.deposit.max_thickness_m"), "{:.1f}"),
        ("deposit settled by 18 s (share of runs)", "at rest", "deposition", sm("analysis.deposit.settled"), "{:.2f}"),
        ("mean speed at 18 s, deposition (m/s)", "0", "deposition", sm("final.mean_speed"), "{:.1f}"),
    ]
    for scene, paper in (("dry_avalanche", "larger toward the head"), ("debris_flow", "steepest for the debris flow"),
                         ("deposition", "larger toward the head (Figs 29-31)")):
        for when in ("initial", "final"):
            q.append((f"radius-by-rank slope, {scene.replace('_', ' ')}, {'release' if when == 'initial' else 'end'} (mm/rank)",
                      paper, scene, sm(f"analysis.segregation.{when}.slope_m_per_rank", 1e3), "{:+.2f}"))
    for scene in ("dry_avalanche", "debris_flow", "deposition"):
        name = scene.replace("_", " ")
        q.append((f"head: mean forward rotation, {name}", "caterpillar-like at the head (conclusion 5)", scene,
                  sm("analysis.head_overturn.forward_rotation_mean"), "{:+.2f}"))
        q.append((f"head: caterpillar index C_through, {name}", "+1 for a caterpillar", scene,
                  sm("analysis.head_overturn.through_index"), "{:+.2f}"))
    return q


def main():
    a = sweep_arguments(__doc__, 8, "out/ensembles").parse_args()
    program = os.path.abspath(a.program)
    folders = {}
    for label, scene_dir in SETS:
        for scene in SCENES:
            out = os.path.join(a.out, os.path.basename(scene_dir), scene)
            run_sweep(program, os.path.join(scene_dir, scene + ".json"), out, a.seeds, a.jobs)
            runs = read_rows(os.path.join(out, "sweep.csv"))
            folders[(label, scene)] = [(os.path.join(out, r["run"]), r["exit_status"]) for r in runs]
    lines = ["| quantity | paper | " + " | ".join(f"{label} ({a.seeds} seeds)" for label, _ in SETS) + " |",
             "|---|---|" + "---|" * len(SETS)]
    table = []
    for label, paper, scene, how, fmt in quantities():
        cells, row = [], {"quantity": label, "paper": paper}
        for set_label, _ in SETS:
            xs, failed = [], 0
            for folder, status in folders[(set_label, scene)]:
                if status != "0":
                    failed += 1
                    continue
                with open(os.path.join(folder, "summary.json")) as f:
                    xs.append(how(folder, json.load(f)))
            m, sd, n = mean_sd(xs)
            cell = "–" if m is None else f"{fmt.format(m)} ± {fmt.format(sd).lstrip('+')}"
            if failed:
                cell += f" ({failed} of {failed + n} runs stopped)"
            cells.append(cell)
            row[set_label + " mean"], row[set_label + " sd"], row[set_label + " runs"] = m, sd, n
        lines.append(f"| {label} | {paper} | " + " | ".join(cells) + " |")
        table.append(row)
    os.makedirs(a.out, exist_ok=True)
    with open(os.path.join(a.out, "table.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    with open(os.path.join(a.out, "table.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(table[0].keys()))
        w.writeheader()
        w.writerows(table)
    print("\n".join(lines))


if __name__ == "__main__":
    main()
